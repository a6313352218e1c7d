#pragma once
// Helpers for the sensor tests: the real receiver logs in ../shared/data/gnss (gpsd's test
// logs, BSD-2-Clause, see COPYING.gpsd there) and a replay that feeds a log through the line
// splitter as a serial transport would, one line per 100 ms of simulated monotonic time.
#include <doctest/doctest.h>

#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "rv/firmware/transport/line_splitter.hpp"

namespace rv::firmware::sensors::test {

inline std::optional<std::string> read_gnss_log(const std::string& name) {
  const std::string path = std::string(RV_SHARED_DATA_DIR) + "/gnss/" + name;
  std::ifstream file(path, std::ios::binary);
  if (!file)
    return std::nullopt;
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

inline constexpr std::int64_t line_interval_ns = 100'000'000;

// Feeds every line that is not a gpsd log comment ('#') to feed(line, monotonic_ns).
template <typename Feed>
void replay(std::string_view log, Feed&& feed) {
  rv::firmware::transport::LineSplitter splitter(4096);
  std::int64_t monotonic_ns = 0;
  splitter.feed(log, [&](std::string_view line) {
    if (!line.empty() && line.front() == '#')
      return;
    monotonic_ns += line_interval_ns;
    feed(line, monotonic_ns);
  });
}

}  // namespace rv::firmware::sensors::test

// Skips the rest of a test case when the shared data folder is missing.
#define RV_REQUIRE_GNSS_LOG(variable, name)                                              \
  const auto variable = ::rv::firmware::sensors::test::read_gnss_log(name);              \
  if (!variable) {                                                                       \
    MESSAGE("skipped: " << RV_SHARED_DATA_DIR << "/gnss/" << name << " is not present"); \
    return;                                                                              \
  }
