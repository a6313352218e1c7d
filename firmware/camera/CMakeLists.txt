# rv_camera: the camera layer of rigd. One interface (CameraDevice), the real driver on
# libgphoto2's C API (always compiled), the card-only camera (fired, never downloaded) and
# the simulated camera, whose raw files come from a RawSource (e.g. a virtual-rig run). Depends only on rv_core, rv_rig_config and
# libgphoto2. SHA-256 of the downloaded files is the session store's business.
add_library(rv_camera
  src/camera_device.cpp
  src/card_camera.cpp
  src/gphoto2_support.cpp
  src/gphoto2_camera.cpp
  src/gphoto2_settings.cpp
  src/gphoto2_detect.cpp
  src/shutter_lag.cpp
  src/virtual_rig_raw_source.cpp
  src/sim_camera.cpp)
target_include_directories(rv_camera PUBLIC include)
target_link_libraries(rv_camera PUBLIC rv_rig_config rv_core PRIVATE PkgConfig::LIBGPHOTO2)
rv_set_warnings(rv_camera)
