include(GoogleTest)

# beltc_add_gtest(NAME SOURCES... LIBS ...)
function(beltc_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${BELTC_WARNINGS})
  target_compile_definitions(${name} PRIVATE BELTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BELTC_BUILD_DIR="${PROJECT_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The Python of the Debian packages the tests use (python3-pandas): Debian's
# own, ahead of any other on the PATH.
find_program(BELTC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT BELTC_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(BELTC_PYTHON ${Python3_EXECUTABLE})
endif()

add_subdirectory(unit)
add_subdirectory(runtime)
add_subdirectory(physics)
add_subdirectory(differential)
add_subdirectory(robustness)
add_subdirectory(errors)
add_subdirectory(golden)
add_subdirectory(cli)
add_subdirectory(docs)
add_subdirectory(report)
