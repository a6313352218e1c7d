// The main job's report from a run folder: a fake run folder (small JSON files with numbers
// chosen so that their printed form is known) checks that the page shows the files' numbers,
// that what a run did not produce is said to be missing, that links are relative to the
// report and that a malformed file is an error naming it. The checks compare text exactly: the
// printed form of each number is fixed by format_report_number, so no tolerance is needed.
#include "rv/report/run_report.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <string>

#include "report_test_support.hpp"
#include "rv/core/error.hpp"

namespace {

using rv::report::build_run_report;
using rv::report::test::ScratchDir;

void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

bool contains(const std::string& html, const std::string& needle) {
  return html.find(needle) != std::string::npos;
}

// A run folder with one artefact of each kind the report knows.
void fake_run(const std::filesystem::path& run) {
  write(run / "bundle/sky.png", "png");
  write(run / "bundle/bundle.json", R"({
    "bands": [{"name": "R", "centre_nm": 600.5}, {"name": "G", "centre_nm": 528.25}],
    "closure": {"horizontal_irradiance": [1.234567, 2.5],
                "horizontal_irradiance_sigma": [0.012345, 0.25],
                "sky_fill": {"closure": {"bands": {"R": {"ghi_model": 1.2,
                                                        "ghi_filled_over_model": 1.0288}}}}},
    "stages": [{"stage": "lwir", "ran": false, "seconds": 0.0,
                "detail": "left out: no LWIR frames"}]})");
  write(run / "colorchecker/colour.json", R"({
    "patches": [{"patch": 1, "name": "dark<skin>"}],
    "models": [{"name": "linear-3x3/xyz-least-squares",
                "patches": [{"patch": 1, "delta_e_00": 0.84844614, "delta_e_ab": 0.99459,
                             "used": true}],
                "training": {"delta_e_00": {"mean": 1.1086316, "median": 0.9908013,
                                            "p95": 2.3076882, "max": 2.6632731}}}]})");
  write(run / "ptc.json", R"({"channels": [{"channel": "r", "parameters": {
    "system_gain_dn_per_e": {"value": 0.09350422, "sigma": 0.00168952},
    "temporal_dark_noise_e": {"value": 11.26587, "sigma": 0.2063479}}}]})");
  write(run / "render/furnace.json", R"({"passed": true, "rows": [
    {"reflectance": 0.1, "sampled_relative_error": 3.1846e-05},
    {"reflectance": 0.9, "sampled_relative_error": -7.7429e-05}]})");
  write(run / "render/thermal.json", R"({"passed": false, "rows": [
    {"coating": "diffuse", "error_k": 0.5, "rendered_k": 300.123456,
     "rendered_sigma_k": 0.0307}]})");
  write(run / "colorchecker/validation.json", R"({
    "passed": true, "seed_largest_delta_e_ab": 10.2,
    "renders": {"refined": {"largest_delta_e_ab": 0.2963919, "largest_patch": 8,
                            "patches": [{"patch": 1, "name": "dark_skin",
                                         "delta_e_ab": 0.05465812}]}}})");
  write(run / "spectral-convergence.png", "png");
  write(run / "spectral-convergence.json", R"({"tool": "rview spectrum convergence",
    "points": [{"setting": "20 nm", "parameter": 20, "error": 0.0267465,
                "run_time_s": 6.4397e-05}]})");
  write(run / "render/insert/composite/composite.png", "png");
  write(run / "render/insert/composite/composite.json", R"({"range_m": 123.456,
    "placement": {"azimuth_deg": 12.5, "nested": {"depth_m": 7.25}},
    "bands": [{"band": "R", "contrast": 0.321}]})");
  write(run / "rigd/ingest.json", R"({"schema": "rv.ingest/1",
    "stored": [{"capture_id": 1, "camera": "sky", "file": "s/captures/1/sky-DSC_0001.DNG",
                "status": "verified"}],
    "on_card": [{"capture_id": 1, "camera": "range", "file": "/media/D1X/DSC_0007.NEF",
                 "download_state": "on_card", "residual_s": 0.25}],
    "missing": [{"capture_id": 2, "camera": "range", "download_state": "absent",
                 "problem": "no card file matches"}]})");
  write(run / "stages.json", R"({"schema": "rv.demo-stages/1", "stages": [
    {"name": "bundle", "seconds": 1.5, "detail": "sky & ground"},
    {"name": "render", "seconds": 2.25}, {"name": "report", "seconds": 0.5}]})");
}

}  // namespace

