rv_add_test_suite(rv_test_calib_ptc
  SOURCES ptc_statistics_test.cpp ptc_analysis_test.cpp ptc_csv_test.cpp emva_reference_test.cpp
          ptc_virtual_rig_test.cpp ptc_report_test.cpp ptc_degeneracy_test.cpp
  LIBS rv_calib_ptc rv_sim_sensor)
# The EMVA 1288 reference data lives in ../shared/data (not in a fresh clone): the test that
# converts it is skipped with a message when the file is absent.
target_compile_definitions(rv_test_calib_ptc PRIVATE
  RV_EMVA1288_DATA="${PROJECT_SOURCE_DIR}/../shared/data/emva1288/EMVA1288_image_data.txt")
