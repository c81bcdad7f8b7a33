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
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(BELTC_WARNINGS -Wall -Wextra -Wpedantic)
endif()

# Sanitizers, e.g. -DBELTC_SANITIZE=address,undefined: beltc, the tests and
# the generated programs (tools/CMakeLists.txt) are all built with them, so
# that the whole suite runs under them (scripts/sanitize).
set(BELTC_SANITIZE "" CACHE STRING "sanitizers for every target and generated program, e.g. address,undefined")
set(BELTC_SANITIZE_FLAGS "")
if(BELTC_SANITIZE)
  set(BELTC_SANITIZE_FLAGS -fsanitize=${BELTC_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${BELTC_SANITIZE_FLAGS})
  add_link_options(${BELTC_SANITIZE_FLAGS})
endif()
# The front-end fuzzer (tests/fuzz, libFuzzer: needs clang): every library is
# built with coverage for it (scripts/fuzz).
option(BELTC_FUZZ "Build the libFuzzer target of the front end (clang)" OFF)
if(BELTC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BELTC_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(runtime)
add_subdirectory(grammar)
add_subdirectory(compiler)
add_subdirectory(codegen)
add_subdirectory(interpreter)
add_subdirectory(design)
add_subdirectory(tools)

option(BELTC_BUILD_TESTS "Build the test suite" ON)
if(BELTC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BELTC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
