#include "sun_profile.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <numbers>

#include "rv/core/angles.hpp"
#include "rv/core/atomic_file.hpp"
#include "rv/report/line_plot.hpp"
#include "rv/sphere/sphere_map.hpp"

namespace rv::bundle {
namespace {

constexpr double kFirstDeg = 0.05, kLastDeg = 10.0;
constexpr int kRings = 24;

// Ring k spans [edge(k), edge(k + 1)), log-spaced.
double edge(int k) {
  return kFirstDeg * std::pow(kLastDeg / kFirstDeg, static_cast<double>(k) / kRings);
}

}  // namespace

nlohmann::json sun_profile(const image::RadianceImage& sphere, const Vec3& sun,
                           const nlohmann::json& aureole) {
  if (!(sun.z > 0.0))
    return nullptr;
  const sphere::LatLongGrid grid = sphere::check_sphere_map(sphere, "sky");
  const std::size_t nb = sphere.band_count();
  std::vector<std::vector<double>> sum_measured(nb, std::vector<double>(kRings, 0.0)),
      sum_model(nb, std::vector<double>(kRings, 0.0));
  std::vector<double> n_measured(kRings, 0.0), n_model(kRings, 0.0);
  const double cos_last = std::cos(kLastDeg * kRadiansPerDegree);
  for (std::size_t y = 0; y < grid.height(); ++y)
    for (std::size_t x = 0; x < grid.width(); ++x) {
      const auto d = grid.direction(x, y);
      const double c = d[0] * sun.x + d[1] * sun.y + d[2] * sun.z;
      if (c < cos_last)
        continue;
      const double chi_deg = std::acos(std::fmin(1.0, c)) / kRadiansPerDegree;
      if (chi_deg < kFirstDeg)
        continue;
      const int k = static_cast<int>(
          std::floor(kRings * std::log(chi_deg / kFirstDeg) / std::log(kLastDeg / kFirstDeg)));
      if (k < 0 || k >= kRings)
        continue;
      const std::size_t i = y * grid.width() + x;
      const sphere::Provenance p = sphere::provenance_at(sphere, i);
      const auto ku = static_cast<std::size_t>(k);
      if (p == sphere::Provenance::measured) {
        n_measured[ku] += 1;
        for (std::size_t b = 0; b < nb; ++b)
          sum_measured[b][ku] += static_cast<double>(sphere.plane(b)[i]);
      } else if (p == sphere::Provenance::sun_model) {
        n_model[ku] += 1;
        for (std::size_t b = 0; b < nb; ++b)
          sum_model[b][ku] += static_cast<double>(sphere.plane(b)[i]);
      }
    }
  nlohmann::json bands = nlohmann::json::array();
  for (std::size_t b = 0; b < nb; ++b) {
    const std::string name = sphere.bands()[b].name;
    nlohmann::json band{{"band", name},
                        {"angle_deg", nlohmann::json::array()},
                        {"measured", nlohmann::json::array()},
                        {"modelled", nlohmann::json::array()},
                        {"law", nlohmann::json::array()}};
    const nlohmann::json law =
        aureole.is_object() && aureole.contains("bands") && aureole["bands"].contains(name)
            ? aureole["bands"][name]
            : nlohmann::json(nullptr);
    for (int k = 0; k < kRings; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const double centre = std::sqrt(edge(k) * edge(k + 1));
      band["angle_deg"].push_back(centre);
      band["measured"].push_back(
          n_measured[ku] > 0 ? nlohmann::json(sum_measured[b][ku] / n_measured[ku]) : nullptr);
      band["modelled"].push_back(n_model[ku] > 0 ? nlohmann::json(sum_model[b][ku] / n_model[ku])
                                                 : nullptr);
      if (law.is_object() && law.contains("amplitude_at_1deg") && law.contains("exponent"))
        band["law"].push_back(law["amplitude_at_1deg"].get<double>() *
                              std::pow(centre, -law["exponent"].get<double>()));
      else
        band["law"].push_back(nullptr);
    }
    bands.push_back(band);
  }
  return {
      {"schema", "rv.bundle.sun-fit/1"},
      {"unit", "W m-2 sr-1 nm-1"},
      {"rings",
       {{"first_deg", kFirstDeg}, {"last_deg", kLastDeg}, {"count", kRings}, {"spacing", "log"}}},
      {"bands", bands}};
}

std::vector<std::string> write_sun_profile(const std::filesystem::path& dir,
                                           const nlohmann::json& profile) {
  std::string csv = "band,angle_deg,measured,modelled,law\n";
  std::vector<report::Series> series;
  const auto value = [](const nlohmann::json& v) {
    return v.is_number() ? v.get<double>() : std::nan("");
  };
  for (const auto& band : profile["bands"]) {
    report::Series measured{.name = band["band"].get<std::string>() + " measured"};
    report::Series modelled{.name = band["band"].get<std::string>() + " modelled (disk, aureole)"};
    report::Series law{.name = band["band"].get<std::string>() + " aureole law"};
    for (std::size_t k = 0; k < band["angle_deg"].size(); ++k) {
      const double a = band["angle_deg"][k].get<double>();
      const double m = value(band["measured"][k]), f = value(band["modelled"][k]),
                   l = value(band["law"][k]);
      csv += fmt::format("{},{:.6g},{},{},{}\n", band["band"].get<std::string>(), a,
                         std::isfinite(m) ? fmt::format("{:.9g}", m) : "",
                         std::isfinite(f) ? fmt::format("{:.9g}", f) : "",
                         std::isfinite(l) ? fmt::format("{:.9g}", l) : "");
      const std::pair<report::Series*, double> points[] = {
          {&measured, m}, {&modelled, f}, {&law, l}};
      for (const auto& [s, v] : points)
        if (std::isfinite(v)) {
          s->x.push_back(a);
          s->y.push_back(v);
        }
    }
    for (auto* s : {&measured, &modelled, &law})
      if (!s->x.empty())
        series.push_back(*s);
  }
  std::vector<std::string> written;
  write_file_atomically(dir / "sun-fit.json", profile.dump(2) + "\n");
  write_file_atomically(dir / "sun-fit.csv", csv);
  written = {"sun-fit.json", "sun-fit.csv"};
  if (!series.empty()) {
    report::write_line_plot_png(
        dir / "sun-fit.png",
        {.title = "Sky around the sun: measured, modelled and the fitted aureole law",
         .x_label = "angle from the sun (deg)",
         .y_label = "band radiance (W m-2 sr-1 nm-1)",
         .log_x = true,
         .log_y = true},
        series);
    written.push_back("sun-fit.png");
  }
  return written;
}

}  // namespace rv::bundle
