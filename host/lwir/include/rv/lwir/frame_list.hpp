#pragma once
// The frame list of a tripod LWIR panorama (TOML, written by the person who took it):
//
//   [imager]                      # shared by every frame
//   width_px = 640
//   height_px = 480
//   horizontal_fov_deg = 45.0
//   noise_sigma = 0.02            # per-pixel standard uncertainty, in the frames' unit
//   [[frame]]
//   file = "pass1/f01.exr"        # single-band float EXR of band radiance (relative to this file)
//   azimuth_deg = 0.0             # optical axis, from true north, clockwise
//   elevation_deg = 10.0
//   roll_deg = 0.0                # optional
//
// Unknown keys are errors naming file:line:column. docs/formats/lwir-frames.md.
#include <filesystem>
#include <vector>

#include "rv/image/radiance_image.hpp"
#include "rv/lwir/lwir_frame.hpp"

namespace rv::lwir {

struct FrameList {
  std::vector<LwirFrame> frames{};
  image::BandInfo band{};  // of the first frame; every frame must carry the same band
};

FrameList load_frame_list(const std::filesystem::path& toml_path);

}  // namespace rv::lwir
