cmake_minimum_required(VERSION 3.25)
project(prehend VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Behaviour-based reach-and-grasp animation engine")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PREHEND_BUILD_TESTS "Build the unit tests" ON)
option(PREHEND_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PREHEND_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# Warnings on everywhere; no contraction of a*b+c into FMA so that tracks are
# byte-identical across optimisation levels (determinism, docs/conventions.md).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(PREHEND_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Where the data files live; the program also honours PREHEND_ASSET_DIR at run time.
set(PREHEND_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets" CACHE PATH "Prehend data directory")

add_subdirectory(engine)
add_subdirectory(motor)
add_subdirectory(behaviors)
add_subdirectory(plans)
add_subdirectory(analysis)
add_subdirectory(cli)

if(PREHEND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
