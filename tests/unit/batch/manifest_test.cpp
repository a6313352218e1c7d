// The manifest: both files written, read back (JSON parsed, CSV through an independent RFC
// 4180 reader) and checked value by value; failed and pending items keep their rows; bad
// results are refused before anything is written.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "batch_fixture.hpp"
#include "csv_reader.hpp"
#include "rv/batch/manifest.hpp"
#include "rv/core/error.hpp"

namespace rv::batch {
namespace {

using test::BatchFolder;

std::string read_all(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

// Results as `rview batch` would report them: item 0002 failed (a message with every CSV
// special character), 0012 not rendered, the others ok; 0005 alone has an extra number and
// an extra output, so columns are the union over items.
std::vector<ItemResult> study_results(const std::vector<BatchItem>& items) {
  std::vector<ItemResult> results(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    ItemResult& result = results[k];
    const std::string& folder = items[k].folder;
    if (k == 1) {
      result.status = ItemStatus::failed;
      result.message = "bundle \"../bundle-b\" missing,\nsee render.log";
      continue;
    }
    if (k == 11)
      continue;  // pending
    result.status = ItemStatus::ok;
    result.outputs = {{"composite_png", folder + "/composite.png"},
                      {"render_json", folder + "/render.json"}};
    result.numbers = {{"range_m", items[k].settings[0].value.get<double>() + 0.5},
                      {"angular_size_deg", {{"width", 0.25}, {"height", 0.125}}},
                      {"contrast", {{"R", 0.12 + static_cast<double>(k) / 100}, {"G", -0.03}}},
                      {"saturated", false}};
    if (k == 4) {
      result.outputs["composite_exr"] = folder + "/composite.exr";
      result.numbers["detection_range_m"] = std::vector<int>{800, 1200};
    }
  }
  return results;
}

TEST_CASE("manifest.json and manifest.csv round-trip every item, failed and pending included") {
  const BatchFolder folder("manifest", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  const std::vector<BatchItem> items = expand(batch);
  const std::vector<ItemResult> results = study_results(items);
  const std::filesystem::path out = folder.dir / "out";
  write_manifest(out, batch, items, results);
  CHECK(rv::test::entries(out) == std::vector<std::string>{"manifest.csv", "manifest.json"});

  const nlohmann::json json = nlohmann::json::parse(read_all(out / "manifest.json"));
  CHECK(json["schema"] == "rv.batch-manifest/1");
  CHECK(json["batch"]["name"] == "camouflage-study-1");
  CHECK(json["batch"]["scene"] == batch.scene_file.string());
  CHECK(json["axes"].size() == 3);
  CHECK(json["axes"][1]["values"][1] == nlohmann::json({"camo_brown", "camo_brown", "camo_black"}));
  CHECK(json["axes"][2]["names"].is_null());
  CHECK(json["counts"] ==
        nlohmann::json({{"total", 12}, {"ok", 10}, {"failed", 1}, {"pending", 1}}));
  REQUIRE(json["items"].size() == 12);
  const nlohmann::json& item5 = json["items"][4];
  CHECK(item5["id"] == "0005");
  CHECK(item5["folder"] == "0005_500m_woodland");
  CHECK(
      item5["settings"][0] ==
      nlohmann::json(
          {{"key", "composite.range_m"}, {"label", "range_m"}, {"value", 500}, {"name", "500m"}}));
  CHECK(item5["settings"][2]["name"].is_null());
  // 0.12 + 4/100 computed once and written with shortest round-trip digits: equal exactly.
  CHECK(item5["numbers"]["contrast"]["R"].get<double>() == 0.12 + 4.0 / 100);
  CHECK(item5["outputs"]["composite_exr"] == "0005_500m_woodland/composite.exr");
  CHECK(json["items"][1]["status"] == "failed");
  CHECK(json["items"][1]["message"] == results[1].message);
  CHECK(json["items"][11]["status"] == "pending");

  const auto rows = test::read_csv(read_all(out / "manifest.csv"));
  REQUIRE(rows.size() == 13);  // the header and one row per item: nothing dropped
  const std::vector<std::string> header = {
      "id", "range_m", "range_m.value", "coatings", "coatings.value", "bundle", "status", "message",
      "file.composite_png", "file.render_json", "file.composite_exr",
      // numbers in first-seen order (item 0001's in key order, then 0005's extra)
      "angular_size_deg.height", "angular_size_deg.width", "contrast.G", "contrast.R",
      "result.range_m",  // the measured range: "range_m" is the axis column already
      "saturated", "detection_range_m.0", "detection_range_m.1"};
  CHECK(rows[0] == header);
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < header.size(); ++c)
    column[header[c]] = c;
  for (const auto& row : rows)
    CHECK(row.size() == header.size());

  const auto& row5 = rows[5];
  CHECK(row5[column["id"]] == "0005");
  CHECK(row5[column["range_m"]] == "500m");
  CHECK(row5[column["range_m.value"]] == "500");
  CHECK(row5[column["coatings.value"]] == R"(["camo_green","camo_brown","camo_black"])");
  CHECK(row5[column["bundle"]] == "../bundle-a");
  CHECK(row5[column["status"]] == "ok");
  CHECK(std::stod(row5[column["contrast.R"]]) == 0.12 + 4.0 / 100);  // exact, as above
  CHECK(row5[column["result.range_m"]] == "500.5");
  CHECK(row5[column["saturated"]] == "false");
  CHECK(row5[column["detection_range_m.1"]] == "1200");
  CHECK(row5[column["file.composite_exr"]] == "0005_500m_woodland/composite.exr");
  CHECK(rows[1][column["file.composite_exr"]].empty());  // only 0005 has it

  const auto& failed = rows[2];
  CHECK(failed[column["id"]] == "0002");
  CHECK(failed[column["status"]] == "failed");
  CHECK(failed[column["message"]] == results[1].message);  // comma, quotes and newline intact
  CHECK(failed[column["bundle"]] == "../bundle-b");
  CHECK(failed[column["contrast.R"]].empty());
  CHECK(rows[12][column["status"]] == "pending");
}

TEST_CASE("results the manifest cannot hold faithfully are refused, and nothing is written") {
  const BatchFolder folder("manifest-bad", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  const std::vector<BatchItem> items = expand(batch);
  const std::filesystem::path out = folder.dir / "out";

  struct Case {
    const char* what;
    void (*spoil)(ItemResult&);
    const char* message;
  };
  const std::vector<Case> cases = {
      {"NaN", [](ItemResult& r) { r.numbers["contrast"]["R"] = std::nan(""); },
       "field 'item 0003 numbers.contrast.R': non-finite number"},
      {"infinity",
       [](ItemResult& r) {
         r.numbers["p"] = {1.0, std::numeric_limits<double>::infinity()};
       },
       "field 'item 0003 numbers.p.1': non-finite number"},
      {"string number", [](ItemResult& r) { r.numbers["note"] = "high"; },
       "field 'item 0003 numbers.note': not a number"},
      {"null number", [](ItemResult& r) { r.numbers["x"] = nullptr; }, "not a number"},
      {"numbers not an object", [](ItemResult& r) { r.numbers = 3; }, "numbers are not an object"},
      {"names collide flattened", [](ItemResult& r) { r.numbers["contrast.R"] = 1; },
       "two numbers with one dotted name"},
      {"failed without message", [](ItemResult& r) { r.status = ItemStatus::failed; },
       "a failed item without a message"},
      {"absolute output", [](ItemResult& r) { r.outputs["composite_png"] = "/tmp/x.png"; },
       "field 'item 0003 outputs.composite_png': unusable output path"},
      {"output outside", [](ItemResult& r) { r.outputs["composite_png"] = "../x.png"; },
       "unusable output path"},
      {"bad role", [](ItemResult& r) { r.outputs["composite png"] = "x.png"; },
       "unusable output role"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    std::vector<ItemResult> results = study_results(items);
    c.spoil(results[2]);
    CHECK_THROWS_WITH_AS(write_manifest(out, batch, items, results), doctest::Contains(c.message),
                         rv::Error);
    CHECK_THROWS_AS(check_item_result(results[2], items[2].id), rv::Error);
    CHECK_FALSE(std::filesystem::exists(out));
  }

  std::vector<ItemResult> short_results = study_results(items);
  short_results.pop_back();
  CHECK_THROWS_WITH_AS(write_manifest(out, batch, items, short_results),
                       doctest::Contains("expected 12 results, one per item, got 11"), rv::Error);
  std::vector<BatchItem> reordered = items;
  std::swap(reordered[0], reordered[1]);
  CHECK_THROWS_WITH_AS(manifest_csv(batch, reordered, study_results(items)),
                       doctest::Contains("items out of order"), rv::Error);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("writing the manifest again replaces it whole (one call per finished item)") {
  const BatchFolder folder("manifest-again", test::kStudyBatch);
  const BatchFile batch = read_batch_file(folder.batch_file);
  const std::vector<BatchItem> items = expand(batch);
  std::vector<ItemResult> results(items.size());  // all pending
  const std::filesystem::path out = folder.dir / "out";
  write_manifest(out, batch, items, results);
  CHECK(nlohmann::json::parse(read_all(out / "manifest.json"))["counts"]["pending"] == 12);
  results[0].status = ItemStatus::ok;
  write_manifest(out, batch, items, results);
  const nlohmann::json json = nlohmann::json::parse(read_all(out / "manifest.json"));
  CHECK(json["counts"]["pending"] == 11);
  CHECK(json["counts"]["ok"] == 1);
  // no temporary file left behind by the atomic writes
  CHECK(rv::test::entries(out) == std::vector<std::string>{"manifest.csv", "manifest.json"});
  const auto rows = test::read_csv(read_all(out / "manifest.csv"));
  CHECK(rows.size() == 13);
  CHECK(rows[0].back() == "message");  // no output or number columns when no item has any
}

}  // namespace
}  // namespace rv::batch
