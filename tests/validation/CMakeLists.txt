# Validations against the virtual rig that need many seeded trials. Each is a program that
# writes its JSON + CSV + PNG report (run by tools/validate/*.sh into docs/validation) and a
# CTest that runs it with the issue's trial count and checks its verdict.
set(RV_RADIOMETRIC_TEST_DIR ${PROJECT_SOURCE_DIR}/tests/unit/calib_radiometric)
add_executable(rv_validate_radiometric radiometric_coverage.cpp ${RV_RADIOMETRIC_TEST_DIR}/sphere_sim.cpp)
target_include_directories(rv_validate_radiometric PRIVATE ${RV_RADIOMETRIC_TEST_DIR})
target_link_libraries(rv_validate_radiometric PRIVATE rv_calib_radiometric rv_sim_sensor rv_sim_captures rv_report)
rv_set_warnings(rv_validate_radiometric)
add_test(NAME validation.radiometric_coverage
         COMMAND rv_validate_radiometric ${CMAKE_CURRENT_BINARY_DIR}/radiometric 40)
set_tests_properties(validation.radiometric_coverage PROPERTIES
                     ENVIRONMENT "RV_DATA_DIR=${RV_SOURCE_DATA_DIR}" TIMEOUT 900)
