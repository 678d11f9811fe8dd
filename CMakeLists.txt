cmake_minimum_required(VERSION 3.22)
project(pdamp VERSION 0.1.0 LANGUAGES C CXX) # C: CMake's HDF5 lookup test-compiles a C file

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PDAMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PDAMP_BUILD_BENCH "Build the benchmarks in bench/" ON)
# pdamp is built from source on the machine that runs it, so by default it uses that processor's vector units.
# Results are identical run to run on one machine; switch it off for binaries that move between machines.
option(PDAMP_NATIVE "Optimise for this machine's processor (-march=native)" ON)

# Warnings on, for our code only (set per target through pdamp_warnings).
add_library(pdamp_warnings INTERFACE)
target_compile_options(pdamp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
# sqrt and friends never set errno in pdamp, so let the compiler emit them as single instructions (results are
# unchanged; only the errno side effect goes).
target_compile_options(pdamp_warnings INTERFACE -fno-math-errno)
# GCC 12 reports a false -Wrestrict inside libstdc++'s string concatenation at -O3 (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # and a false -Wmaybe-uninitialized inside Eigen's AVX-512 packet code (with -march=native).
  target_compile_options(pdamp_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
if(PDAMP_NATIVE)
  target_compile_options(pdamp_warnings INTERFACE -march=native)
endif()

# Sanitizers for everything built below (docs/reliability.md): PDAMP_SANITIZE for the test suite under
# AddressSanitizer and UndefinedBehaviorSanitizer (any undefined behaviour aborts the test), PDAMP_FUZZ for
# the libFuzzer targets in fuzz/ (clang only; the libraries also get libFuzzer's coverage hooks).
option(PDAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PDAMP_FUZZ "Build the libFuzzer targets in fuzz/ (needs CMAKE_CXX_COMPILER=clang++)" OFF)
if(PDAMP_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PDAMP_FUZZ needs clang and libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(Debian packages clang and libclang-rt-dev)")
endif()
if(PDAMP_SANITIZE OR PDAMP_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PDAMP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
# Bullet's double-precision build: every Bullet scalar is a double, like the rest of pdamp.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# Bullet's headers are third-party: include them as system headers so their warnings stay out of ours.
add_library(pdamp_bullet INTERFACE)
target_link_libraries(pdamp_bullet INTERFACE ${BULLET_LINK_LIBRARIES})
target_include_directories(pdamp_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_compile_options(pdamp_bullet INTERFACE ${BULLET_CFLAGS_OTHER})

add_subdirectory(core)
add_subdirectory(results)
add_subdirectory(geometry)
add_subdirectory(engine)
add_subdirectory(containers)
add_subdirectory(analysis)
add_subdirectory(scenarios)
add_subdirectory(apps/pdamp)
add_subdirectory(python)

if(PDAMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PDAMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PDAMP_FUZZ)
  add_subdirectory(fuzz)
endif()
