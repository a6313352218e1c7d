#pragma once
// The captures the virtual rig can make (issue 3), each written under an output folder as
// raw/*.dng (what a camera records), truth/*.json (what only the simulator knows),
// preview/*.png and a manifest.json listing every file and the time each stage took.
//   capture  the sky mirror, the ground mirror and the at-range view of one instant
//   sphere   a Hoffman integrating-sphere series: levels × exposure times, plus dark frames
//   target   a chessboard seen through each mirror from several poses
//   day      sky-mirror captures through a day (the sun track)
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/sim/rig_attitude.hpp"
#include "rv/sim/virtual_rig.hpp"
#include "rv/sim/world_config.hpp"
#include "rv/sun/iso8601.hpp"

namespace rv::sim {

struct SimulationSettings {
  std::uint64_t seed = 1;
  sun::CivilTime time{2026, 6, 21, 10, 30, 0.0, -4.0};  // local time of the (first) capture
  // Sensor resolution scale: pixel counts × scale, pitch ÷ scale (same field of view). 1 is
  // the rig file's cameras; smaller is for quick runs and tests.
  double scale = 1.0;
  unsigned threads = 2;
  bool previews = true;
  int cie_sky_type = 12;
  // The sky's level: empty = two-stream for the clear CIE types (11–15, a sky that encodes
  // the world's aerosol), the IES daylight regression for the cloudy ones (1–10).
  std::optional<SkyScale> sky_scale{};
};

struct SphereSettings {
  std::vector<double> levels_w_m2_sr_nm{0.002, 0.008, 0.032};  // radiance at 560 nm
  std::vector<double> exposures_s{1.0 / 1000, 1.0 / 250, 1.0 / 60, 1.0 / 15, 1.0 / 4};
  int frames_per_step = 2;  // pairs give the temporal variance (EMVA 1288)
  // Which camera looks into the sphere: each camera needs its own calibration.
  firmware::CameraRole camera = firmware::CameraRole::up;
};

struct TargetSettings {
  std::size_t poses = 6;
};

struct DaySettings {
  double interval_min = 30.0;
  // The rig's attitude error (rig_attitude.hpp), the truth for `rview calib orient`; recorded
  // in the manifest ("rig_attitude") and every frame's truth. Zero: level and north-aligned.
  RigAttitude rig_attitude{};
  // A fixed shutter time for every frame (s), as a sun-track capture uses the shortest one so
  // that only the sun's disk saturates; 0: each frame metered (metered_exposure_s).
  double exposure_s = 0.0;
};

nlohmann::json simulate_capture(const VirtualRig& rig, const SimulationSettings& settings,
                                const std::filesystem::path& out_dir);
nlohmann::json simulate_sphere(const VirtualRig& rig, const SimulationSettings& settings,
                               const SphereSettings& sphere, const std::filesystem::path& out_dir);
nlohmann::json simulate_target(const VirtualRig& rig, const SimulationSettings& settings,
                               const TargetSettings& target, const std::filesystem::path& out_dir);
nlohmann::json simulate_day(const VirtualRig& rig, const SimulationSettings& settings,
                            const DaySettings& day, const std::filesystem::path& out_dir);

// The rig with every camera's resolution scaled (see SimulationSettings::scale).
VirtualRig scaled_rig(const VirtualRig& rig, double scale);

// The world of one instant at the rig's simulated position: the sun from NREL SPA.
WorldConfig world_for_instant(const VirtualRig& rig, const sun::CivilTime& time,
                              const SimulationSettings& settings);

// The camera's meter: the longest standard shutter time (1/8000 … 30 s, whole stops) at which
// the 99th percentile of the electron rate stays below 70 % of the full well (the sun may
// saturate, as it does in a real capture).
double metered_exposure_s(const std::vector<float>& rate_e_per_s, double full_well_e);

}  // namespace rv::sim
