# The HTML report of every example with analyses, in headless Chromium
# (report_test.py); screenshots in build/report-screenshots/<example>/.
file(GLOB examples ${PROJECT_SOURCE_DIR}/examples/*.belt)
foreach(drive ${examples})
  get_filename_component(name ${drive} NAME_WE)
  file(READ ${drive} text)
  if(NOT text MATCHES "analysis [A-Za-z_][A-Za-z_0-9]* *{")
    continue()
  endif()
  # The reference drive's report also decimated (to a tenth of its samples).
  set(decimate)
  if(name STREQUAL "reference")
    set(decimate --decimate 300000)
  endif()
  add_test(NAME report.${name}
    COMMAND ${BELTC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py
            --beltc $<TARGET_FILE:beltc> --drive ${drive} ${decimate}
            --work ${CMAKE_CURRENT_BINARY_DIR}/work/${name}
            --shots ${PROJECT_BINARY_DIR}/report-screenshots/${name})
  set_tests_properties(report.${name} PROPERTIES TIMEOUT 600)
endforeach()
