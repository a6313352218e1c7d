#pragma once
// Private to rv_skyfill: fill_sky's seven stages (fill_sky.cpp lists their order;
// docs/reference/sky-fill.md, "Order") as the steps of one pass over a sphere map (issue 23:
// the pipeline was one 411-line function). Each stage is a function of its own that reads
// what the stages before it left in FillState and adds its part of the report; fill_sky runs
// them in order, and the tests run them one at a time.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/vec3.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/skyfill/aureole.hpp"
#include "rv/skyfill/fill_sky.hpp"
#include "rv/spectral/band.hpp"
#include "rv/spectral/spectrum.hpp"
#include "rv/sphere/lat_long_grid.hpp"
#include "sun_region.hpp"

namespace rv::skyfill::detail {

// What the stages hand on, by the stage that sets it.
struct FillState {
  // 1. classify_pixels
  std::vector<std::uint8_t> fillable, known, in_sun_region;  // one byte per pixel
  Vec3 sun{0, 0, 1};                                         // unit, ENU
  double radius = 0;                                         // the disk's angular radius, rad
  bool sun_up = false;
  bool sun_fill = false;  // the disk and aureole are to be filled
  SunRegion region{};
  std::string no_sun_reason{};  // why not, when !sun_fill
  // 2. fit_aureole_ring
  std::optional<AureoleFit> aureole{};
  nlohmann::json aureole_json = nullptr;
  std::string aureole_failure{};
  // 4. fill_sun_region_sky
  int disk_s = 0;  // the disk's supersampling per pixel side
  // 5. ground_albedo_and_turbidity
  nlohmann::json sources = nlohmann::json::object();  // SPECTRL2's inputs and where each came from
  MetInputs met{};                                    // with the albedo measured or assumed
  std::vector<double> band_albedo{};
  double tau = 0, tau_sigma = 0;  // aerosol optical depth at 500 nm and its σ
  nlohmann::json turbidity_json = nullptr;
  // 6. render_sun_disk
  std::vector<double> model_dni{}, model_diffuse{}, model_ghi{}, dni_relative{}, direct_h{};
  std::optional<spectral::Spectrum> dni_used{};
};

class FillPass {
 public:
  // rv::Error when the map is not a valid sphere map, a band has no response in
  // `inputs.bands`, or an input is out of range. `map` and `inputs` must outlive the pass.
  FillPass(image::RadianceImage& map, const FillInputs& inputs);

  void classify_pixels();              // 1
  void fit_aureole_ring();             // 2
  void fill_blind_spots();             // 3
  void fill_sun_region_sky();          // 4
  void ground_albedo_and_turbidity();  // 5
  void render_sun_disk();              // 6
  void check_closure();                // 7

  const FillState& state() const noexcept { return state_; }
  const FillReport& report() const noexcept { return report_; }
  FillReport take_report() noexcept { return std::move(report_); }

 private:
  void stage(std::string name, bool ran, std::string reason, std::size_t pixels = 0);

  std::chrono::steady_clock::time_point start_;
  image::RadianceImage& map_;
  const FillInputs& inputs_;
  sphere::LatLongGrid grid_;
  std::vector<spectral::Band> bands_;
  FillReport report_;
  FillState state_;
};

}  // namespace rv::skyfill::detail
