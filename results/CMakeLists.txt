# The results library: the HDF5 results file (writer, reader, XDMF description), the columns of a point
# record, their byte form between MPI ranks and their JSON line. It depends on core/ and HDF5 only.
# Debian's serial HDF5 build, found by CMake's FindHDF5.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(pdamp_results STATIC Hdf5.cpp PointBytes.cpp PointJson.cpp PointsTable.cpp ResultsReader.cpp
                                 ResultsWriter.cpp XdmfWriter.cpp)
target_include_directories(pdamp_results PUBLIC ${PROJECT_SOURCE_DIR})
# HDF5 is PUBLIC only so tests can check the file layout with the C API independently; no public pdamp header
# includes hdf5.h (results/Hdf5.h is included by results/*.cpp alone).
target_link_libraries(pdamp_results PUBLIC pdamp_core hdf5::hdf5 PRIVATE pdamp_warnings)
