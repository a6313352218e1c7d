#include "rv/sim/chessboard_scene.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "rv/core/error.hpp"

namespace rv::sim {

ChessboardScene::ChessboardScene(const ChessboardSpec& spec, const ChessboardPose& pose,
                                 const spectral::Spectrum& irradiance)
    : spec_(spec), pose_(pose), normal_(pose.orientation.apply({0.0, 0.0, 1.0})) {
  if (spec.inner_corners_x < 2 || spec.inner_corners_y < 2 || !(spec.square_m > 0.0)) {
    throw Error({.field = "chessboard", .expected = "at least 2 × 2 inner corners, square > 0"},
                "invalid chessboard");
  }
  if (!(spec.white_reflectance > spec.black_reflectance) || spec.black_reflectance < 0.0 ||
      spec.white_reflectance > 1.0) {
    throw Error({.field = "chessboard reflectances", .expected = "0 ≤ black < white ≤ 1"},
                "invalid chessboard");
  }
  // Lambertian: L = ρ E / π (e.g. Nicodemus et al., NBS Monograph 160, 1977).
  spectra_.push_back(irradiance.scaled(spec.white_reflectance / std::numbers::pi, "W m-2 sr-1 nm-1")
                         .renamed("chessboard_white"));
  grid_nm_ = irradiance.wavelengths_nm();
}

void ChessboardScene::weights(const Vec3& origin_m, const Vec3& view_direction,
                              std::span<float> out) const {
  const double room = static_cast<float>(spec_.room_radiance_fraction);
  out[0] = static_cast<float>(room);
  const double denominator = dot(view_direction, normal_);
  if (std::abs(denominator) < 1e-12)
    return;  // grazing the board's plane
  const double t = dot(pose_.centre_m - origin_m, normal_) / denominator;
  if (!(t > 0.0))
    return;
  const Vec3 local =
      pose_.orientation.apply_inverse(origin_m + t * view_direction - pose_.centre_m);
  // Squares: (inner + 1) along each axis, centred on the board centre.
  const double half_x = 0.5 * (spec_.inner_corners_x + 1) * spec_.square_m;
  const double half_y = 0.5 * (spec_.inner_corners_y + 1) * spec_.square_m;
  if (std::abs(local.x) > half_x || std::abs(local.y) > half_y)
    return;
  const auto column = static_cast<long>(std::floor((local.x + half_x) / spec_.square_m));
  const auto row = static_cast<long>(std::floor((local.y + half_y) / spec_.square_m));
  const bool white = ((column + row) % 2) == 0;
  out[0] = white ? 1.0f : static_cast<float>(spec_.black_reflectance / spec_.white_reflectance);
}

std::vector<Vec3> ChessboardScene::inner_corners_m() const {
  std::vector<Vec3> corners;
  const double x0 = -0.5 * (spec_.inner_corners_x - 1) * spec_.square_m;
  const double y0 = -0.5 * (spec_.inner_corners_y - 1) * spec_.square_m;
  for (int j = 0; j < spec_.inner_corners_y; ++j) {
    for (int i = 0; i < spec_.inner_corners_x; ++i) {
      corners.push_back(pose_.centre_m + pose_.orientation.apply({x0 + i * spec_.square_m,
                                                                  y0 + j * spec_.square_m, 0.0}));
    }
  }
  return corners;
}

std::vector<ChessboardPose> chessboard_poses_around_mirror(const Vec3& apex_m, bool facing_up,
                                                           std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  std::vector<ChessboardPose> poses;
  const double side = facing_up ? 1.0 : -1.0;
  for (std::size_t k = 0; k < count; ++k) {
    // Spread the views over azimuth and over elevations 10°–60° above (or below) the
    // mirror's horizon, 0.35–0.5 m away, the board facing the mirror apex.
    const double azimuth = 2.0 * std::numbers::pi *
                           (static_cast<double>(k) + 0.3 * jitter(random)) /
                           static_cast<double>(count);
    const double elevation =
        (10.0 + 50.0 * (static_cast<double>(k % 3) / 2.0) + 4.0 * jitter(random)) *
        std::numbers::pi / 180.0;
    const double distance = 0.35 + 0.075 * (1.0 + jitter(random));
    const Vec3 towards{std::cos(elevation) * std::sin(azimuth),
                       std::cos(elevation) * std::cos(azimuth), side * std::sin(elevation)};
    const Vec3 centre = apex_m + distance * towards;
    const Vec3 z = normalized(apex_m - centre);  // board normal towards the mirror
    const Vec3 helper = std::abs(z.z) < 0.9 ? Vec3{0.0, 0.0, 1.0} : Vec3{1.0, 0.0, 0.0};
    const Vec3 x = normalized(cross(helper, z));
    const Vec3 y = cross(z, x);
    const Rotation roll = Rotation::from_axis_angle({0.0, 0.0, 1.0}, 0.2 * jitter(random));
    poses.push_back({centre, Rotation::from_columns(x, y, z, "chessboard pose") * roll});
  }
  return poses;
}

}  // namespace rv::sim
