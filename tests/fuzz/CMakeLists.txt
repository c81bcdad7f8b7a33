# The front end under libFuzzer (clang; configured by scripts/fuzz).
add_executable(fuzz_frontend fuzz_frontend.cpp)
target_link_libraries(fuzz_frontend PRIVATE beltc_codegen)
target_compile_options(fuzz_frontend PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_frontend PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_frontend PRIVATE BELTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
