file(GLOB PDAMP_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PDAMP_SCENARIO_SOURCES)
  return() # nothing to build yet
endif()
add_library(pdamp_scenarios STATIC ${PDAMP_SCENARIO_SOURCES})
target_include_directories(pdamp_scenarios PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pdamp_scenarios PUBLIC pdamp_engine pdamp_containers pdamp_analysis PRIVATE yaml-cpp pdamp_warnings)
