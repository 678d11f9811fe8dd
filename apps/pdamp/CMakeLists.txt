file(GLOB PDAMP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT PDAMP_APP_SOURCES)
  return() # nothing to build yet
endif()
find_package(CLI11 REQUIRED) # Debian's libcli11-dev (header-only)

# The commit `pdamp --version` reports, taken when CMake configures; "unknown" when the sources are not a git
# checkout of their own (a tarball inside some other repository must not report that repository's commit).
set(PDAMP_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE pdamp_git_top RESULT_VARIABLE pdamp_git_rc OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(pdamp_git_rc EQUAL 0)
    file(REAL_PATH "${pdamp_git_top}" pdamp_git_top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" pdamp_source_real)
  endif()
  if(pdamp_git_rc EQUAL 0 AND pdamp_git_top STREQUAL pdamp_source_real)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE pdamp_git_head RESULT_VARIABLE pdamp_git_rc OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    if(pdamp_git_rc EQUAL 0 AND pdamp_git_head)
      set(PDAMP_GIT_COMMIT ${pdamp_git_head})
    endif()
  endif()
endif()

add_executable(pdamp ${PDAMP_APP_SOURCES})
target_link_libraries(pdamp PRIVATE pdamp_scenarios pdamp_analysis pdamp_results pdamp_engine CLI11::CLI11 yaml-cpp
                                    pdamp_warnings)
target_compile_definitions(pdamp PRIVATE PDAMP_VERSION="${PROJECT_VERSION}" PDAMP_GIT_COMMIT="${PDAMP_GIT_COMMIT}"
                                         PDAMP_SOURCE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
set_target_properties(pdamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
