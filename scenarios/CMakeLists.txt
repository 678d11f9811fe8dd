# The loader reads the scenario YAML section by section (loader/Sections.h).
file(GLOB PDAMP_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/loader/*.cpp)
if(NOT PDAMP_SCENARIO_SOURCES)
  return() # nothing to build yet
endif()
add_library(pdamp_scenarios STATIC ${PDAMP_SCENARIO_SOURCES})
target_include_directories(pdamp_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_scenarios PUBLIC pdamp_engine pdamp_containers pdamp_analysis pdamp_results PRIVATE yaml-cpp pdamp_warnings)
# MPI is optional: with it `mpirun -np K pdamp run` distributes a study's points over ranks
# (scenarios/MpiDistributor); without it pdamp refuses to run under mpirun with a clear message.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  target_link_libraries(pdamp_scenarios PRIVATE MPI::MPI_C)
  target_compile_definitions(pdamp_scenarios PRIVATE PDAMP_HAVE_MPI)
  message(STATUS "pdamp: MPI found (${MPI_C_LIBRARIES}); mpirun distributes studies over ranks")
else()
  message(STATUS "pdamp: MPI not found; studies run on the threads of one process")
endif()
find_package(Threads REQUIRED)
target_link_libraries(pdamp_scenarios PUBLIC Threads::Threads)
