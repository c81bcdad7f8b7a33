cmake_minimum_required(VERSION 3.22)
project(beltc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(antlr4-runtime REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# -Wno-restrict: GCC 12 reports false positives for `"(" + std::string` (GCC bug 105651).
set(BELTC_WARNINGS -Wall -Wextra -Wpedantic -Wno-restrict)

add_subdirectory(runtime)
add_subdirectory(grammar)
add_subdirectory(compiler)
add_subdirectory(codegen)
add_subdirectory(interpreter)
add_subdirectory(tools)

option(BELTC_BUILD_TESTS "Build the test suite" ON)
if(BELTC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
