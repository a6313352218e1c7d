// Rebasing a scene's relative path values to another folder: the same files, named from there.
#include <doctest/doctest.h>

#include <string>

#include "batch_fixture.hpp"
#include "rv/batch/item_scene.hpp"
#include "rv/batch/rebase_paths.hpp"
#include "rv/core/error.hpp"

namespace rv::batch {
namespace {

TEST_CASE("relative path values are rewritten to name the same file from the new folder") {
  toml::table scene = toml::parse(R"(
bundle = "../bundle"
coatings = "/data/coatings.toml"
[vehicle]
mesh = "models/t72.obj"
[vehicle.camouflage]
map = "builtin"
)",
                                  std::string_view("scene.toml"));
  rebase_relative_paths(scene,
                        {"bundle", "coatings", "vehicle.mesh", "vehicle.camouflage.map",
                         "vehicle.temperature_file", "bands.lwir.sky_map"},
                        "/data/study/scenes", "/data/study/out/0001_250m", {"builtin"});
  // /data/study/scenes/../bundle = /data/study/bundle, seen from /data/study/out/0001_250m
  CHECK(scene["bundle"].value<std::string>() == "../../bundle");
  CHECK(scene["vehicle"]["mesh"].value<std::string>() == "../../scenes/models/t72.obj");
  CHECK(scene["coatings"].value<std::string>() == "/data/coatings.toml");          // absolute: kept
  CHECK(scene["vehicle"]["camouflage"]["map"].value<std::string>() == "builtin");  // kept
  CHECK_FALSE(scene.contains("bands"));  // absent keys are not created

  toml::table bad = toml::parse("bundle = 3\n", std::string_view("scene.toml"));
  CHECK_THROWS_WITH_AS(rebase_relative_paths(bad, {"bundle"}, "/a", "/b"),
                       doctest::Contains("field 'bundle': cannot rebase a path"), rv::Error);
}

TEST_CASE("a rebased item scene says which folder its paths are relative to") {
  const test::BatchFolder folder("rebase-item", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  std::vector<BatchItem> items = expand(batch);
  const std::filesystem::path item_folder = folder.dir / "out" / items[1].folder;
  rebase_relative_paths(items[1].scene, {"bundle"}, batch.scene_file.parent_path(), item_folder);
  CHECK(items[1].scene["bundle"].value<std::string>() == "../../bundle-b");  // dir/bundle-b
  const std::string text = item_scene_toml(batch, items[1], item_folder);
  CHECK(text.find("# Relative paths in this file were rebased to be relative to " +
                  item_folder.string() + ".\n") != std::string::npos);
}

}  // namespace
}  // namespace rv::batch
