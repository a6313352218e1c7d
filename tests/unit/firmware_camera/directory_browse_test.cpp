// The libgphoto2 driver for real, against libgphoto2's "Directory Browse" camlib on a disk:
// port: the camlib lists and downloads the files of a directory but reports no events, so
// the driver finds new files by listing differences. The test drops files into the
// directory as a camera would write them to its card.
#include <doctest/doctest.h>

#include <algorithm>

#include "camera_test_support.hpp"
#include "rv/core/error.hpp"
#include "rv/firmware/gphoto2_camera.hpp"
#include "scratch_dir.hpp"

namespace {

namespace fw = rv::firmware;

// settle 0: return as soon as a look found files; no test waits on the real clock.
const fw::GphotoOptions kFast{
    .detection = fw::NewFileDetection::automatic, .settle_ms = 0.0, .poll_interval_ms = 5.0};

std::unique_ptr<fw::GphotoCamera> open_directory(const std::filesystem::path& dir,
                                                 fw::GphotoOptions options = kFast) {
  return fw::GphotoCamera::open("sky", "Directory Browse", "disk:" + dir.string(), options);
}

const fw::DownloadedFile* find(const std::vector<fw::DownloadedFile>& files,
                               const std::string& name) {
  const auto it = std::find_if(files.begin(), files.end(),
                               [&](const fw::DownloadedFile& f) { return f.name == name; });
  return it == files.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("Directory Browse: files dropped after opening are collected once, byte for byte") {
  rv::test::TempDir card("camera-dirbrowse");
  // Already on the card when the camera is opened: never "new".
  rv::test::write_bytes(card / "DCIM/100NIKON/DSC_0001.NEF", rv::test::bytes_of("old"));

  auto camera = open_directory(card);
  CHECK(camera->id() == "sky");
  CHECK(camera->identity().model == "Directory Browse");
  CHECK(camera->identity().port == "disk:" + card.path().string());
  CHECK(camera->collect_new_files(fw::monotonic_now_ns()).empty());
  // The camlib has no wait_for_event: automatic detection fell back to listings.
  CHECK(camera->detection() == fw::NewFileDetection::listing);

  const auto raw = rv::test::binary_bytes(200'000, 1);
  const auto jpeg = rv::test::binary_bytes(1'000, 2);
  rv::test::write_bytes(card / "DCIM/100NIKON/DSC_0002.NEF", raw);
  rv::test::write_bytes(card / "DCIM/100NIKON/DSC_0002.JPG", jpeg);
  const auto files = camera->collect_new_files(fw::monotonic_now_ns());
  REQUIRE(files.size() == 2);
  const fw::DownloadedFile* nef = find(files, "DSC_0002.NEF");
  const fw::DownloadedFile* jpg = find(files, "DSC_0002.JPG");
  REQUIRE(nef != nullptr);
  REQUIRE(jpg != nullptr);
  CHECK(nef->folder == "/DCIM/100NIKON");
  CHECK(nef->size_bytes == raw.size());
  CHECK(nef->bytes == raw);
  CHECK(jpg->bytes == jpeg);
  CHECK(jpg->size_bytes == jpeg.size());

  // Collected exactly once.
  CHECK(camera->collect_new_files(fw::monotonic_now_ns()).empty());

  // A new folder and the next capture.
  const auto next = rv::test::binary_bytes(5'000, 3);
  rv::test::write_bytes(card / "DCIM/101NIKON/DSC_0003.NEF", next);
  const auto later = camera->collect_new_files(fw::monotonic_now_ns());
  REQUIRE(later.size() == 1);
  CHECK(later[0].folder == "/DCIM/101NIKON");
  CHECK(later[0].name == "DSC_0003.NEF");
  CHECK(later[0].bytes == next);
  CHECK(camera->collect_new_files(fw::monotonic_now_ns()).empty());
}

TEST_CASE("Directory Browse: nothing new waits until the deadline, then returns empty") {
  rv::test::TempDir card("camera-dirbrowse-wait");
  auto camera = open_directory(card);
  const std::int64_t start_ns = fw::monotonic_now_ns();
  const std::int64_t deadline_ns = start_ns + 30'000'000;  // 30 ms
  CHECK(camera->collect_new_files(deadline_ns).empty());
  CHECK(fw::monotonic_now_ns() >= deadline_ns);
  CHECK(fw::monotonic_now_ns() - start_ns < 2'000'000'000);
}

TEST_CASE("Directory Browse: files stay listed after download (the card keeps its copy)") {
  rv::test::TempDir card("camera-dirbrowse-keep");
  auto camera = open_directory(card);
  rv::test::write_bytes(card / "a.nef", rv::test::bytes_of("A"));
  const auto files = camera->collect_new_files(fw::monotonic_now_ns());
  REQUIRE(files.size() == 1);
  CHECK(files[0].folder == "/");
  CHECK(files[0].name == "a.nef");
  CHECK(std::filesystem::exists(card / "a.nef"));
}

TEST_CASE("Directory Browse: settings it does not have are refused, naming the camera") {
  rv::test::TempDir card("camera-dirbrowse-config");
  auto camera = open_directory(card);
  CHECK_NOTHROW(camera->configure(
      {.image_format = fw::ImageFormat::unchanged, .exposure_mode = fw::ExposureMode::unchanged}));
  try {
    camera->configure(
        {.image_format = fw::ImageFormat::raw, .exposure_mode = fw::ExposureMode::unchanged});
    FAIL("configure(raw) should throw");
  } catch (const rv::Error& error) {
    const std::string what = error.what();
    CHECK(what.find("camera 'sky' (Directory Browse on disk:") != std::string::npos);
    CHECK(what.find("raw") != std::string::npos);
  }
}

TEST_CASE("Directory Browse: forcing event mode on a camlib without events is a clear error") {
  rv::test::TempDir card("camera-dirbrowse-events");
  fw::GphotoOptions options = kFast;
  options.detection = fw::NewFileDetection::events;
  auto camera = open_directory(card, options);
  try {
    (void)camera->collect_new_files(fw::monotonic_now_ns());
    FAIL("collect_new_files should throw");
  } catch (const rv::Error& error) {
    const std::string what = error.what();
    INFO(what);
    CHECK(what.find("camera 'sky' (Directory Browse on disk:" + card.path().string() + ")") !=
          std::string::npos);
    CHECK(what.find("cannot wait for camera events") != std::string::npos);
    CHECK(what.find("gphoto2 error") != std::string::npos);
  }
}
