# The raw tests read the DNGs back with LibRaw (as the decoder will) and with libtiff (to see
# the tags themselves). Imported targets are local to the directory that found them (host/),
# hence the look-ups here. tiff_messages.hpp is private to rv_raw; one test uses it directly.
# The decoder links the thread-safe libraw_r, and so do the tests (one LibRaw per process).
find_package(TIFF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBRAW_R REQUIRED IMPORTED_TARGET libraw_r)
rv_add_test_suite(rv_test_raw
  SOURCES raw_mosaic_test.cpp dng_writer_test.cpp dng_libraw_roundtrip_test.cpp
  LIBS rv_raw TIFF::TIFF PkgConfig::LIBRAW_R)
target_include_directories(rv_test_raw PRIVATE ${PROJECT_SOURCE_DIR}/host/raw/src)

# The decoder: real files from ../shared/data/raw (RV_SHARED_RAW_DIR), the rig's DNGs,
# damaged files, isolation in a child process, the EXR layouts.
# Without that directory (a bare clone) the real-file cases are left out, and CMake says so.
set(RV_SHARED_RAW_DIR "${PROJECT_SOURCE_DIR}/../shared/data/raw" CACHE PATH
    "Real raw files for the decoder tests (../shared/data/raw)")
rv_add_test_suite(rv_test_raw_decode
  SOURCES raw_decoder_test.cpp raw_decoder_rejects_test.cpp isolated_decode_test.cpp raw_series_test.cpp
          decoded_image_test.cpp raw_identity_test.cpp
  LIBS rv_raw rv_image)
if(EXISTS "${RV_SHARED_RAW_DIR}/canon-powershot-s40.crw")
  target_compile_definitions(rv_test_raw_decode PRIVATE RV_SHARED_RAW_DIR="${RV_SHARED_RAW_DIR}")
else()
  message(STATUS "rv_test_raw_decode: ${RV_SHARED_RAW_DIR} not found; real-file cases left out")
endif()

# Helper of tools/bench/decode_bench.sh: writes a 12-MP rig-like DNG and times LibRaw's own
# open + unpack against decode_raw_file in one process (not a test).
add_executable(rv_raw_decode_bench decode_bench_tool.cpp)
target_link_libraries(rv_raw_decode_bench PRIVATE rv_raw PkgConfig::LIBRAW_R)
rv_set_warnings(rv_raw_decode_bench)
