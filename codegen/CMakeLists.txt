# The code generator: IR -> C++.
add_library(beltc_codegen STATIC cpp_writer.cpp emit.cpp print_cpp.cpp)
target_include_directories(beltc_codegen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(beltc_codegen PUBLIC beltc_compiler)
target_compile_options(beltc_codegen PRIVATE ${BELTC_WARNINGS})
