# The front end: syntax tree, checker, lowering, IR.
add_library(beltc_compiler STATIC
  source.cpp
  diagnostics.cpp
  units.cpp
  syntax.cpp
  schema.cpp
  property_reader.cpp
  check.cpp
  feasibility.cpp
  layout.cpp
  elements/elements.cpp
  elements/belt.cpp
  elements/pulley.cpp
  elements/rotor.cpp
  elements/coupling.cpp
  elements/tensioner.cpp
  elements/mechanical_tensioner.cpp
  elements/hydraulic_tensioner.cpp
  elements/excitation.cpp
  elements/analysis.cpp
  elements/rig.cpp
  elements/slip.cpp
  elements/tensioner_equations.cpp
  elements/excitation_equations.cpp
  elements/pulley_equations.cpp
  elements/span_equations.cpp
  elements/rotor_equations.cpp
  elements/slip_equations.cpp
  elements/documentation.cpp
  timeseries.cpp
  lower.cpp
  ir_print.cpp
  results.cpp
  description.cpp
  kernels.cpp
  equations.cpp
  equation_builder.cpp
  drive_equations.cpp
  hash.cpp
  frontend.cpp)
target_include_directories(beltc_compiler PUBLIC ${PROJECT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(beltc_compiler PUBLIC beltc_runtime PRIVATE beltc_grammar nlohmann_json::nlohmann_json)
target_compile_options(beltc_compiler PRIVATE ${BELTC_WARNINGS})
target_compile_definitions(beltc_compiler PUBLIC BELTC_VERSION="${PROJECT_VERSION}")
# syntax.cpp includes ANTLR's headers, which do not compile as C++20 with char8_t.
set_source_files_properties(syntax.cpp PROPERTIES COMPILE_OPTIONS "-fno-char8_t")
