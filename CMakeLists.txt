cmake_minimum_required(VERSION 3.25)
project(glance VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every executable lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(GLANCE_BUILD_UI "Build the renderer, the FLTK viewer and offscreen rendering" ON)
option(GLANCE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GLANCE_BUILD_BENCH "Build glance-bench (Google Benchmark)" ON)
option(GLANCE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GLANCE_NATIVE "Tune everything for the building machine's CPU (-march=native), for local
  benchmarks only: the default build targets baseline x86-64 and picks SIMD kernels at run time
  (core/util/simd_level.h), and both give the same bytes" OFF)
option(GLANCE_FUZZ "Build only the fuzz targets (fuzz/) and the part of glance_core they need,
  instrumented for libFuzzer with ASan and UBSan; needs clang" OFF)

find_package(glm REQUIRED)

# Never fuse a multiply and an add (GCC fuses by default wherever the target has FMA): the
# results must not depend on the CPU or on which SIMD level a kernel runs at.
add_compile_options(-ffp-contract=off)
# Nothing reads errno after a maths call: sqrt then compiles to the instruction alone, without
# a branch to libm for negative arguments (the same correctly rounded result).
add_compile_options(-fno-math-errno)
# One GLM configuration for every translation unit (GLM's default: no GLM_FORCE_* macro in one
# target only), so that a type such as glm::vec3 is the same type everywhere, as the One
# Definition Rule requires; a link-time-optimised build reports any mismatch.

if(GLANCE_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native GLANCE_HAS_MARCH_NATIVE)
  if(GLANCE_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# Warnings are errors on our own targets only.
add_library(glance_warnings INTERFACE)
target_compile_options(glance_warnings INTERFACE -Wall -Wextra -Werror)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+
# (GCC bug 105329); the warning says nothing about our code there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(glance_warnings INTERFACE -Wno-restrict)
endif()
if(GLANCE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLANCE_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure a build folder of its own with -DCMAKE_C_COMPILER=clang "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every finding stops the run (UBSan too); asserts and libstdc++'s bounds checks are on.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -UNDEBUG -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLANCE_SANITIZE)
  target_compile_options(glance_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(glance_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Every header is compiled alone as part of the build (see cmake/header_check.cmake).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(header_check)

if(GLANCE_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(core)
if(GLANCE_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(assets)

if(GLANCE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
