#pragma once
// The sun fit as a picture (issue 9, "sun fit plots"): the filled sphere's radiance against
// the angle from the sun, per band, in log-spaced rings from 0.05° to 10°: the mean of the
// measured pixels, the mean of the pixels the fill modelled (disk and aureole), and the
// fitted aureole law L = A (χ / 1°)^−n from the fill report. Written as BUNDLE/sun-fit.json,
// .csv and .png (log–log), so a user sees at a glance whether the model meets the measured
// ring smoothly.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/core/vec3.hpp"
#include "rv/image/radiance_image.hpp"

namespace rv::bundle {

// The profile as JSON ({bands: [{band, angle_deg[], measured[], modelled[], law[]}]});
// nothing is written when the sun is below the horizon (returns null).
nlohmann::json sun_profile(const image::RadianceImage& sphere, const Vec3& sun_enu,
                           const nlohmann::json& aureole_report);

// Writes DIR/sun-fit.json, .csv and .png atomically; returns the file names written.
std::vector<std::string> write_sun_profile(const std::filesystem::path& dir,
                                           const nlohmann::json& profile);

}  // namespace rv::bundle
