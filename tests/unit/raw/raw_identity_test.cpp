// Reading who took a raw file and when, without decoding it (rview ingest's card scan).
#include <doctest/doctest.h>

#include <fstream>

#include "raw_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/raw/raw_identity.hpp"

namespace rv::raw {
namespace {

using test::make_test_metadata;
using test::make_test_mosaic;
using test::TempDir;

TEST_CASE("identity of a DNG: make, model, serial, camera clock, frame counter, exposure") {
  const TempDir dir("raw-identity");
  DngMetadata metadata = make_test_metadata();
  metadata.image_number = 123456;
  write_dng(dir / "a.dng", make_test_mosaic(40, 30, CfaPattern::rggb), metadata);
  const RawIdentity id = read_raw_identity(dir / "a.dng");
  CHECK(id.model.find("D100") != std::string::npos);
  CHECK(id.serial == "SIM-0042");
  REQUIRE(id.timestamp_camera_clock);
  CHECK(*id.timestamp_camera_clock == "2024-06-21T12:34:56");
  REQUIRE(id.image_number);
  CHECK(*id.image_number == 123456U);
  CHECK(id.exposure_s == doctest::Approx(1.0 / 250.0));

  metadata.image_number.reset();
  write_dng(dir / "b.dng", make_test_mosaic(40, 30, CfaPattern::rggb), metadata);
  CHECK_FALSE(read_raw_identity(dir / "b.dng").image_number);
}

TEST_CASE("identity refusals name the file") {
  const TempDir dir("raw-identity-bad");
  std::ofstream(dir / "text.nef") << "not a raw file at all";
  CHECK_THROWS_WITH_AS((void)read_raw_identity(dir / "text.nef"), doctest::Contains("text.nef"),
                       Error);
  CHECK_THROWS_WITH_AS((void)read_raw_identity(dir / "missing.nef"),
                       doctest::Contains("missing.nef"), Error);
}

#ifdef RV_SHARED_RAW_DIR
TEST_CASE("identity of real files: the S40 CRW's camera and clock") {
  const RawIdentity id =
      read_raw_identity(std::filesystem::path(RV_SHARED_RAW_DIR) / "canon-powershot-s40.crw");
  CHECK(id.make == "Canon");
  CHECK(id.model.find("S40") != std::string::npos);
  CHECK(id.timestamp_camera_clock);
}
#endif

}  // namespace
}  // namespace rv::raw
