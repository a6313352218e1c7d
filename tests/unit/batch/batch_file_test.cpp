// Reading batch files: the issue's example, defaults, and every way a batch file can be
// wrong, each of which must name the file, the line and the key (table-driven).
#include <doctest/doctest.h>

#include <string>

#include "batch_fixture.hpp"
#include "rv/batch/batch_file.hpp"
#include "rv/core/error.hpp"

namespace rv::batch {
namespace {

using test::BatchFolder;

TEST_CASE("the issue's example batch file reads with its types, names and labels") {
  const BatchFolder folder("example", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  CHECK(batch.name == "camouflage-study-1");
  CHECK(batch.scene_file == (folder.dir / "scenes" / "tank-at-range.toml").lexically_normal());
  REQUIRE(batch.axes.size() == 3);
  CHECK(batch.item_count() == 12);

  const BatchAxis& range = batch.axes[0];
  CHECK(range.key == "composite.range_m");
  CHECK(range.key_path == std::vector<std::string>{"composite", "range_m"});
  CHECK(range.label == "range_m");
  CHECK(range.names == std::vector<std::string>{"250m", "500m", "1km"});
  REQUIRE(range.values.size() == 3);
  CHECK(range.values.get(2)->is_integer());  // 1000 stays an integer, not 1000.0
  CHECK(range.values.get(2)->value<std::int64_t>() == 1000);
  CHECK(range.where.line == 4);  // the line of `key` in the first [[axis]]

  const BatchAxis& coatings = batch.axes[1];
  REQUIRE(coatings.values.size() == 2);
  REQUIRE(coatings.values.get(1)->is_array());
  CHECK(coatings.values.get(1)->as_array()->size() == 3);

  const BatchAxis& bundle = batch.axes[2];
  CHECK(bundle.label == "bundle");  // the default label is the key
  CHECK(bundle.names.empty());
  CHECK(bundle.values.get(0)->value<std::string>() == "../bundle-a");
  CHECK(batch.base_scene["render"]["spp"].value<std::int64_t>() == 32);
}

TEST_CASE("the batch name defaults to the file's stem and quoted key parts are understood") {
  const BatchFolder folder("defaults", R"(scene = "scenes/tank-at-range.toml"
[[axis]]
key = 'vehicle.coatings."side skirt"'
values = ["gunmetal"]
)");
  const BatchFile batch = read_batch_file(folder.batch_file);
  CHECK(batch.name == "study");
  CHECK(batch.axes[0].key_path == std::vector<std::string>{"vehicle", "coatings", "side skirt"});
  CHECK(batch.item_count() == 1);
}

TEST_CASE("a batch of exactly the cap reads and one item more is refused") {
  auto axes_text = [](const std::vector<int>& sizes) {
    std::string text = "scene = \"scenes/tank-at-range.toml\"\n";
    const char* keys[] = {"camera.fov_deg", "render.spp", "vehicle.heading_deg"};
    for (std::size_t a = 0; a < sizes.size(); ++a) {
      text += "[[axis]]\nkey = \"" + std::string(keys[a]) + "\"\nvalues = [";
      for (int v = 0; v < sizes[a]; ++v)
        text += (v ? ", " : "") + std::to_string(v + 1);
      text += "]\n";
    }
    return text;
  };
  // 9 × 11 × 101 = 9999 = kMaxBatchItems; 2 × 50 × 100 = 10000.
  const BatchFolder at_cap("cap", axes_text({9, 11, 101}));
  CHECK(read_batch_file(at_cap.batch_file).item_count() == kMaxBatchItems);
  const BatchFolder past_cap("past-cap", axes_text({2, 50, 100}));
  CHECK_THROWS_WITH_AS(read_batch_file(past_cap.batch_file),
                       doctest::Contains("too many items in the batch: expected at most 9999 "
                                         "items, got 2 x 50 x 100 items"),
                       rv::Error);
}

struct BadBatch {
  const char* what;
  std::string batch_text;
  std::vector<std::string> message_parts;  // each must be in the message
  std::string scene_text = test::kBaseScene;
};

constexpr const char* kScene = "scene = \"scenes/tank-at-range.toml\"\n";

TEST_CASE("every mistake in a batch file is an error naming the file, the line and the key") {
  const std::string range_axis = "[[axis]]\nkey = \"composite.range_m\"\nvalues = [250]\n";
  const std::vector<BadBatch> cases = {
      {"unknown top-level key",
       std::string(kScene) + "nam = \"x\"\n" + range_axis,
       {"study.toml:2:1: field 'nam': unknown key (did you mean 'name'?)"}},
      {"unknown axis key",
       std::string(kScene) + range_axis + "labl = \"r\"\n",
       {"study.toml:5:1: field 'axis[0].labl': unknown key (did you mean 'label'?)"}},
      {"no scene", range_axis, {"field 'scene': missing required key"}},
      {"no axis", kScene, {"study.toml: field 'axis': no axis"}},
      {"no values",
       std::string(kScene) + "[[axis]]\nkey = \"render.spp\"\n",
       {"field 'axis[0].values': missing required key"}},
      {"values not an array",
       std::string(kScene) + "[[axis]]\nkey = \"render.spp\"\nvalues = 5\n",
       {"study.toml:4:10: field 'axis[0].values': wrong type"}},
      {"empty values",
       std::string(kScene) + "[[axis]]\nkey = \"render.spp\"\nvalues = []\n",
       {"study.toml:4:10: field 'axis[0].values': no values"}},
      {"duplicate key",
       std::string(kScene) + range_axis + "[[axis]]\nkey = \"composite.range_m\"\nvalues = [9]\n",
       {"study.toml:6:7: field 'axis[1].key': duplicate axis key (also at ", "study.toml:3)"}},
      {"overlapping keys",
       std::string(kScene) + "[[axis]]\nkey = \"vehicle.camouflage\"\nvalues = [{}]\n" +
           "[[axis]]\nkey = \"vehicle.camouflage.coatings\"\nvalues = [[\"a\"]]\n",
       {"study.toml:6:7: field 'axis[1].key': axis key overlaps 'vehicle.camouflage'"}},
      {"parentless key",
       std::string(kScene) + "[[axis]]\nkey = \"composit.range_m\"\nvalues = [1]\n",
       {"study.toml:3:7: field 'axis[0].key'", "has no table [composit]",
        "got 'composit.range_m'"}},
      {"parent not a table",
       std::string(kScene) + "[[axis]]\nkey = \"bundle.path\"\nvalues = [1]\n",
       {"study.toml:3:7", "has 'bundle', but it is not a table"}},
      {"malformed key",
       std::string(kScene) + "[[axis]]\nkey = \"vehicle..heading_deg\"\nvalues = [1]\n",
       {"study.toml:3:7: field 'axis[0].key': malformed key path"}},
      {"names miscounted",
       std::string(kScene) + range_axis + "names = [\"a\", \"b\"]\n",
       {"study.toml:5:9: field 'axis[0].names': one name per value: expected 1 names, got 2"}},
      {"unusable name",
       std::string(kScene) + range_axis + "names = [\"1 km\"]\n",
       {"field 'axis[0].names': unusable name", "got '1 km'"}},
      {"duplicate value",
       std::string(kScene) + "[[axis]]\nkey = \"render.spp\"\nvalues = [16, 32, 16]\n",
       {"study.toml:4:19: field 'axis[0].values[2]': duplicate value"}},
      {"NaN value",
       std::string(kScene) + "[[axis]]\nkey = \"render.spp\"\nvalues = [1.0, nan]\n",
       {"study.toml:4:16: field 'axis[0].values[1]': non-finite number", "got nan"}},
      {"infinite value nested",
       std::string(kScene) + "[[axis]]\nkey = \"camera.position_m\"\nvalues = [[0, 0, -inf]]\n",
       {"field 'axis[0].values[0][2]': non-finite number", "got -inf"}},
      {"date value",
       std::string(kScene) + "[[axis]]\nkey = \"render.spp\"\nvalues = [2026-12-24]\n",
       {"field 'axis[0].values[0]': unsupported value type"}},
      {"reserved label",
       std::string(kScene) + range_axis + "label = \"status\"\n",
       {"field 'axis[0].label': reserved column name"}},
      {"labels collide",
       std::string(kScene) + range_axis + "label = \"x\"\n" +
           "[[axis]]\nkey = \"render.spp\"\nlabel = \"x\"\nvalues = [1]\n",
       {"field 'axis[1].label': duplicate manifest column", "got 'x'"}},
      {"base scene missing",
       "scene = \"nowhere.toml\"\n" + range_axis,
       {"cannot open base scene", "nowhere.toml", "(named by", "study.toml:1)"}},
      {"base scene syntax error",
       std::string(kScene) + range_axis,
       {"tank-at-range.toml:2:", "syntax error in the base scene (named by"},
       "bundle = \"x\"\n[vehicle\n"},
  };
  for (const auto& bad : cases) {
    INFO(bad.what);
    const BatchFolder folder("bad", bad.batch_text, bad.scene_text);
    std::string message;
    try {
      (void)read_batch_file(folder.batch_file);
    } catch (const rv::Error& error) {
      message = error.what();
    }
    INFO("message: " << message);
    REQUIRE_FALSE(message.empty());
    for (const auto& part : bad.message_parts)
      CHECK(message.find(part) != std::string::npos);
  }
}

}  // namespace
}  // namespace rv::batch
