#pragma once
// A day of sky-camera frames turned into sun observations for the sun-track fit, and the
// refined calibration file the fit's intrinsics give: the pipeline work `rview calib orient`
// used to do itself (issue 23: the command line parses, calls one library function, prints).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/calib/mirror/mirror_calibration.hpp"
#include "rv/calib/mirror/mirror_calibration_file.hpp"
#include "rv/calib/mirror/sun_centroid.hpp"
#include "rv/calib/mirror/sun_track_fit.hpp"

namespace rv::calib::mirror {

struct SunDayObservations {
  std::vector<SunObservation> observations;  // one per frame whose sun was found
  std::vector<RejectedView> rejected;        // the others, with the reason
  // One object per frame, in order: file, saturated_regions, pixels, and centroid_px with
  // sigma_px, or rejected (docs/formats/mirror-orientation.md, "inputs.detections").
  nlohmann::json detections = nlohmann::json::array();
};

// Each frame decoded (in a child process), checked to be of the calibration's size, timed by
// its EXIF DateTimeOriginal (the camera clock) with `utc_offset` ("+HH:MM"), and searched for
// the saturated sun (find_sun_centroid; a sun larger than the disk can be is rejected, its
// aureole saturated too). rv::Error naming the frame for another size or a frame without a
// time; `calibration_name` names the calibration in that message.
SunDayObservations observe_sun_day(const std::vector<std::filesystem::path>& frames,
                                   const MirrorCalibrationFile& calibration,
                                   const std::string& calibration_name,
                                   const std::string& utc_offset,
                                   const SunCentroidOptions& options);

// The calibration file as read (`calibration_file`, rv.calib.mirror/1) with the five
// intrinsics the sun track refines (u0, v0, gamma1/2, k1) and their σ replaced, and a
// "refined_by" record naming `orientation_file`; checked to read back as a calibration
// (rv::Error naming `file_name` otherwise).
nlohmann::json refined_mirror_calibration(const nlohmann::json& calibration_file,
                                          const SunTrackResult& result,
                                          const std::string& orientation_file,
                                          const std::string& file_name);

}  // namespace rv::calib::mirror
