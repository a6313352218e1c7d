// An item's scene text: the provenance header, and that it parses back to the item's table
// exactly (types and float bits included).
#include <doctest/doctest.h>

#include <string>

#include "batch_fixture.hpp"
#include "rv/batch/item_scene.hpp"

namespace rv::batch {
namespace {

using test::BatchFolder;

TEST_CASE("an item's scene text names its batch, item, base scene and overrides") {
  const BatchFolder folder("item-scene", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  const std::vector<BatchItem> items = expand(batch);
  const std::string text = item_scene_toml(batch, items[9]);
  INFO(text);
  CHECK(text.rfind("# Scene of item 0010 of 12 of batch 'camouflage-study-1'", 0) == 0);
  CHECK(text.find("#   batch file: " + folder.batch_file.string() + "\n") != std::string::npos);
  CHECK(text.find("#   base scene: " + (folder.dir / "scenes" / "tank-at-range.toml").string()) !=
        std::string::npos);
  CHECK(text.find("#   composite.range_m = 1000   [1km]\n") != std::string::npos);
  CHECK(text.find("#   bundle = \"../bundle-b\"\n") != std::string::npos);
  CHECK(text.find("relative to the base scene's folder, " + (folder.dir / "scenes").string()) !=
        std::string::npos);

  const toml::table parsed = toml::parse(text, std::string_view("item.toml"));
  CHECK(parsed == items[9].scene);
}

TEST_CASE("item scene text round-trips awkward floats, strings and tables exactly") {
  const BatchFolder folder("item-scene-values", R"(scene = "scenes/tank-at-range.toml"
[[axis]]
key = "camera.fov_deg"
values = [0.1, 1e-300, 179.99999999999997]
[[axis]]
key = "vehicle.coatings.track"
values = ["quote \" and # hash", "tab\tand unicode \u00e9"]
[[axis]]
key = "vehicle.temperature_k"
values = [{ hull = 305, "side skirt" = 300.25 }]
)");
  const BatchFile batch = read_batch_file(folder.batch_file);
  for (const BatchItem& item : expand(batch)) {
    const std::string text = item_scene_toml(batch, item);
    INFO(text);
    const toml::table parsed = toml::parse(text, std::string_view("item.toml"));
    // toml++ compares floats by value: equality means the shortest round-trip digits were
    // written (0.1 and the largest double below 180 are where fixed precision would fail).
    CHECK(parsed == item.scene);
    CHECK(parsed["camera"]["fov_deg"].value<double>() == item.settings[0].value.get<double>());
  }
}

}  // namespace
}  // namespace rv::batch
