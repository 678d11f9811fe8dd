file(GLOB PDAMP_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PDAMP_ANALYSIS_SOURCES)
  return() # nothing to build yet
endif()
add_library(pdamp_analysis STATIC ${PDAMP_ANALYSIS_SOURCES})
target_include_directories(pdamp_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_analysis PUBLIC pdamp_core PRIVATE PkgConfig::FFTW3 pdamp_warnings)
