#include "rv/sim/capture_writer.hpp"

#include <cmath>
#include <cstdio>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/image/preview_io.hpp"
#include "rv/image/radiance_image.hpp"
#include "rv/raw/dng_writer.hpp"
#include "rv/raw/raw_mosaic.hpp"
#include "rv/sim/cfa_layout.hpp"
#include "rv/sim/sensor_truth.hpp"

namespace rv::sim {
namespace {

namespace fs = std::filesystem;

// A 2×2-binned (superpixel) preview in DN above black, per channel: for people only.
void write_superpixel_preview(const fs::path& path, const RawFrame& frame) {
  const auto width = static_cast<std::size_t>(frame.width / 2);
  const auto height = static_cast<std::size_t>(frame.height / 2);
  image::RadianceImage preview(
      width, height,
      {{.name = "R", .unit = "DN"}, {.name = "G", .unit = "DN"}, {.name = "B", .unit = "DN"}});
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      std::array<double, 3> sum{};
      std::array<int, 3> count{};
      bool saturated = false;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int px = static_cast<int>(2 * x) + dx;
          const int py = static_cast<int>(2 * y) + dy;
          const double dn = frame.dn[static_cast<std::size_t>(py * frame.width + px)];
          saturated = saturated || dn >= frame.white_level_dn;
          const auto c = static_cast<std::size_t>(cfa_channel(frame.cfa, px, py));
          sum[c] += dn - frame.black_level_dn;
          ++count[c];
        }
      }
      for (std::size_t c = 0; c < 3; ++c) {
        preview.plane(c)[preview.index(x, y)] =
            static_cast<float>(std::max(0.0, sum[c] / std::max(1, count[c])));
      }
      preview.saturated_mask()[preview.index(x, y)] = saturated ? 1 : 0;
    }
  }
  image::write_preview(path, preview, {});
}

}  // namespace

std::string exif_datetime(const sun::CivilTime& time) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%04d:%02d:%02d %02d:%02d:%02d", time.year, time.month,
                time.day, time.hour, time.minute, static_cast<int>(std::floor(time.second)));
  return text.data();
}

nlohmann::json write_frame(const fs::path& out_dir, const FrameToWrite& request) {
  if (request.camera == nullptr || request.frame == nullptr) {
    throw Error("write_frame: no camera or frame given");
  }
  const RawFrame& frame = *request.frame;
  const SimulatedCamera& camera = *request.camera;
  fs::create_directories(out_dir / "raw");
  fs::create_directories(out_dir / "truth");

  raw::RawMosaic mosaic;
  mosaic.width = static_cast<std::size_t>(frame.width);
  mosaic.height = static_cast<std::size_t>(frame.height);
  mosaic.cfa = frame.cfa;
  mosaic.dn = frame.dn;
  mosaic.black_level_dn = static_cast<std::uint16_t>(std::lround(frame.black_level_dn));
  mosaic.white_level_dn = static_cast<std::uint16_t>(std::lround(frame.white_level_dn));
  mosaic.bits_per_sample = camera.sensor.adc_bits;

  raw::DngMetadata metadata;
  metadata.make = "RenderView";
  metadata.model = "Virtual " + camera.config.model;
  metadata.serial = camera.config.serial.value_or(camera.config.id);
  metadata.exposure_time_s = frame.nominal_exposure_s;
  metadata.iso = 200;
  metadata.f_number = camera.sensor.f_number;
  metadata.focal_length_mm = camera.config.optics ? camera.config.optics->focal_length_mm : 50.0;
  metadata.datetime_original = exif_datetime(request.time);
  metadata.software = "RenderView virtual rig";

  const fs::path dng = out_dir / "raw" / (request.stem + ".dng");
  const fs::path truth_path = out_dir / "truth" / (request.stem + ".json");
  raw::write_dng(dng, mosaic, metadata);

  nlohmann::json truth{{"schema", "rv.sim.frame-truth/1"},
                       {"kind", request.kind},
                       {"camera",
                        {{"id", camera.config.id},
                         {"role", firmware::to_string(camera.config.role)},
                         {"serial", metadata.serial}}},
                       {"raw_file", fs::relative(dng, out_dir).string()},
                       {"sensor", truth_json(camera.sensor)},
                       {"frame", truth_json(frame)},
                       {"scene", request.truth}};
  write_file_atomically(truth_path, truth.dump(2) + "\n");

  nlohmann::json entry{{"kind", request.kind},
                       {"camera", camera.config.id},
                       {"raw", fs::relative(dng, out_dir).string()},
                       {"truth", fs::relative(truth_path, out_dir).string()},
                       {"nominal_exposure_s", frame.nominal_exposure_s},
                       {"saturated_pixels", frame.saturated_pixel_count},
                       {"datetime_original", metadata.datetime_original}};
  if (request.preview) {
    fs::create_directories(out_dir / "preview");
    const fs::path png = out_dir / "preview" / (request.stem + ".png");
    write_superpixel_preview(png, frame);
    entry["preview"] = fs::relative(png, out_dir).string();
  }
  return entry;
}

}  // namespace rv::sim
