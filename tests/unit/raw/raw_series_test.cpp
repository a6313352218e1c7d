#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rv/core/error.hpp"
#include "rv/raw/raw_series.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;

TEST_CASE("raw series: natural order, raw/ preferred, hidden files and the manifest left out") {
  rv::test::TempDir dir("raw-series");
  for (const char* name :
       {"sphere-10.dng", "sphere-9.dng", "sphere-010b.dng", "dark-2.dng", ".DS_Store"})
    std::ofstream(dir.path() / name) << "x";
  std::ofstream(dir.path() / "manifest.json") << "{}";
  fs::create_directory(dir.path() / "sub");  // folders are not frames
  std::vector<std::string> names;
  for (const fs::path& f : rv::raw::list_raw_series(dir.path()))
    names.push_back(f.filename().string());
  CHECK(names ==
        std::vector<std::string>{"dark-2.dng", "sphere-9.dng", "sphere-10.dng", "sphere-010b.dng"});
  CHECK(rv::raw::raw_series_folder(dir.path()) == dir.path());

  fs::create_directory(dir.path() / "raw");
  std::ofstream(dir.path() / "raw" / "a.dng") << "x";
  CHECK(rv::raw::raw_series_folder(dir.path()) == dir.path() / "raw");
  REQUIRE(rv::raw::list_raw_series(dir.path()).size() == 1);
  CHECK_THROWS_AS(rv::raw::list_raw_series(dir.path() / "absent"), rv::Error);
}

TEST_CASE("natural_less: digit runs as numbers, leading zeros ignored, a strict weak order") {
  using rv::raw::natural_less;
  CHECK(natural_less("a9", "a10"));
  CHECK_FALSE(natural_less("a10", "a9"));
  CHECK(natural_less("a", "a1"));
  CHECK_FALSE(natural_less("a007", "a7"));  // equal numbers: neither is less
  CHECK_FALSE(natural_less("a7", "a007"));
  CHECK(natural_less("a7b", "a7c"));
  CHECK_FALSE(natural_less("x", "x"));
}
