# rv_raw: raw sensor mosaics (Bayer CFA, black and white levels), writing them as DNG files
# through libtiff, so that the virtual rig's captures go through LibRaw like any camera's,
# and decoding camera raw files with LibRaw (thread-safe libraw_r), isolated in a child
# process when asked. Formats: docs/formats/dng.md, docs/formats/decoded-raw.md; checks:
# docs/reference/raw-decoding.md. libtiff and LibRaw stay private: the public headers use
# only the standard library, rv_core and rv_image.
find_package(TIFF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBRAW_R REQUIRED IMPORTED_TARGET libraw_r)
add_library(rv_raw STATIC
  src/raw_mosaic.cpp
  src/tiff_messages.cpp
  src/dng_writer.cpp
  src/libraw_checks.cpp
  src/container_truncation.cpp
  src/huge_pages.cpp
  src/raw_decoder.cpp
  src/decoded_image.cpp
  src/isolated_decode.cpp
  src/raw_identity.cpp
  src/raw_series.cpp)
target_include_directories(rv_raw PUBLIC include)
target_link_libraries(rv_raw
  PUBLIC rv_core rv_image
  PRIVATE TIFF::TIFF PkgConfig::LIBRAW_R)
rv_set_warnings(rv_raw)

# Fuzz target over the in-memory decode entry point (LibRaw open_buffer); seeds in
# tests/fuzz/raw_decode_fuzz/.
rv_add_fuzzer(raw_decode_fuzz SOURCES fuzz/raw_decode_fuzz.cpp LIBS rv_raw)
