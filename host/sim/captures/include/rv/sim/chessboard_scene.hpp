#pragma once
// The mirror-calibration target: a planar chessboard (printed on matte board) placed near a
// mirror, lit by a uniform diffuse illuminant, inside a dim uniform room. It offers the same
// radiance-component interface as the World, so the renderer traces it the same way.
#include <span>
#include <string>
#include <vector>

#include "rv/core/vec3.hpp"
#include "rv/sim/rotation.hpp"
#include "rv/spectral/spectrum.hpp"

namespace rv::sim {

struct ChessboardPose {
  Vec3 centre_m;         // board centre in the rig frame
  Rotation orientation;  // board frame (x along columns, y along rows, z = board normal) → rig
};

struct ChessboardSpec {
  int inner_corners_x = 8;  // corners where four squares meet, along the board's x
  int inner_corners_y = 6;
  double square_m = 0.03;
  double white_reflectance = 0.85;       // matte paper
  double black_reflectance = 0.04;       // matte ink
  double room_radiance_fraction = 0.05;  // the room around, relative to the white squares
};

class ChessboardScene {
 public:
  // `irradiance` is the spectral irradiance on the board (W m⁻² nm⁻¹), e.g. a scaled D65.
  ChessboardScene(const ChessboardSpec& spec, const ChessboardPose& pose,
                  const spectral::Spectrum& irradiance);

  std::size_t component_count() const noexcept { return 1; }
  const std::vector<spectral::Spectrum>& component_spectra() const noexcept { return spectra_; }
  const std::vector<double>& wavelengths_nm() const noexcept { return grid_nm_; }
  // One component: the white squares' radiance ρ_w E / π; weights are the reflectance ratio.
  void weights(const Vec3& origin_m, const Vec3& view_direction, std::span<float> out) const;

  // The inner corners in the rig frame, row by row (the truth for corner detection).
  std::vector<Vec3> inner_corners_m() const;
  const ChessboardSpec& spec() const noexcept { return spec_; }
  const ChessboardPose& pose() const noexcept { return pose_; }

 private:
  ChessboardSpec spec_;
  ChessboardPose pose_;
  Vec3 normal_;
  std::vector<spectral::Spectrum> spectra_;
  std::vector<double> grid_nm_;
};

// Poses that put the board in view of a mirror (facing_up: around and above the sky mirror),
// at several elevations and azimuths, tilted towards the mirror; deterministic from the seed.
std::vector<ChessboardPose> chessboard_poses_around_mirror(const Vec3& apex_m, bool facing_up,
                                                           std::size_t count, std::uint64_t seed);

}  // namespace rv::sim