TEST_CASE(
    "report: run report: numbers: fixed 4 significant digits, uncertainties to 2 digits (GUM "
    "7.2.6)") {
  CHECK(rv::report::format_report_number(4.0) == "4");
  CHECK(rv::report::format_report_number(-200000.0) == "-200000");
  CHECK(rv::report::format_report_number(1.234567) == "1.235");
  CHECK(rv::report::format_report_number(0.0935042) == "0.09350");
  CHECK(rv::report::format_report_number(54101.09375) == "54101");
  CHECK(rv::report::format_report_number(2.1032e-12) == "2.103e-12");
  CHECK(rv::report::format_report_number(10938837.43) == "1.094e+07");
  CHECK(rv::report::format_report_value_sigma(0.09350422, 0.00168952) == "0.0935 ± 0.0017");
  CHECK(rv::report::format_report_value_sigma(38393.41, 693.73) == "38393 ± 694");
  CHECK(rv::report::format_report_value_sigma(1.5, 0.0) == "1.500 ± 0");
  CHECK(rv::report::format_report_value_sigma(2.37e-5, 3.7e-15) == "2.370e-05 ± 3.7e-15");
  CHECK_THROWS_AS(rv::report::format_report_number(std::numeric_limits<double>::quiet_NaN()),
                  rv::Error);
  CHECK_THROWS_AS(
      rv::report::format_report_value_sigma(1.0, std::numeric_limits<double>::infinity()),
      rv::Error);
  CHECK_THROWS_AS(rv::report::format_report_value_sigma(1.0, -0.1), rv::Error);
}

TEST_CASE("report: run report: the run report shows the numbers of the run's files") {
  ScratchDir dir;
  fake_run(dir.path());
  const auto doc = build_run_report(dir.path());
  const std::string html = rv::report::render_html(doc);
  // Bundle closure: E ± σ per band, the model ratio.
  CHECK(contains(html, "<td>1.235 ± 0.012</td>"));
  CHECK(contains(html, "<td>2.50 ± 0.25</td>"));
  CHECK(contains(html, "<td>1.029</td>"));
  CHECK(contains(html, "left out: no LWIR frames"));
  // ColorChecker ΔE per patch and its summary rows; the patch name is escaped.
  CHECK(contains(html, "<td>dark&lt;skin&gt;</td>"));
  CHECK(contains(html, "<td>0.8484</td>"));
  CHECK(contains(html, "<td>p95</td><td></td><td></td><td>2.308</td>"));
  // Photon transfer with uncertainties.
  CHECK(contains(html, "<td>0.0935 ± 0.0017</td>"));
  CHECK(contains(html, "<td>11.27 ± 0.21</td>"));
  // Validations: the largest |sampled relative error| is the negative row's.
  CHECK(contains(html, "<td>largest sampled relative error</td><td>7.743e-05</td>"));
  CHECK(contains(html, "<td>300.123 ± 0.031</td>"));
  CHECK(contains(html, "<td>0.2964</td><td>8</td>"));
  CHECK(contains(html, "<td>0.05466</td>"));
  // Error against time: the plot and its points.
  CHECK(contains(html, "src=\"spectral-convergence.png\""));
  CHECK(contains(html, "<td>20 nm</td><td>20</td><td>0.02675</td><td>6.440e-05</td>"));
  // The composite's JSON, whatever its keys, nested objects and arrays of objects included.
  CHECK(contains(html, "<td>range_m</td><td>123.5</td>"));
  CHECK(contains(html, "<td>depth_m</td><td>7.250</td>"));
  CHECK(contains(html, "<caption>composite.json.bands</caption>"));
  CHECK(contains(html, "<td>R</td><td>0.3210</td>"));
  // The capture's images: downloaded, found on a card, missing.
  CHECK(contains(html, "<td>sky</td><td>downloaded by rigd</td><td>verified</td>"));
  CHECK(contains(html,
                 "<td>range</td><td>on its card (on_card)</td><td>matched, residual 0.2500 s</td>"
                 "<td>/media/D1X/DSC_0007.NEF</td>"));
  CHECK(contains(html, "<td>missing</td><td>no card file matches</td>"));
  // Timings with their total (1.5 + 2.25 + 0.5 s), details escaped.
  CHECK(contains(html, "<td>sky &amp; ground</td>"));
  CHECK(contains(html, "<td>total</td><td>4.250</td>"));
  // Nothing this run produced is called missing; what it lacks is.
  const auto missing = doc.missing();
  CHECK(std::find(missing.begin(), missing.end(), "stages.json") == missing.end());
  CHECK(std::find(missing.begin(), missing.end(), "bundle/bundle.json") == missing.end());
  CHECK(std::find(missing.begin(), missing.end(), "mirror-chain/sphere.png") != missing.end());
  CHECK(doc.image_count() == 3);  // sky.png, composite.png, spectral-convergence.png
}

