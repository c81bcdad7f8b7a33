# The model against closed forms (issue: physics tests a-d).
beltc_add_gtest(physics_tests SOURCES physics_tests.cpp tensioner_tests.cpp rig_tests.cpp coupling_tests.cpp slip_tests.cpp design_tests.cpp jacobian_tests.cpp modes_tests.cpp LIBS beltc_interpreter beltc_design)
target_include_directories(physics_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
