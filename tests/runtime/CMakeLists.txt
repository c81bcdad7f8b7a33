# runtime tests
beltc_add_gtest(integrator_tests
  SOURCES integrator_tests.cpp hybrid_tests.cpp program_tests.cpp parallel_tests.cpp
  LIBS beltc_runtime)

# The allocation tests count heap allocations: operator new is replaced in the test, and on
# GNU/Linux malloc, calloc and realloc are wrapped at link time so that Eigen's dynamic-size allocations
# (std::malloc, not operator new) are counted too.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_link_options(integrator_tests PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc
    -Wl,--wrap=realloc)
  target_compile_definitions(integrator_tests PRIVATE BELTC_TEST_WRAP_MALLOC=1)
endif()
