beltc_add_gtest(unit_tests
  SOURCES units_test.cpp parser_test.cpp checker_test.cpp geometry_test.cpp kernels_test.cpp
          dual_test.cpp
          cpp_writer_test.cpp
  LIBS beltc_codegen beltc_interpreter)
