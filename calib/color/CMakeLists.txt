# rv_calib_color: colour calibration with the ColorChecker (issue 7): chart location (OpenCV
# mcc detector or sidecar corners), patch sampling on calibrated band radiance, spectral
# prediction of every patch, Ceres fits camera → XYZ (3×3, root-polynomial, optional ΔE00
# objective) with leave-one-out, exposure and conditioning checks, the camera-sensitivity
# refinement, the illuminant estimate at the chart, OpenCV's ccm as a peer, and the report.
# Models and sources: docs/reference/colour-calibration.md; format:
# docs/formats/colour-calibration.md.
# rv_calib_color_model: the fitted model alone (types, rv.calib.colour/1 read/write, apply), so
# that a render or composite applies a colour calibration without linking the fitters (issue
# 23). Depends on core and colour only.
add_library(rv_calib_color_model STATIC model/src/colour_model.cpp model/src/colour_model_json.cpp)
target_include_directories(rv_calib_color_model PUBLIC model/include)
target_link_libraries(rv_calib_color_model PUBLIC rv_core rv_color nlohmann_json::nlohmann_json)
rv_set_warnings(rv_calib_color_model)

find_package(Ceres REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs mcc)
add_library(rv_calib_color STATIC
  src/checker_layout.cpp
  src/patch_sampling.cpp
  src/checker_detection.cpp
  src/checker_prediction.cpp
  src/colour_fit.cpp
  src/ccm_peer.cpp
  src/illuminant_estimate.cpp
  src/checker_calibration.cpp
  src/colour_json.cpp
  src/checker_validation.cpp
  src/sensitivity_refinement.cpp
  src/checker_report.cpp)
target_include_directories(rv_calib_color PUBLIC include PRIVATE src)
target_link_libraries(rv_calib_color
  PUBLIC rv_calib_color_model rv_core rv_spectral rv_color rv_image nlohmann_json::nlohmann_json
  PRIVATE rv_report Ceres::ceres opencv_core opencv_imgproc opencv_imgcodecs opencv_mcc)
rv_set_warnings(rv_calib_color)
