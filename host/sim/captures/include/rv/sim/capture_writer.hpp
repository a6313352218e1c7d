#pragma once
// Writing one simulated frame as a camera would (a DNG under DIR/raw/) and, kept apart, what
// only the simulator knows (DIR/truth/STEM.json), plus a small PNG preview (DIR/preview/) for
// people. Every file is written atomically; the returned JSON is the frame's manifest entry.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "rv/sim/sensor_exposure.hpp"
#include "rv/sim/virtual_rig.hpp"
#include "rv/sun/iso8601.hpp"

namespace rv::sim {

struct FrameToWrite {
  std::string stem;  // file name without extension, e.g. "capture-sky"
  std::string kind;  // "sky-mirror", "ground-mirror", "at-range", "sphere", "dark", …
  const SimulatedCamera* camera = nullptr;
  const RawFrame* frame = nullptr;
  sun::CivilTime time;  // local time of the exposure (EXIF DateTimeOriginal)
  nlohmann::json truth = nlohmann::json::object();  // scene truth for this frame
  bool preview = true;
};

nlohmann::json write_frame(const std::filesystem::path& out_dir, const FrameToWrite& frame);

// "YYYY:MM:DD HH:MM:SS" for EXIF.
std::string exif_datetime(const sun::CivilTime& time);

}  // namespace rv::sim
