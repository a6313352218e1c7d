# rv_calib_radiometric: absolute radiometric calibration from a Hoffman-sphere series (issue 6):
# source certificates and band radiance, block means of the raw frames, the Ceres fit of
# responsivity, black level, dark current, shutter-speed table, non-linearity and radial
# vignetting with uncertainties, the calibration JSON + flat-field EXR, and its application
# to raw frames (band radiance with per-pixel uncertainty). Model and sources:
# docs/reference/radiometric-calibration.md; formats: docs/formats/radiometric-calibration.md.
# The fit never reuses the virtual rig's sensor model (DESIGN.md, "Honest validation").
# rv_calib_radiometric_model: the calibration as its file holds it (types, JSON read/write, the
# flat field, the source certificate and camera responses) and its application to raw frames
# with the propagated uncertainty — what the bundle links, without the Ceres fit (issue 23).
add_library(rv_calib_radiometric_model STATIC
  model/src/source_certificate.cpp
  model/src/vignetting_model.cpp
  model/src/radiometric_json.cpp
  model/src/radiometric_json_read.cpp
  model/src/calibration_covariance.cpp
  model/src/flat_field.cpp
  model/src/apply_calibration.cpp)
target_include_directories(rv_calib_radiometric_model PUBLIC model/include PRIVATE model/src)
target_link_libraries(rv_calib_radiometric_model
  PUBLIC rv_core rv_raw rv_image rv_spectral nlohmann_json::nlohmann_json)
rv_set_warnings(rv_calib_radiometric_model)

find_package(Ceres REQUIRED)
add_library(rv_calib_radiometric STATIC
  src/sphere_blocks.cpp
  src/variance_model.cpp
  src/sphere_covariance.cpp
  src/sphere_fit.cpp
  src/sphere_report.cpp)
target_include_directories(rv_calib_radiometric PUBLIC include PRIVATE src)
target_link_libraries(rv_calib_radiometric
  PUBLIC rv_calib_radiometric_model rv_core rv_raw rv_image rv_spectral nlohmann_json::nlohmann_json
  PRIVATE rv_report Ceres::ceres)
rv_set_warnings(rv_calib_radiometric)
