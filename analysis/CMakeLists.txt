file(GLOB PDAMP_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PDAMP_ANALYSIS_SOURCES)
  return() # nothing to build yet
endif()
# The results file (ResultsFile.cpp) uses HDF5's C API; Debian's serial build, found by CMake's FindHDF5.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(pdamp_analysis STATIC ${PDAMP_ANALYSIS_SOURCES})
target_include_directories(pdamp_analysis PUBLIC ${PROJECT_SOURCE_DIR})
# HDF5 is PUBLIC only so tests can check the file layout with the C API independently; no pdamp header
# includes hdf5.h.
target_link_libraries(pdamp_analysis PUBLIC pdamp_core hdf5::hdf5 PRIVATE PkgConfig::FFTW3 pdamp_warnings)
