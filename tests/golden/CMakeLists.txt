# Golden tests: the emitted C++, the IR and the equation IR of every example, and the static
# design and the linear modes of every example with a drive, under version control so that
# reviewers see model changes as diffs. Regenerate with scripts/update-golden.
file(GLOB examples RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples/*.belt)
foreach(drive ${examples})
  get_filename_component(name ${drive} NAME_WE)
  add_test(NAME golden.cpp.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:beltc>;emit;${drive}"
            -DEXPECTED=${PROJECT_SOURCE_DIR}/tests/golden/${name}.cpp -DEXIT_CODE=0
            -DWORKING_DIRECTORY=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/tests/compare_output.cmake)
  add_test(NAME golden.eq.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:beltc>;ir;--equations;${drive}"
            -DEXPECTED=${PROJECT_SOURCE_DIR}/tests/golden/${name}.eq -DEXIT_CODE=0
            -DWORKING_DIRECTORY=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/tests/compare_output.cmake)
  add_test(NAME golden.ir.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:beltc>;ir;${drive}"
            -DEXPECTED=${PROJECT_SOURCE_DIR}/tests/golden/${name}.ir -DEXIT_CODE=0
            -DWORKING_DIRECTORY=${PROJECT_SOURCE_DIR}
            -P ${PROJECT_SOURCE_DIR}/tests/compare_output.cmake)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/golden/${name}.design)
    add_test(NAME golden.design.${name}
      COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:beltc>;design;${drive}"
              -DEXPECTED=${PROJECT_SOURCE_DIR}/tests/golden/${name}.design -DEXIT_CODE=0
              -DWORKING_DIRECTORY=${PROJECT_SOURCE_DIR}
              -P ${PROJECT_SOURCE_DIR}/tests/compare_output.cmake)
  endif()
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/golden/${name}.modes)
    add_test(NAME golden.modes.${name}
      COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:beltc>;modes;${drive}"
              -DEXPECTED=${PROJECT_SOURCE_DIR}/tests/golden/${name}.modes -DEXIT_CODE=0
              -DWORKING_DIRECTORY=${PROJECT_SOURCE_DIR}
              -P ${PROJECT_SOURCE_DIR}/tests/compare_output.cmake)
  endif()
endforeach()
