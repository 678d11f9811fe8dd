# The DEM engine: no file formats, no CLI. Sources are picked up per folder.
file(GLOB_RECURSE PDAMP_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdamp_engine STATIC ${PDAMP_ENGINE_SOURCES})
target_include_directories(pdamp_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_engine PUBLIC pdamp_core pdamp_geometry PRIVATE pdamp_bullet pdamp_warnings)
# GCC 12's own AVX-512 intrinsics header trips -Wuninitialized (its _mm512_undefined_pd idiom) inside Eigen's
# eigen solver, which the FEA uses for element time steps; the warning is about the compiler's header.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(fea/ExplicitSolver.cpp PROPERTIES COMPILE_OPTIONS -Wno-uninitialized)
endif()
# The threaded step must give the serial step's numbers bit for bit. With FMA contraction the compiler may
# fuse a contact's force into the serial loop's sum but not into the parallel loop's slot, rounding them
# differently; so every file of the step's contact and sum arithmetic is compiled without contraction (the
# contact loop is bound by sqrt, division and tanh, not by the few multiply-adds fused). The law headers
# (contact/*.h) are compiled as part of these files.
set_source_files_properties(system/DemSystem.cpp system/PairForces.cpp system/PairSegments.cpp
                            system/WallForces.cpp system/EnergyState.cpp system/StepGuards.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
