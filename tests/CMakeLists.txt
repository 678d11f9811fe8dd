# One GoogleTest executable per test folder (tests/contact -> test_contact). Files ending in _long.cpp go to
# a second executable labelled `long`, which the default `ctest -LE long` run skips.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PDAMP_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${PDAMP_TEST_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB all_sources CONFIGURE_DEPENDS ${dir}/test_*.cpp)
  set(fast_sources "")
  set(long_sources "")
  foreach(src ${all_sources})
    if(src MATCHES "_long\\.cpp$")
      list(APPEND long_sources ${src})
    else()
      list(APPEND fast_sources ${src})
    endif()
  endforeach()
  foreach(kind fast long)
    if(NOT ${kind}_sources)
      continue()
    endif()
    set(target test_${name})
    if(kind STREQUAL "long")
      set(target test_${name}_long)
    endif()
    add_executable(${target} ${${kind}_sources})
    target_link_libraries(${target} PRIVATE pdamp_scenarios pdamp_containers pdamp_analysis pdamp_results pdamp_engine pdamp_geometry
                                            GTest::gtest_main pdamp_warnings)
    target_compile_definitions(${target} PRIVATE PDAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 PDAMP_BINARY_DIR="${PROJECT_BINARY_DIR}")
    if(kind STREQUAL "long")
      gtest_discover_tests(${target} PROPERTIES LABELS "long" DISCOVERY_TIMEOUT 60)
    else()
      gtest_discover_tests(${target} PROPERTIES LABELS "${name}" DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
endforeach()
# tests/apps runs the pdamp program itself.
if(TARGET test_apps AND TARGET pdamp)
  add_dependencies(test_apps pdamp)
endif()
if(TARGET test_apps_long AND TARGET pdamp)
  add_dependencies(test_apps_long pdamp)
endif()
# The README's two commands share one build folder: each must set the options it needs (scripts/configure.sh).
add_test(NAME Scripts.ConfigureOrderGivesEachJobItsOptions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_configure_order.sh)
set_tests_properties(Scripts.ConfigureOrderGivesEachJobItsOptions PROPERTIES LABELS scripts)
# tests/python runs the Python module (python/) against the pdamp program, docs/python.md's example included.
if(TARGET pdamp_python AND TARGET pdamp)
  add_test(NAME Python.ModuleAgainstTheProgram
           COMMAND ${PDAMP_PYTHON_INTERPRETER} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_python_module.py
                   ${PROJECT_BINARY_DIR})
  set_tests_properties(Python.ModuleAgainstTheProgram PROPERTIES LABELS python)
endif()
