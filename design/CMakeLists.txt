# `beltc design` and `beltc modes`: the static design and the linear modes
# of each operating point, from the interpreter's static equilibrium (and
# its exact Jacobian) and the layout's geometry.
add_library(beltc_design STATIC design.cpp design_output.cpp modes.cpp modes_output.cpp)
target_include_directories(beltc_design PUBLIC ${PROJECT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(beltc_design PUBLIC beltc_interpreter PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(beltc_design PRIVATE ${BELTC_WARNINGS})
