# rv_calib_mirror: the mirror-camera models and their calibration (issue 8). The unified
# (Geyer–Daniilidis / Mei) projection with its analytic inverse, the exact model of a
# perspective camera looking into a paraboloid (ray–paraboloid intersection, reflection,
# Newton on the reflection law for the forward projection), chessboard corners through the
# mirror (OpenCV), the rim circle, the Ceres bundle adjustment with covariance, the result
# file (docs/formats/mirror-calibration.md) and the run report. Equations:
# docs/reference/mirror-model.md. It never reuses the virtual rig's optics (rv_sim_optics):
# the simulator is the independent truth it is tested against (DESIGN.md, "Honest validation").
# rv_calib_mirror_model: the models and the files a consumer reads (unified projection and
# lift, the exact paraboloid model, the mirror's orientation, the calibration file's reader),
# without the fits (issue 23): unwarping and the bundle link this, not Ceres or calib3d.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(rv_calib_mirror_model STATIC
  model/src/unified_model.cpp
  model/src/exact_mirror_model.cpp
  model/src/mirror_orientation.cpp
  model/src/mirror_calibration_file.cpp)
target_include_directories(rv_calib_mirror_model PUBLIC model/include)
target_link_libraries(rv_calib_mirror_model PUBLIC rv_core nlohmann_json::nlohmann_json
                      PRIVATE Eigen3::Eigen)
rv_set_warnings(rv_calib_mirror_model)

find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
add_library(rv_calib_mirror STATIC
  src/unified_fit.cpp
  src/chessboard_corners.cpp
  src/grey_image.cpp
  src/rim_circle.cpp
  src/mirror_initialisation.cpp
  src/mirror_calibration.cpp
  src/mirror_calibration_json.cpp
  src/iteration_report.cpp
  src/sun_centroid.cpp
  src/sun_track_fit.cpp
  src/sun_track_json.cpp
  src/sun_day.cpp
  )
target_include_directories(rv_calib_mirror PUBLIC include PRIVATE src)
target_link_libraries(rv_calib_mirror
  PUBLIC rv_calib_mirror_model rv_core rv_sun nlohmann_json::nlohmann_json
  PRIVATE rv_report rv_image rv_raw Ceres::ceres opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
rv_set_warnings(rv_calib_mirror)
