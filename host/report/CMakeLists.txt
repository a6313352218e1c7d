# rv_report: run reports. Every numerical tool reports its error against its run time as
# JSON, CSV and a PNG plot (DESIGN.md, "Numbers to report"); docs/formats/run-report.md
# describes the files. OpenCV draws and encodes the plots and stays private: the public
# headers use only the standard library and nlohmann::json. The HTML report of a run folder
# (html_report, run_report*) is described in docs/formats/demo-report.md.
add_library(rv_report
  src/line_plot.cpp
  src/convergence_report.cpp
  src/html_report.cpp
  src/run_report.cpp
  src/run_report_support.cpp
  src/run_report_sphere.cpp
  src/run_report_calibration.cpp
  src/run_report_validation.cpp)
target_include_directories(rv_report PUBLIC include)
target_link_libraries(rv_report
  PUBLIC rv_core nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
rv_set_warnings(rv_report)
