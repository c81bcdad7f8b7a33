# The program cache, results on disk, interruption and resume, end to end
# through beltc and the programs it builds.
beltc_add_gtest(cli_tests SOURCES cli_tests.cpp LIBS beltc_tools)
add_dependencies(cli_tests beltc)
target_compile_definitions(cli_tests PRIVATE BELTC_VERSION="${PROJECT_VERSION}")
