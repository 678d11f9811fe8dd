# Triangle meshes for CAD containers: the indexed mesh, welding and topology (edge/vertex ownership), import
# (assimp), STL export, procedural primitives and the sphere-triangle narrowphase. No Bullet here: the BVH
# query lives in engine/collision (MeshWallQuery).
file(GLOB PDAMP_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdamp_geometry STATIC ${PDAMP_GEOMETRY_SOURCES})
target_include_directories(pdamp_geometry PUBLIC ${PROJECT_SOURCE_DIR})
# Debian's libassimp-dev ships assimp.pc. An imported target's include directories are system includes, so
# assimp's headers raise no warnings in ours; no pdamp header includes an assimp header.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
target_link_libraries(pdamp_geometry PUBLIC pdamp_core PRIVATE PkgConfig::ASSIMP pdamp_warnings)
