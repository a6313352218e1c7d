# rv_report: line plots, convergence reports (JSON, CSV, PNG), the stopwatch and the HTML run
# report (html_report_test: the document writer; run_report_test: a fake run folder). The tests
# read the PNGs back with OpenCV, so they link imgcodecs themselves (OpenCV's imported targets
# are local to host/, where it was found, so find it again here).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
rv_add_test_suite(rv_test_report
  SOURCES line_plot_test.cpp convergence_report_test.cpp stopwatch_test.cpp html_report_test.cpp
          run_report_test.cpp
  LIBS rv_report opencv_core opencv_imgcodecs)
