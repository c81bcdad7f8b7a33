# The interpreter: the same kernels, wired at run time from the IR.
add_library(beltc_interpreter STATIC evaluator.cpp interpreted_model.cpp simulate.cpp)
target_include_directories(beltc_interpreter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(beltc_interpreter PUBLIC beltc_compiler beltc_runtime)
target_compile_options(beltc_interpreter PRIVATE ${BELTC_WARNINGS})
