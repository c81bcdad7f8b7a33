# The program cache, results on disk, interruption and resume, end to end
# through beltc and the programs it builds.
beltc_add_gtest(cli_tests SOURCES cli_tests.cpp LIBS beltc_tools)
add_dependencies(cli_tests beltc)
target_compile_definitions(cli_tests PRIVATE BELTC_VERSION="${PROJECT_VERSION}")
# `beltc design` and its files.
find_package(nlohmann_json 3 REQUIRED)
beltc_add_gtest(design_cli_tests SOURCES design_cli_tests.cpp LIBS beltc_tools nlohmann_json::nlohmann_json)
add_dependencies(design_cli_tests beltc)
# summary.json and `beltc report`.
beltc_add_gtest(report_cli_tests SOURCES report_cli_tests.cpp LIBS beltc_tools nlohmann_json::nlohmann_json)
add_dependencies(report_cli_tests beltc)
target_compile_definitions(report_cli_tests PRIVATE BELTC_VERSION="${PROJECT_VERSION}")
