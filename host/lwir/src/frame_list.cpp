#include "rv/lwir/frame_list.hpp"

#include <cmath>

#include "rv/core/error.hpp"
#include "rv/core/toml_reader.hpp"
#include "rv/image/exr_io.hpp"

namespace rv::lwir {

FrameList load_frame_list(const std::filesystem::path& toml_path) {
  const TomlTable root = TomlTable::parse_file(toml_path);
  const TomlTable imager = root.table("imager");
  ImagerGeometry geometry;
  geometry.width_px = static_cast<std::size_t>(imager.required_int("width_px", 2, 100000));
  geometry.height_px = static_cast<std::size_t>(imager.required_int("height_px", 2, 100000));
  geometry.horizontal_fov_deg =
      imager.required_double("horizontal_fov_deg", NumberRange::positive(170, "deg"));
  geometry.cx_px = imager.optional_double("cx_px", NumberRange::closed(0, 100000, "px"));
  geometry.cy_px = imager.optional_double("cy_px", NumberRange::closed(0, 100000, "px"));
  const double noise = imager.required_double("noise_sigma", NumberRange::closed(0, 1e6));
  FrameList out;
  const auto tables = root.array_of_tables("frame");
  if (tables.empty())
    root.fail("frame", "no frames", "one [[frame]] table per image");
  for (const TomlTable& t : tables) {
    LwirFrame f;
    const std::string file = t.required<std::string>("file");
    const std::filesystem::path path = toml_path.parent_path() / file;
    f.name = path.string();
    f.geometry = geometry;
    f.noise_sigma = noise;
    f.pointing.azimuth_deg =
        t.required_double("azimuth_deg", NumberRange::closed(-360, 720, "deg"));
    f.pointing.elevation_deg =
        t.required_double("elevation_deg", NumberRange::closed(-90, 90, "deg"));
    f.pointing.roll_deg = t.optional_double("roll_deg", 0.0, NumberRange::closed(-180, 180, "deg"));
    const image::RadianceImage img = image::read_exr(path);
    if (img.band_count() != 1)
      t.fail("file", "frame has " + std::to_string(img.band_count()) + " bands",
             "a single-band EXR of band radiance");
    if (img.width() != geometry.width_px || img.height() != geometry.height_px)
      t.fail("file", "frame size differs from [imager]",
             std::to_string(geometry.width_px) + " x " + std::to_string(geometry.height_px),
             std::to_string(img.width()) + " x " + std::to_string(img.height()));
    if (out.frames.empty())
      out.band = img.bands()[0];
    else if (img.bands()[0].name != out.band.name || img.bands()[0].unit != out.band.unit)
      t.fail("file", "frame band differs from the first frame's",
             out.band.name + " in " + out.band.unit,
             img.bands()[0].name + " in " + img.bands()[0].unit);
    f.radiance = img.plane(0);
    for (std::size_t i = 0; i < f.radiance.size(); ++i)
      if (!std::isfinite(f.radiance[i]) || img.is_invalid(i))
        t.fail("file",
               "invalid or non-finite pixel at (" + std::to_string(i % img.width()) + ", " +
                   std::to_string(i / img.width()) + ")",
               "finite band radiance at every pixel");
    out.frames.push_back(std::move(f));
  }
  root.finish();
  return out;
}

}  // namespace rv::lwir
