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
  src/progress.cpp
  src/results_directory.cpp
  src/rig.cpp
  src/suggest.cpp
  src/summary_json.cpp
  src/report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
)
target_include_directories(beltc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(beltc_runtime PUBLIC
  Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared Threads::Threads)
target_compile_options(beltc_runtime PRIVATE ${BELTC_WARNINGS})
# summary.json and the report: the library's sources only (no header of it
# includes nlohmann's, so generated programs do not need it).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(beltc_runtime PRIVATE nlohmann_json::nlohmann_json)

# The report's scripts and styles, inlined into every report.html
# (docs/results.md, "The report"): the project's own (report/) and the
# plotting library uPlot, installed from the npm registry by the README's
# set-up command (`npm ci --prefix report`), never at build or run time.
set(BELTC_UPLOT_DIR "${PROJECT_SOURCE_DIR}/report/node_modules/uplot/dist" CACHE PATH
    "the installed uPlot package's dist directory")
if(NOT EXISTS "${BELTC_UPLOT_DIR}/uPlot.iife.min.js")
  message(FATAL_ERROR "${BELTC_UPLOT_DIR}/uPlot.iife.min.js is missing: install the report's "
                      "plotting library with `npm ci --prefix report` (the README's set-up command "
                      "does), or set BELTC_UPLOT_DIR")
endif()
set(report_assets
  "uplot.js=${BELTC_UPLOT_DIR}/uPlot.iife.min.js"
  "uplot.css=${BELTC_UPLOT_DIR}/uPlot.min.css"
  "report.js=${PROJECT_SOURCE_DIR}/report/report.js"
  "report.css=${PROJECT_SOURCE_DIR}/report/report.css")
set(report_asset_files)
foreach(pair IN LISTS report_assets)
  string(REGEX REPLACE "^[^=]*=" "" file "${pair}")
  list(APPEND report_asset_files "${file}")
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  COMMAND ${CMAKE_COMMAND} "-DASSETS=${report_assets}"
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
          -P ${PROJECT_SOURCE_DIR}/report/embed.cmake
  DEPENDS ${report_asset_files} ${PROJECT_SOURCE_DIR}/report/embed.cmake
  COMMENT "Inlining the report's scripts and styles"
  VERBATIM)
