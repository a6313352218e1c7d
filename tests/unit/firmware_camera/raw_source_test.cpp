// The virtual-rig raw source reads a run's manifest.json and raw files (fixture written here,
// in the layout of docs/formats/virtual-rig-captures.md; no simulator run needed).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "camera_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/raw_source.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fw = rv::firmware;

nlohmann::json frame(const char* kind, const char* camera, const char* stem) {
  return {{"kind", kind},
          {"camera", camera},
          {"raw", std::string("raw/") + stem + ".dng"},
          {"truth", std::string("truth/") + stem + ".json"},
          {"nominal_exposure_s", 0.002}};
}

nlohmann::json fixture_manifest() {
  return {{"schema", "rv.sim.manifest/1"},
          {"kind", "capture"},
          {"rig_id", "sim"},
          {"frames",
           {frame("sky-mirror", "sky", "capture-sky"),
            frame("ground-mirror", "ground", "capture-ground"),
            frame("at-range", "range", "capture-range")}}};
}

void write_run(const std::filesystem::path& dir, const nlohmann::json& manifest) {
  rv::test::write_bytes(dir / "manifest.json", rv::test::bytes_of(manifest.dump(2)));
  rv::test::write_bytes(dir / "raw/capture-sky.dng", rv::test::binary_bytes(3000, 1));
  rv::test::write_bytes(dir / "raw/capture-ground.dng", rv::test::binary_bytes(2000, 2));
  rv::test::write_bytes(dir / "raw/capture-range.dng", rv::test::binary_bytes(1000, 3));
}

std::string construct_error(const std::filesystem::path& dir) {
  try {
    fw::VirtualRigRawSource source(dir);
  } catch (const rv::Error& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("virtual-rig raw source: each role gets its camera's file, every capture") {
  rv::test::TempDir run("camera-vrig");
  write_run(run, fixture_manifest());
  fw::VirtualRigRawSource source(run);
  CHECK(source.path(fw::CameraRole::up) == run / "raw/capture-sky.dng");
  const fw::RawFile sky = source.raw_file(0, fw::CameraRole::up);
  CHECK(sky.name == "capture-sky.dng");
  CHECK(sky.bytes == rv::test::binary_bytes(3000, 1));
  CHECK(source.raw_file(0, fw::CameraRole::down).bytes == rv::test::binary_bytes(2000, 2));
  const fw::RawFile range = source.raw_file(7, fw::CameraRole::range);
  CHECK(range.name == "capture-range.dng");
  CHECK(range.bytes == rv::test::binary_bytes(1000, 3));
}

TEST_CASE("virtual-rig raw source: frames without a kind map by camera sky/ground/range") {
  rv::test::TempDir run("camera-vrig-nokind");
  nlohmann::json manifest = fixture_manifest();
  for (auto& f : manifest["frames"])
    f.erase("kind");
  write_run(run, manifest);
  fw::VirtualRigRawSource source(run);
  CHECK(source.raw_file(0, fw::CameraRole::down).name == "capture-ground.dng");
}

TEST_CASE("virtual-rig raw source: bad runs give one sentence naming the file") {
  rv::test::TempDir run("camera-vrig-bad");
  const std::string manifest_path = (run / "manifest.json").string();

  std::string what = construct_error(run);
  CHECK(what.find("cannot open '" + manifest_path + "'") != std::string::npos);

  rv::test::write_bytes(run / "manifest.json", rv::test::bytes_of("{ not json"));
  what = construct_error(run);
  CHECK(what.find(manifest_path) != std::string::npos);
  CHECK(what.find("invalid JSON") != std::string::npos);

  nlohmann::json manifest = fixture_manifest();
  manifest["schema"] = "rv.sim.manifest/9";
  write_run(run, manifest);
  what = construct_error(run);
  CHECK(what.find("field 'schema'") != std::string::npos);

  manifest = fixture_manifest();
  manifest["frames"].erase(1);
  write_run(run, manifest);
  what = construct_error(run);
  INFO(what);
  CHECK(what.find(manifest_path) != std::string::npos);
  CHECK(what.find("role 'down'") != std::string::npos);

  write_run(run, fixture_manifest());
  std::filesystem::remove(run / "raw/capture-range.dng");
  fw::VirtualRigRawSource source(run);
  try {
    (void)source.raw_file(0, fw::CameraRole::range);
    FAIL("raw_file should throw");
  } catch (const rv::Error& error) {
    CHECK(std::string(error.what()).find("capture-range.dng") != std::string::npos);
  }
}

TEST_CASE("synthetic raw source: deterministic, distinct per role and capture") {
  fw::SyntheticRawSource source(512);
  const fw::RawFile a = source.raw_file(3, fw::CameraRole::up);
  CHECK(a.bytes.size() == 512);
  CHECK(a.bytes == source.raw_file(3, fw::CameraRole::up).bytes);
  CHECK(a.bytes != source.raw_file(4, fw::CameraRole::up).bytes);
  CHECK(a.bytes != source.raw_file(3, fw::CameraRole::down).bytes);
}
