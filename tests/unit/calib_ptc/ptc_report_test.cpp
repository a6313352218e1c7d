// The report: JSON with nulls and reasons for unidentifiable parameters, CSVs and PNGs
// written atomically (nothing left behind), and a missing directory refused.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "rv/calib/ptc_report.hpp"
#include "rv/core/error.hpp"
#include "scratch_dir.hpp"

using namespace rv::calib;

namespace {

PtcChannelSeries small_series() {
  PtcChannelSeries s{.channel = "g", .points = {}, .floor_pixels = 0};
  for (int k = 1; k <= 30; ++k) {
    const double e = 100.0 * k;
    PtcPoint p;
    p.exposure_s = 0.001 * k;
    p.dark_mean_dn = 50.0;
    p.dark_variance_dn2 = 2.0;
    p.mean_dn = 50.0 + 0.5 * std::min(e, 2500.0);
    p.variance_dn2 = e > 2500.0 ? 0.0 : 0.25 * e + 2.0;
    s.points.push_back(p);
  }
  return s;
}

}  // namespace

TEST_CASE("the report holds every parameter, nulls with reasons, and the files are written") {
  PtcReport report;
  report.channels.push_back(analyse_ptc_channel(small_series()));
  PtcChannelSeries one = small_series();
  one.channel = "r";
  one.points.resize(1);
  report.channels.push_back(analyse_ptc_channel(one));
  const nlohmann::json j = to_json(report);
  CHECK(j["schema"] == "rv.calib.ptc");
  const auto& g = j["channels"][0]["parameters"];
  CHECK(g["system_gain_dn_per_e"]["value"].get<double>() == doctest::Approx(0.5));
  CHECK(g["quantum_efficiency"]["value"].is_null());
  const auto& r = j["channels"][1]["parameters"];
  CHECK(r["system_gain_dn_per_e"]["value"].is_null());
  CHECK(r["system_gain_dn_per_e"]["unidentifiable"] == true);
  CHECK_FALSE(r["system_gain_dn_per_e"]["note"].get<std::string>().empty());
  CHECK(j["channels"][0]["fits"]["gain"]["iterations"].size() >= 1);

  rv::test::TempDir dir("calib-ptc-report");
  const auto files = write_ptc_report(report, dir.path());
  for (const char* name : {"ptc-points.csv", "ptc-fit-trace.csv", "ptc-g.png", "linearity-g.png",
                           "ptc-r.png", "ptc-fit-cost.png", "ptc-fit-time.png"}) {
    CAPTURE(name);
    CHECK(std::filesystem::file_size(dir.path() / name) > 0);
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path()))
    ++entries;
  CHECK(entries == files.size());  // no temporaries left behind
  std::ifstream csv(dir.path() / "ptc-points.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("channel,index,exposure_s", 0) == 0);
  CHECK_THROWS_WITH_AS(write_ptc_report(report, dir.path() / "missing"),
                       doctest::Contains("does not exist"), rv::Error);
}
