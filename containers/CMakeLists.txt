# Containers of a scenario: box/cuboid with optional horizontal inserts, cylinder with adjustable cap,
# imported CAD mesh; orientation presets; capacity estimates. Builds the engine's walls from a ContainerSpec
# (ContainerSpec.h, the `container:` keys; the scenario loader sits above and fills it).
file(GLOB PDAMP_CONTAINER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdamp_containers STATIC ${PDAMP_CONTAINER_SOURCES})
target_include_directories(pdamp_containers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_containers PUBLIC pdamp_engine pdamp_geometry PRIVATE pdamp_warnings)
