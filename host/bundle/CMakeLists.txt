# rv_bundle: the calibrated hemisphere bundle of one capture (issue 9): the capture's time,
# place and weather read from the session (the store's read-only SessionReader), the
# calibration set (TOML), the chain decode -> radiometric -> unwarp -> merge -> sky fill ->
# closure, and bundle.json + sky.exr (+ at-range.exr) written as a whole. The reader the
# renderer validates them with is rv_bundle_reader. Format: docs/formats/bundle.md.

# rv_bundle_reader: the one reader of bundle.json + sky.exr (issue 23), all a renderer or
# compositor links: no decoding, calibration fitting or session store behind it.
add_library(rv_bundle_reader STATIC src/read_bundle.cpp)
target_include_directories(rv_bundle_reader PUBLIC include)
target_link_libraries(rv_bundle_reader PUBLIC rv_core rv_image nlohmann_json::nlohmann_json PRIVATE rv_sphere)
rv_set_warnings(rv_bundle_reader)

add_library(rv_bundle STATIC
  src/capture_context.cpp
  src/card_images.cpp
  src/calibration_set.cpp
  src/time_conversion.cpp
  src/build_bundle.cpp
  src/sun_profile.cpp)
target_include_directories(rv_bundle PUBLIC include PRIVATE src)
target_link_libraries(rv_bundle PUBLIC rv_bundle_reader rv_core rv_unwarp nlohmann_json::nlohmann_json
                      PRIVATE rv_raw rv_image rv_report rv_sphere rv_skyfill rv_sun rv_spectral rv_calib_radiometric_model
                              rv_calib_mirror_model rv_rig_config rv_session_store)
rv_set_warnings(rv_bundle)
