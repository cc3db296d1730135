# Splinewave — multiresolution compression and reconstruction of uniformly sampled data.
# SPDX-License-Identifier: AGPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(splinewave VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPLINEWAVE_BUILD_GUI "Build the Qt studio (splinewave_ui, splinewave-studio)" ON)
option(SPLINEWAVE_BUILD_TESTS "Build the GoogleTest/QtTest suites" ON)
option(SPLINEWAVE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPLINEWAVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra)
if(SPLINEWAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where tests and benchmarks find the real data (never the working folder).
set(SPLINEWAVE_SAMPLE_DATA_DIR ${CMAKE_SOURCE_DIR}/sample_data)

add_subdirectory(core)
if(SPLINEWAVE_BUILD_GUI AND EXISTS ${CMAKE_SOURCE_DIR}/ui/src)
  add_subdirectory(ui)
else()
  set(SPLINEWAVE_BUILD_GUI OFF)
endif()
add_subdirectory(app)
if(SPLINEWAVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
