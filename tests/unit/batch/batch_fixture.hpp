#pragma once
// Test support for rv_test_batch: a base scene shaped like out/demo/render/scene.toml plus a
// [composite] table (the parent of the range axis; the scene reader would not take both
// [camera] and [composite], but rv_batch never reads it as a scene), and the batch file of
// the issue's example, written into a scratch folder.
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch_dir.hpp"

namespace rv::batch::test {

inline constexpr const char* kBaseScene = R"(# base scene
bundle = "../bundle"

[vehicle]
builtin = "tank"
triangles = 20000
position_m = [0, 30, 0]
heading_deg = 60
[vehicle.coatings]
track = "track_rubber"
barrel = "gunmetal"
[vehicle.camouflage]
materials = ["hull"]
coatings = ["camo_green", "camo_brown", "camo_black"]

[camera]
position_m = [-4, 0, 2.5]
look_at_m = [0, 30, 1.2]
fov_deg = 20
width_px = 640
height_px = 400

[composite]
range_m = 100

[render]
spp = 32
)";

// Three ranges × two coatings × two bundles = 12 items.
inline constexpr const char* kStudyBatch = R"(scene = "scenes/tank-at-range.toml"
name = "camouflage-study-1"
[[axis]]
key = "composite.range_m"
label = "range_m"
values = [250, 500, 1000]
names = ["250m", "500m", "1km"]
[[axis]]
key = "vehicle.camouflage.coatings"
label = "coatings"
values = [["camo_green", "camo_brown", "camo_black"], ["camo_brown", "camo_brown", "camo_black"]]
names = ["woodland", "desert"]
[[axis]]
key = "bundle"
values = ["../bundle-a", "../bundle-b"]
)";

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream stream(path, std::ios::binary);
  stream << text;
}

// A scratch folder with scenes/tank-at-range.toml and `batch_text` as study.toml.
struct BatchFolder {
  rv::test::TempDir dir;
  std::filesystem::path batch_file;

  BatchFolder(const std::string& name, const std::string& batch_text,
              const std::string& scene_text = kBaseScene)
      : dir("batch-" + name), batch_file(dir / "study.toml") {
    write_text(dir / "scenes" / "tank-at-range.toml", scene_text);
    write_text(batch_file, batch_text);
  }
};

}  // namespace rv::batch::test
