#include "rv/calib/mirror/sun_day.hpp"

#include <spdlog/fmt/fmt.h>

#include <utility>

#include "rv/core/error.hpp"
#include "rv/raw/isolated_decode.hpp"
#include "rv/sun/iso8601.hpp"

namespace rv::calib::mirror {

namespace fs = std::filesystem;

SunDayObservations observe_sun_day(const std::vector<fs::path>& frames,
                                   const MirrorCalibrationFile& calibration,
                                   const std::string& calibration_name,
                                   const std::string& utc_offset,
                                   const SunCentroidOptions& options) {
  SunDayObservations out;
  for (const fs::path& file : frames) {
    const raw::DecodedRaw decoded = raw::decode_raw_file_isolated(file);
    const raw::RawMosaic& m = decoded.mosaic;
    if (static_cast<int>(m.width) != calibration.width_px ||
        static_cast<int>(m.height) != calibration.height_px)
      throw Error({.file = file.string(),
                   .field = "image size",
                   .expected = fmt::format("{}x{} as in {}", calibration.width_px,
                                           calibration.height_px, calibration_name),
                   .got = fmt::format("{}x{}", m.width, m.height)},
                  "frame and mirror calibration differ in size");
    if (!decoded.metadata.timestamp_camera_clock)
      throw Error({.file = file.string(),
                   .field = "DateTimeOriginal",
                   .expected = "the capture time",
                   .got = "none"},
                  "raw frame without a time");
    const sun::CivilTime time =
        sun::parse_iso8601(*decoded.metadata.timestamp_camera_clock + utc_offset,
                           {.file = file.string(), .field = "DateTimeOriginal"});
    SunCentroid c =
        find_sun_centroid({m.width, m.height, m.dn, m.black_level_dn, m.white_level_dn}, options);
    reject_oversized_sun(c, calibration.intrinsics);  // the aureole saturated too
    nlohmann::json d{
        {"file", file.string()}, {"saturated_regions", c.regions}, {"pixels", c.pixels}};
    if (c.centroid) {
      out.observations.push_back({file.filename().string(), *c.centroid, c.sigma_px, time});
      d["centroid_px"] = {c.centroid->u_px, c.centroid->v_px};
      d["sigma_px"] = c.sigma_px;
    } else {
      out.rejected.push_back({file.filename().string(), c.reason});
      d["rejected"] = c.reason;
    }
    out.detections.push_back(std::move(d));
  }
  return out;
}

nlohmann::json refined_mirror_calibration(const nlohmann::json& calibration_file,
                                          const SunTrackResult& result,
                                          const std::string& orientation_file,
                                          const std::string& file_name) {
  nlohmann::json refined = calibration_file;
  const UnifiedIntrinsics& in = result.intrinsics;
  const UnifiedIntrinsics& s = result.sigma;
  const std::pair<const char*, std::pair<double, double>> values[] = {
      {"gamma1_px", {in.gamma1_px, s.gamma1_px}},
      {"gamma2_px", {in.gamma2_px, s.gamma2_px}},
      {"u0_px", {in.u0_px, s.u0_px}},
      {"v0_px", {in.v0_px, s.v0_px}},
      {"k1", {in.k1, s.k1}}};
  for (const auto& [name, vs] : values) {
    refined["intrinsics"][name]["value"] = vs.first;
    refined["intrinsics"][name]["sigma"] = vs.second;
  }
  refined["refined_by"] = {{"tool", "rview calib orient"},
                           {"orientation", orientation_file},
                           {"frames", result.used.size()},
                           {"rms_px", result.rms_px}};
  (void)mirror_calibration_from_json(refined, file_name);  // must read back
  return refined;
}

}  // namespace rv::calib::mirror
