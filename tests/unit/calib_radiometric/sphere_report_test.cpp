// The flat-field map and the report of a sphere fit (64 × 48 frames, one frame per step).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rv/calib/flat_field.hpp"
#include "rv/calib/sphere_fit.hpp"
#include "rv/calib/sphere_report.hpp"
#include "sphere_sim.hpp"

namespace {

rv::calib::SphereFitResult small_fit() {
  rv::test::SphereSimSetup setup;
  setup.width = 64;
  setup.height = 48;
  setup.frames_per_step = 1;
  const auto sim = rv::test::simulate_sphere_series(setup, rv::test::test_sensor(5));
  return rv::calib::fit_sphere(sim.frames, sim.band_radiance, {.block_px = 8});
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE(
    "flat field from the fit: V per photosite with its uncertainty, and its EXR form checked") {
  const auto fit = small_fit();
  const auto flat = rv::calib::flat_field_from_fit(fit);
  REQUIRE(flat.relative.size() == 64U * 48U);
  // Photosite values equal the channel's model at the photosite centre.
  const auto& vg = fit.channels[1].vignetting;
  CHECK(static_cast<double>(flat.relative[1]) == doctest::Approx(vg.at(1.5, 0.5)).epsilon(1e-6));
  // σ_V: 0 at the centre only for the gauge (V = 1 there); > 0 at the corners, and small
  // (the fit's vignetting error is ≪ 0.3 %).
  const float corner = flat.sigma[0];
  CHECK(corner > 0.0f);
  CHECK(corner < 3e-3f);
  auto img = rv::calib::flat_field_to_image(flat, "c.json");
  const auto back = rv::calib::flat_field_from_image(img, "f.exr");
  CHECK(back.relative == flat.relative);
  CHECK_FALSE(back.resolves_prnu);
  img.plane("V")[5] = 0.0f;
  CHECK_THROWS_WITH(rv::calib::flat_field_from_image(img, "f.exr"),
                    doctest::Contains("f.exr: field 'V'"));
  img.metadata()["schema"] = "other";
  CHECK_THROWS_WITH(rv::calib::flat_field_from_image(img, "f.exr"),
                    doctest::Contains("not a flat-field EXR"));
}

TEST_CASE("sphere report: residual map, cost against iteration and time, parameter table, HTML") {
  const auto fit = small_fit();
  REQUIRE(fit.residual_map_rel[1].size() == fit.blocks_x * fit.blocks_y);
  // The model fits the virtual rig to well under 1 % per block (vignetting model error
  // 0.02–0.08 %, block noise ≈ 0.1 %).
  for (const double v : fit.residual_map_rel[1])
    CHECK(std::abs(v) < 0.01);
  const auto dir = std::filesystem::temp_directory_path() / "rv-sphere-report-test";
  std::filesystem::remove_all(dir);
  const auto files = rv::calib::write_sphere_report(fit, dir);
  CHECK(files.size() == 8);
  for (const auto& f : files)
    CHECK(std::filesystem::file_size(f) > 0);
  const std::string csv = slurp(dir / "sphere-parameters.csv");
  CHECK(csv.rfind("name,value,sigma,sigma_model,sigma_cluster,note\n", 0) == 0);
  CHECK(csv.find("g.responsivity_dn_per_s_per_w_m2_sr_nm,") != std::string::npos);
  CHECK(csv.find("gauge") != std::string::npos);  // the gauge speed's note
  const std::string html = slurp(dir / "index.html");
  for (const char* link :
       {"sphere-residual-map.png", "sphere-fit-cost.png", "sphere-fit-iterations.png",
        "sphere-parameters.csv", "sphere-fit-cost.json"})
    CHECK(html.find(link) != std::string::npos);
  std::filesystem::remove_all(dir);
}
