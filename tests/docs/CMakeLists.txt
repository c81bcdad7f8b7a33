# docs/language.md's property tables are printed from the elements' schemas;
# this test fails when they differ (regenerate with scripts/update-golden).
add_executable(language_tables language_tables.cpp)
target_link_libraries(language_tables PRIVATE beltc_compiler)
target_compile_options(language_tables PRIVATE ${BELTC_WARNINGS})
add_test(NAME docs.language_tables
         COMMAND language_tables --check ${PROJECT_SOURCE_DIR}/docs/language.md)
# docs/results.md's five-line pandas example, run on the reference drive's summary.json.
add_test(NAME docs.pandas_example
         COMMAND ${BELTC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pandas_example.py
                 $<TARGET_FILE:beltc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pandas)
