// Decoding in a child process: a normal decode comes back whole, a refusal comes back as the
// same rv::Error, a crash and a timeout become rv::Errors naming the file and the signal.
#include <doctest/doctest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "raw_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/raw/isolated_decode.hpp"

namespace rv::raw {
namespace {

using test::make_test_metadata;
using test::make_test_mosaic;
using test::TempDir;

std::string isolated_error(const std::string& file, const std::function<DecodedRaw()>& work,
                           double timeout_s) {
  try {
    (void)run_decode_isolated(file, work, timeout_s);
  } catch (const Error& error) {
    CHECK(error.context().file == file);
    return error.what();
  }
  FAIL("no error from the isolated decode of " << file);
  return {};
}

TEST_CASE("an isolated decode returns the same mosaic and metadata as a direct one") {
  const TempDir dir("raw-isolated");
  const auto mosaic = make_test_mosaic(40, 30, CfaPattern::grbg);
  write_dng(dir / "rig.dng", mosaic, make_test_metadata());
  const auto direct = decode_raw_file(dir / "rig.dng");
  const auto isolated = decode_raw_file_isolated(dir / "rig.dng", {}, 30.0);
  CHECK(isolated.mosaic.dn == mosaic.dn);
  CHECK(isolated.mosaic.cfa == mosaic.cfa);
  CHECK(isolated.mosaic.black_level_dn == direct.mosaic.black_level_dn);
  CHECK(isolated.mosaic.white_level_dn == direct.mosaic.white_level_dn);
  CHECK(isolated.mosaic.bits_per_sample == direct.mosaic.bits_per_sample);
  CHECK(isolated.metadata.white_level_dn ==
        direct.metadata.white_level_dn);  // so saturated(i) agrees
  CHECK(raw_metadata_to_json(isolated.metadata) == raw_metadata_to_json(direct.metadata));
}

TEST_CASE("an isolated refusal keeps the decoder's message and field") {
  const TempDir dir("raw-isolated-refusal");
  const auto message = isolated_error((dir / "none.nef").string(),
                                      [&] { return decode_raw_file(dir / "none.nef"); }, 30.0);
  CHECK(message.find("none.nef: cannot open raw file") != std::string::npos);
  const auto field = isolated_error(
      "x.dng",
      []() -> DecodedRaw {
        throw Error(
            {.file = "x.dng", .field = "iso", .expected = "a finite number >= 0", .got = "nan"},
            "damaged metadata");
      },
      30.0);
  CHECK(field == "x.dng: field 'iso': damaged metadata: expected a finite number >= 0, got nan");
}

TEST_CASE("a decode that crashes is reported with the signal, and the caller carries on") {
  const auto message = isolated_error(
      "crash.nef",
      []() -> DecodedRaw {
        ::raise(SIGSEGV);  // stands in for a decoder bug on a hostile file
        return {};
      },
      30.0);
  CHECK(message.find("crash.nef: decode crashed: the decoding process was killed by signal") !=
        std::string::npos);
  CHECK(message.find("SIGSEGV") != std::string::npos);
  const auto abort_message = isolated_error(
      "abort.nef", []() -> DecodedRaw { std::abort(); }, 30.0);
  CHECK(abort_message.find("SIGABRT") != std::string::npos);
}

TEST_CASE("a decode past its time limit is killed and reported") {
  const auto start = std::chrono::steady_clock::now();
  const auto message = isolated_error(
      "slow.nef",
      []() -> DecodedRaw {
        ::sleep(20);  // stands in for a decoder stuck on a hostile file
        return {};
      },
      0.05);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(message.find("slow.nef: decode timed out after 0.05") != std::string::npos);
  CHECK(message.find("the decoding process was killed") != std::string::npos);
  CHECK(elapsed_s < 5.0);  // killed at the limit, not after the 20 s sleep
}

TEST_CASE("a real decode with a time limit of about 0 s times out") {
  const TempDir dir("raw-isolated-zero");
  write_dng(dir / "rig.dng", make_test_mosaic(22, 22, CfaPattern::rggb), make_test_metadata());
  try {
    (void)decode_raw_file_isolated(dir / "rig.dng", {}, 1e-6);
    FAIL("a 1 us limit did not time out");
  } catch (const Error& error) {
    CHECK(std::string(error.what()).find("decode timed out") != std::string::npos);
  }
}

TEST_CASE("the time limit must be a finite positive number") {
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    CHECK_THROWS_WITH_AS((void)run_decode_isolated(
                             "x", [] { return DecodedRaw{}; }, bad),
                         doctest::Contains("field 'timeout_s'"), Error);
  }
}

TEST_CASE("an isolated decode is whole whatever the length of the metadata before the DNs") {
  // The metadata JSON has any length; the DNs after it must come back bit for bit and aligned.
  const TempDir dir("raw-isolated-align");
  const auto mosaic = make_test_mosaic(24, 24, CfaPattern::rggb);
  for (const std::string serial : {"A", "AB", "ABC", "ABCD", "ABCDEFG"}) {
    auto metadata = make_test_metadata();
    metadata.serial = serial;
    write_dng(dir / "s.dng", mosaic, metadata);
    const auto isolated = decode_raw_file_isolated(dir / "s.dng", {}, 30.0);
    CHECK(isolated.metadata.serial == serial);
    CHECK(isolated.mosaic.dn == mosaic.dn);
  }
}

TEST_CASE("a batch decodes in several processes, keeps the order, and reports the first bad file") {
  const TempDir dir("raw-isolated-batch");
  std::vector<std::filesystem::path> paths;
  std::vector<RawMosaic> written;
  for (int i = 0; i < 5; ++i) {
    written.push_back(make_test_mosaic(24 + 2 * static_cast<std::size_t>(i), 24, CfaPattern::rggb));
    paths.push_back(dir / ("f" + std::to_string(i) + ".dng"));
    write_dng(paths.back(), written.back(), make_test_metadata());
  }
  for (const unsigned processes : {1U, 2U, 3U}) {
    const auto decoded = decode_raw_files_isolated(paths, processes);
    REQUIRE(decoded.size() == paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i)
      CHECK(decoded[i].mosaic.dn == written[i].dn);
  }
  // Two bad files: whatever finishes first, the error names the first one in order.
  {
    std::ofstream(dir / "f1.dng", std::ios::trunc) << "not a raw file";
    std::ofstream(dir / "f3.dng", std::ios::trunc) << "not one either";
  }
  for (const unsigned processes : {1U, 2U, 4U}) {
    CHECK_THROWS_WITH_AS((void)decode_raw_files_isolated(paths, processes),
                         doctest::Contains("f1.dng"), Error);
  }
  CHECK_THROWS_WITH_AS((void)decode_raw_files_isolated(paths, 0), doctest::Contains("processes"),
                       Error);
}

}  // namespace
}  // namespace rv::raw
