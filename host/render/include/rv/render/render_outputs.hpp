#pragma once
// What `rview render` writes (docs/formats/render-output.md): the band radiance EXR with its
// coverage and standard-error planes, an sRGB PNG (through the colour calibration when the
// scene names one), for LWIR an apparent-temperature EXR and PNG, the error-against-time
// report (JSON + CSV + PNG, one curve per band) and render.json with the plan and the run's
// numbers. Every file is written atomically; the output directory must not hold a previous
// render (nothing is overwritten).
#include <filesystem>
#include <functional>

#include <nlohmann/json.hpp>

#include "rv/calib/colour_model.hpp"
#include "rv/render/integrator.hpp"
#include "rv/render/scene_loader.hpp"

namespace rv::render {

struct OutputFiles {
  std::filesystem::path dir{};
  nlohmann::json summary = nlohmann::json::object();  // render.json's content
};

// rv::Error when `dir` exists and is not an empty directory.
void check_output_dir(const std::filesystem::path& dir);
// check_output_dir, then creates it.
void prepare_output_dir(const std::filesystem::path& dir);
// Writes into an existing empty directory.
OutputFiles write_render_outputs(const std::filesystem::path& dir, const LoadedScene& scene,
                                 const RenderResult& result);
// Writes into DIR.partial-PID, then renames it to DIR (which must not exist or be empty); on
// any error the staging folder is removed and DIR is untouched.
// `extra` (if set) writes more files into the staging folder before the rename and may add
// to render.json's summary (which is then rewritten): the compositor's outputs.
using ExtraOutputs =
    std::function<void(const std::filesystem::path& staging, nlohmann::json& summary)>;
OutputFiles write_render_outputs_staged(const std::filesystem::path& dir, const LoadedScene& scene,
                                        const RenderResult& result, const ExtraOutputs& extra = {});
// Linear sRGB of R, G, B band radiance through a colour calibration (XYZ, then sRGB).
image::RadianceImage calibrated_srgb(const image::RadianceImage& render,
                                     const calib::ColourModel& model);

// Apparent (brightness) temperature of each covered pixel of an LWIR radiance plane:
// T = B⁻¹(L / coverage); 0 K where the pixel misses the vehicle (and marked invalid).
image::RadianceImage apparent_temperature_image(const RenderResult& result, const std::string& band,
                                                const thermal::WavelengthBand& wavelengths);

}  // namespace rv::render
