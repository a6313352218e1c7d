// Expanding a batch: the count, the order (first axis slowest), ids and folders, and that
// every override lands in the item's scene with its TOML type while the rest of the base
// scene stays as it was.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "batch_fixture.hpp"
#include "rv/batch/expand.hpp"
#include "rv/core/error.hpp"

namespace rv::batch {
namespace {

using test::BatchFolder;

TEST_CASE("the issue's example expands to 12 items, first axis slowest") {
  const BatchFolder folder("expand-order", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  const std::vector<BatchItem> items = expand(batch);
  REQUIRE(items.size() == 12);  // 3 ranges × 2 coatings × 2 bundles

  // Nested loops in file order: range (slowest), coatings, bundle (fastest).
  std::set<std::string> seen;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const BatchItem& item = items[k];
    CHECK(item.index == k + 1);
    const std::size_t range = k / 4, coating = (k / 2) % 2, bundle = k % 2;
    CHECK(item.settings[0].value == nlohmann::json(std::vector<int>{250, 500, 1000}[range]));
    CHECK(item.settings[1].name == std::vector<std::string>{"woodland", "desert"}[coating]);
    CHECK(item.settings[2].value ==
          nlohmann::json(std::vector<std::string>{"../bundle-a", "../bundle-b"}[bundle]));
    seen.insert(item.settings[0].name + item.settings[1].name + item.settings[2].name);
  }
  CHECK(seen.size() == 12);  // every combination once

  CHECK(items[0].id == "0001");
  CHECK(items[11].id == "0012");
  CHECK(items[9].folder ==
        "0010_1km_woodland");  // k = 9 = 2·4 + 0·2 + 1: 1000 m, woodland, bundle-b
  CHECK(items[9].settings[2].name == "../bundle-b");  // unnamed axis: the value's text
  CHECK_FALSE(items[9].settings[2].named);
  CHECK(items[9].settings[0].key == "composite.range_m");
  CHECK(items[9].settings[0].label == "range_m");
}

TEST_CASE("overrides keep their TOML type and leave the rest of the base scene alone") {
  const BatchFolder folder("expand-types", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  const std::vector<BatchItem> items = expand(batch);
  const toml::table& scene = items[3].scene;  // 250 m, desert, bundle-b

  const auto* range = scene["composite"]["range_m"].node();
  REQUIRE(range);
  CHECK(range->is_integer());
  CHECK(range->value<std::int64_t>() == 250);
  const auto* coatings = scene["vehicle"]["camouflage"]["coatings"].as_array();
  REQUIRE(coatings);
  REQUIRE(coatings->size() == 3);
  CHECK(coatings->get(0)->value<std::string>() == "camo_brown");
  CHECK(scene["bundle"].value<std::string>() == "../bundle-b");

  // Everything else is the base scene's: put the three overridden values back and the
  // tables are equal.
  toml::table restored = scene;
  restored["composite"].as_table()->insert_or_assign("range_m", 100);
  restored["vehicle"]["camouflage"].as_table()->insert_or_assign(
      "coatings", toml::array{"camo_green", "camo_brown", "camo_black"});
  restored.insert_or_assign("bundle", "../bundle");
  CHECK(restored == batch.base_scene);
  // and the batch's base scene itself was not touched
  CHECK(batch.base_scene["composite"]["range_m"].value<std::int64_t>() == 100);
}

TEST_CASE("floats, booleans, tables and new leaf keys are set as written") {
  const BatchFolder folder("expand-kinds", R"(scene = "scenes/tank-at-range.toml"
[[axis]]
key = "camera.fov_deg"
values = [12.5]
[[axis]]
key = "render.interreflection"
values = [true]
[[axis]]
key = "render.seed"
values = [7]
[[axis]]
key = "vehicle.temperature_k"
values = [{ hull = 305, track = 315.5 }]
[[axis]]
key = 'vehicle.coatings."side skirt"'
values = ["gunmetal"]
)");
  const std::vector<BatchItem> items = expand(read_batch_file(folder.batch_file));
  REQUIRE(items.size() == 1);
  const toml::table& scene = items[0].scene;
  CHECK(scene["camera"]["fov_deg"].is_floating_point());
  CHECK(scene["camera"]["fov_deg"].value<double>() == 12.5);  // exact: 12.5 is a binary fraction
  CHECK(scene["render"]["interreflection"].value<bool>() == true);
  CHECK(scene["render"]["seed"].value<std::int64_t>() == 7);  // absent from the base: added
  CHECK(scene["render"]["spp"].value<std::int64_t>() == 32);  // its sibling kept
  CHECK(scene["vehicle"]["temperature_k"]["track"].value<double>() == 315.5);
  CHECK(scene["vehicle"]["coatings"]["side skirt"].value<std::string>() == "gunmetal");
  CHECK(scene["vehicle"]["coatings"]["track"].value<std::string>() == "track_rubber");
  CHECK(items[0].settings[3].value == nlohmann::json({{"hull", 305}, {"track", 315.5}}));
  CHECK(items[0].folder == "0001");  // no named axis
}

TEST_CASE("a batch at the cap expands to ids 0001 … 9999") {
  const BatchFolder folder("expand-cap", R"(scene = "scenes/tank-at-range.toml"
[[axis]]
key = "a"
values = [1, 2, 3, 4, 5, 6, 7, 8, 9]
[[axis]]
key = "b"
values = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
[[axis]]
key = "c"
values = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
          25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
          47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68,
          69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90,
          91, 92, 93, 94, 95, 96, 97, 98, 99, 100]
)",
                           "x = 1\n");  // a tiny base scene: 9999 copies of it stay cheap
  const std::vector<BatchItem> items = expand(read_batch_file(folder.batch_file));
  REQUIRE(items.size() == 9999);
  CHECK(items.front().id == "0001");
  CHECK(items.back().id == "9999");
  // The last item takes every axis's last value.
  CHECK(items.back().scene["a"].value<std::int64_t>() == 9);
  CHECK(items.back().scene["b"].value<std::int64_t>() == 11);
  CHECK(items.back().scene["c"].value<std::int64_t>() == 100);
  CHECK(items.back().scene["x"].value<std::int64_t>() == 1);
}

TEST_CASE("a hand-made batch that read_batch_file would refuse is refused by expand too") {
  const BatchFolder folder("expand-hand", test::kStudyBatch);
  BatchFile batch = read_batch_file(folder.batch_file);
  SUBCASE("no axis") {
    batch.axes.clear();
    CHECK_THROWS_WITH_AS(expand(batch), doctest::Contains("no axis"), rv::Error);
  }
  SUBCASE("an axis without values") {
    batch.axes[1].values.clear();
    batch.axes[1].names.clear();
    CHECK_THROWS_WITH_AS(expand(batch), doctest::Contains("has no values"), rv::Error);
  }
  SUBCASE("a parent table the scene lacks") {
    batch.base_scene.erase("composite");
    CHECK_THROWS_WITH_AS(expand(batch), doctest::Contains("has no table [composite]"), rv::Error);
  }
  SUBCASE("past the cap") {
    toml::array many;
    for (int v = 0; v < 10000; ++v)
      many.push_back(v);
    batch.axes[2].values = many;
    CHECK_THROWS_WITH_AS(expand(batch), doctest::Contains("too many items"), rv::Error);
  }
}

}  // namespace
}  // namespace rv::batch
