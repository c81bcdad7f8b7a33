# For every example, the generated program and the interpreter agree on
# every number they write (summary, summary.json and time series) to a relative 1e-9.
find_package(nlohmann_json 3 REQUIRED)
beltc_add_gtest(differential_tests SOURCES differential_tests.cpp LIBS beltc_tools nlohmann_json::nlohmann_json)
add_dependencies(differential_tests beltc)
