file(GLOB PDAMP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PDAMP_APP_SOURCES)
  return() # nothing to build yet
endif()
add_executable(pdamp ${PDAMP_APP_SOURCES})
target_link_libraries(pdamp PRIVATE pdamp_scenarios pdamp_analysis pdamp_results pdamp_engine pdamp_warnings)
target_compile_definitions(pdamp PRIVATE PDAMP_VERSION="${PROJECT_VERSION}"
                                         PDAMP_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
set_target_properties(pdamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