TEST_CASE(
    "report: run report: an empty run folder gives every section and says each was not produced") {
  ScratchDir dir;
  const auto doc = build_run_report(dir.path());
  const std::string html = rv::report::render_html(doc);
  CHECK(doc.image_count() == 0);
  const auto missing = doc.missing();
  for (const char* file :
       {"stages.json", "bundle/bundle.json", "render/*/composite/composite.json", "ptc.json",
        "colorchecker/colour.json", "render/furnace.json", "render/thermal.json",
        "colorchecker/validation.json", "*convergence*.png"})
    CHECK_MESSAGE(std::find(missing.begin(), missing.end(), file) != missing.end(), file);
  // Every section but the introduction has its "not produced" line.
  CHECK(doc.sections.size() == 10);
  std::size_t lines = 0;
  for (auto at = html.find("Not produced by this run"); at != std::string::npos;
       at = html.find("Not produced by this run", at + 1))
    ++lines;
  CHECK(lines == doc.sections.size() - 1);
}

TEST_CASE("report: run report: image links are relative to the folder the report is written to") {
  ScratchDir dir;
  fake_run(dir.path());
  const auto doc = build_run_report(dir.path(), dir / "reports");
  const std::string html = rv::report::render_html(doc);
  CHECK(contains(html, "src=\"../bundle/sky.png\""));
  CHECK(contains(html, "src=\"../render/insert/composite/composite.png\""));
}

TEST_CASE("report: run report: a missing key is an em dash, never a made-up number") {
  ScratchDir dir;
  write(dir / "ptc.json", R"({"channels": [{"channel": "g", "parameters": {}}]})");
  const std::string html = rv::report::render_html(build_run_report(dir.path()));
  CHECK(contains(html, "<td>g</td><td>—</td><td>—</td><td>—</td><td>—</td><td>— / —</td>"));
}

TEST_CASE(
    "report: run report: a malformed or overflowing run artefact is an error naming its file") {
  ScratchDir dir;
  write(dir / "render/thermal.json", R"({"rows": [)");
  try {
    (void)build_run_report(dir.path());
    FAIL("expected rv::Error");
  } catch (const rv::Error& error) {
    CHECK(error.context().file == (dir / "render/thermal.json").string());
    CHECK(contains(error.what(), "thermal.json"));
  }
  std::filesystem::remove(dir / "render/thermal.json");
  write(dir / "stages.json", R"({"stages": [{"name": "x", "seconds": 1e999}]})");
  try {
    (void)build_run_report(dir.path());
    FAIL("expected rv::Error");
  } catch (const rv::Error& error) {
    CHECK(error.context().file == (dir / "stages.json").string());
    CHECK(contains(error.context().got, "overflow"));
  }
}
