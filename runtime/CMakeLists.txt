# The runtime: element kernels, integrators, events, excitation, analyses, output.
# The generated drive programs and the interpreter both link this library.
add_library(beltc_runtime STATIC
  src/analysis.cpp
  src/excitation.cpp
  src/files.cpp
  src/interrupt.cpp
  src/linear.cpp
  src/output.cpp
  src/parallel.cpp
  src/program.cpp
  src/results_directory.cpp
  src/rig.cpp
  src/suggest.cpp
)
target_include_directories(beltc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(beltc_runtime PUBLIC
  Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Threads::Threads)
target_compile_options(beltc_runtime PRIVATE ${BELTC_WARNINGS})
