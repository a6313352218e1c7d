// rview bundle --ingest: the images a capture left on a card, as rview ingest matched them,
// stand in for the downloads the capture lacks; the report is checked to be this session's.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "rv/bundle/capture_context.hpp"
#include "rv/bundle/card_images.hpp"
#include "rv/core/error.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace rv::bundle;
using nlohmann::json;

namespace {

void write(const fs::path& path, const json& j) {
  std::ofstream(path) << j.dump(2);
}

}  // namespace

TEST_CASE("bundle --ingest: a card image fills the role the capture lacks, checked first") {
  const rv::test::TempDir tmp("bundle-card");
  const fs::path session = tmp.path() / "session";
  const fs::path card = tmp.path() / "card";
  fs::create_directories(session);
  fs::create_directories(card);
  std::ofstream(card / "DSC_0042.NEF") << "the D1x's raw (never decoded here)";
  CaptureContext c;
  c.session_dir = session;
  c.capture_id = 2;
  c.rig_file = RV_TEST_RIG;
  c.images_by_role["up"] = session / "captures/2/sky-DSC_1.NEF";
  c.images_by_role["down"] = session / "captures/2/ground-DSC_2.NEF";
  const json match{
      {"capture_id", 2}, {"camera", "range"}, {"file", (card / "DSC_0042.NEF").string()}};
  json report{
      {"schema", "rv.ingest/1"},
      {"session", session.string()},
      {"on_card",
       json::array({match,
                    {{"capture_id", 1}, {"camera", "range"}, {"file", "/elsewhere/DSC_0041.NEF"}},
                    {{"capture_id", 2}, {"camera", "sky"}, {"file", "/elsewhere/DSC_9.NEF"}}})}};
  const fs::path file = tmp.path() / "ingest.json";
  write(file, report);

  CaptureContext filled = c;
  const auto added = add_card_images(filled, file);
  REQUIRE(added.size() == 1);  // capture 1's file is another capture's; sky was downloaded
  CHECK(added[0].role == "range");
  CHECK(added[0].camera == "range");
  CHECK(filled.images_by_role.at("range") == card / "DSC_0042.NEF");
  CHECK(filled.images_by_role.at("up") == c.images_by_role.at("up"));

  SUBCASE("a report of another session is refused") {
    report["session"] = (tmp.path() / "other").string();
    write(file, report);
    CHECK_THROWS_WITH_AS(add_card_images(c, file), doctest::Contains("another session"), rv::Error);
  }
  SUBCASE("a card that is not mounted: the file is named") {
    report["on_card"][0]["file"] = (tmp.path() / "unmounted/DSC_0042.NEF").string();
    write(file, report);
    CHECK_THROWS_WITH_AS(add_card_images(c, file), doctest::Contains("unmounted/DSC_0042.NEF"),
                         rv::Error);
  }
  SUBCASE("a camera the rig file lacks") {
    report["on_card"][0]["camera"] = "nope";
    write(file, report);
    CHECK_THROWS_WITH_AS(add_card_images(c, file), doctest::Contains("on_card[0].camera"),
                         rv::Error);
  }
  SUBCASE("not an ingest report") {
    write(file, json{{"schema", "rv.bundle/1"}});
    CHECK_THROWS_WITH_AS(add_card_images(c, file), doctest::Contains("rv.ingest/1"), rv::Error);
  }
  SUBCASE("an entry without its file") {
    report["on_card"][0].erase("file");
    write(file, report);
    CHECK_THROWS_WITH_AS(add_card_images(c, file), doctest::Contains("on_card[0]"), rv::Error);
  }
}
