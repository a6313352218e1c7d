# rv_bundle: the calibrated hemisphere bundle of one capture (issue 9): the capture's time,
# place and weather read from the session (read-only), the calibration set (TOML), the chain
# decode -> radiometric -> unwarp -> merge -> sky fill -> closure, and bundle.json + sky.exr
# (+ at-range.exr) written as a whole, with the reader the renderer validates them with.
# Format: docs/formats/bundle.md.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_library(rv_bundle STATIC
  src/capture_context.cpp
  src/card_images.cpp
  src/calibration_set.cpp
  src/time_conversion.cpp
  src/build_bundle.cpp
  src/read_bundle.cpp
  src/sun_profile.cpp)
target_include_directories(rv_bundle PUBLIC include PRIVATE src)
target_link_libraries(rv_bundle PUBLIC rv_core rv_unwarp nlohmann_json::nlohmann_json
                      PRIVATE rv_raw rv_image rv_report rv_sphere rv_skyfill rv_sun rv_spectral rv_calib_radiometric
                              rv_calib_mirror rv_rig_config rv_session_store rv_ingest PkgConfig::SQLITE3)
rv_set_warnings(rv_bundle)
