# The Python module `pdamp` (pybind11, Debian's pybind11-dev) over scenarios/ and results/. It links the same
# static libraries as the pdamp program, so a point run from Python is the program's computation, bit for bit.
# Built into build/python/; `PYTHONPATH=build/python /usr/bin/python3 -c "import pdamp"` (docs/python.md).
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3) # Debian's interpreter, whose numpy (python3-numpy) the module uses
endif()
find_package(pybind11 CONFIG QUIET)
option(PDAMP_PYTHON "Build the Python module (needs pybind11)" ${pybind11_FOUND})
if(NOT PDAMP_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "PDAMP_PYTHON is on but pybind11 was not found (Debian: apt-get install pybind11-dev)")
endif()
message(STATUS "pdamp: Python module for ${PYTHON_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
set(PDAMP_PYTHON_INTERPRETER ${PYTHON_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")

# A shared module needs position-independent code in the static libraries it links. -fno-semantic-interposition
# lets the compiler optimise calls inside them exactly as in the program's position-independent executable
# (Debian's default), so the program's code, and its numbers, stay as they are.
foreach(lib pdamp_core pdamp_results pdamp_geometry pdamp_engine pdamp_containers pdamp_analysis pdamp_scenarios)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

file(GLOB PDAMP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(pdamp_python MODULE NO_EXTRAS ${PDAMP_PYTHON_SOURCES})
target_link_libraries(pdamp_python PRIVATE pdamp_scenarios pdamp_analysis pdamp_results pdamp_engine pdamp_warnings)
# Only the module's entry point is exported: pdamp's symbols stay inside it.
target_link_options(pdamp_python PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_target_properties(pdamp_python PROPERTIES OUTPUT_NAME pdamp LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
                                              LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_compile_definitions(pdamp_python PRIVATE PDAMP_VERSION="${PROJECT_VERSION}")
