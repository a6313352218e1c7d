// Matching card files to captures: the fitted camera clock offset, order preservation,
// test shots between captures, bursts within one second, missing images.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "rv/core/error.hpp"
#include "rv/ingest/card_matching.hpp"

namespace rv::ingest {
namespace {

constexpr double kT0 = 1781000000.0;  // 2026-06-09, s since 1970

TEST_CASE("a camera clock hours off UTC, test shots between captures, one image missing") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.6, 0.6);  // EXIF whole seconds, shutter lag
  const double offset = 3 * 3600.0 + 17.0;
  std::vector<CaptureTime> captures;
  std::vector<CardFile> files;
  std::uint32_t counter = 500;
  for (int k = 0; k < 12; ++k) {
    const double t = kT0 + 45.0 * k;
    captures.push_back({k + 1, t});
    if (k == 7)
      continue;  // this image never reached the card
    files.push_back({"DSC_" + std::to_string(counter) + ".NEF",
                     std::round(t + offset + jitter(random)), counter});
    ++counter;
    if (k % 4 == 1) {  // a test shot 20 s after the capture
      files.push_back(
          {"DSC_" + std::to_string(counter) + ".NEF", std::round(t + 20 + offset), counter});
      ++counter;
    }
  }
  const CardMatching m = match_card_files(captures, files, 2.0);
  REQUIRE(m.clock_offset_s);
  CHECK(std::abs(*m.clock_offset_s - offset) < 1.0);
  REQUIRE(m.matches.size() == 11);
  for (const auto& match : m.matches) {
    CHECK(std::abs(match.residual_s) <= 2.0);
    CHECK(files[match.file].path.find("DSC_") == 0);
  }
  REQUIRE(m.unmatched_captures.size() == 1);
  CHECK(m.unmatched_captures[0] == 8);
  CHECK(m.unmatched_files.size() == 3);  // the three test shots
  CHECK(m.warnings.empty());
}

TEST_CASE("a burst within one second is matched in frame-counter order") {
  // Three captures 0.3 s apart: EXIF gives them the same second, the counter tells them apart.
  const std::vector<CaptureTime> captures = {{1, kT0}, {2, kT0 + 0.3}, {3, kT0 + 0.6}};
  const std::vector<CardFile> files = {
      {"c.nef", kT0 + 100, 12}, {"a.nef", kT0 + 100, 10}, {"b.nef", kT0 + 100, 11}};
  const CardMatching m = match_card_files(captures, files, 2.0);
  REQUIRE(m.matches.size() == 3);
  CHECK(files[m.matches[0].file].path == "a.nef");
  CHECK(files[m.matches[1].file].path == "b.nef");
  CHECK(files[m.matches[2].file].path == "c.nef");
  for (const auto& match : m.matches)
    CHECK_FALSE(match.order_by_name);
  // Without counters the order rests on the names, and the report says so.
  std::vector<CardFile> bare = files;
  for (auto& f : bare)
    f.image_number.reset();
  const CardMatching n = match_card_files(captures, bare, 2.0);
  REQUIRE(n.matches.size() == 3);
  CHECK(bare[n.matches[0].file].path == "a.nef");
  CHECK(n.matches[0].order_by_name);
}

TEST_CASE(
    "a frame counter going backwards is reported, no files gives no offset, bad tolerance "
    "refused") {
  const std::vector<CaptureTime> captures = {{1, kT0}, {2, kT0 + 60}};
  const std::vector<CardFile> files = {{"a.nef", kT0 + 5, 900}, {"b.nef", kT0 + 65, 3}};
  const CardMatching m = match_card_files(captures, files, 2.0);
  REQUIRE(m.matches.size() == 2);
  REQUIRE(m.warnings.size() == 1);
  CHECK(m.warnings[0].find("from 900 to 3") != std::string::npos);

  const CardMatching none = match_card_files(captures, {}, 2.0);
  CHECK_FALSE(none.clock_offset_s);
  CHECK(none.unmatched_captures.size() == 2);

  const CardMatching single = match_card_files({{1, kT0}}, {{"x.nef", kT0 + 7, std::nullopt}}, 2.0);
  CHECK(single.matches.size() == 1);
  CHECK(single.warnings.back().find("single") != std::string::npos);

  CHECK_THROWS_AS((void)match_card_files(captures, files, 0.0), Error);
  CHECK_THROWS_AS((void)match_card_files(captures, files, std::nan("")), Error);
}

}  // namespace
}  // namespace rv::ingest
