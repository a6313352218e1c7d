// The frame list (TOML + single-band EXR frames): read back, and every mistake named.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "rv/core/error.hpp"
#include "rv/image/exr_io.hpp"
#include "rv/lwir/frame_list.hpp"

namespace rv::lwir {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("rv-lwir-frames-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void write_frame(const fs::path& p, std::size_t w, std::size_t h, float value,
                 const std::string& band = "LWIR") {
  image::RadianceImage img(w, h, {{.name = band, .unit = "W m-2 sr-1"}});
  img.plane(0).assign(w * h, value);
  image::write_exr(p, img);
}

const char* kImager =
    "[imager]\nwidth_px = 8\nheight_px = 6\nhorizontal_fov_deg = 40.0\nnoise_sigma = 0.05\n";

TEST_CASE("a frame list reads back with its geometry, pointing, band and pixels") {
  const TempDir d;
  write_frame(d.path / "a.exr", 8, 6, 21.5F);
  write_frame(d.path / "b.exr", 8, 6, 22.5F);
  std::ofstream(d.path / "frames.toml")
      << kImager
      << "[[frame]]\nfile = \"a.exr\"\nazimuth_deg = 0.0\nelevation_deg = 10.0\n"
         "[[frame]]\nfile = \"b.exr\"\nazimuth_deg = 30\nelevation_deg = 40\nroll_deg = -2.5\n";
  const FrameList list = load_frame_list(d.path / "frames.toml");
  REQUIRE(list.frames.size() == 2);
  CHECK(list.band.name == "LWIR");
  CHECK(list.band.unit == "W m-2 sr-1");
  CHECK(list.frames[1].pointing.azimuth_deg == 30.0);
  CHECK(list.frames[1].pointing.roll_deg == -2.5);
  CHECK(list.frames[0].noise_sigma == 0.05);
  CHECK(list.frames[0].geometry.horizontal_fov_deg == 40.0);
  CHECK(list.frames[1].radiance[5] == 22.5F);
}

TEST_CASE("frame list mistakes are named with file, line and field") {
  const TempDir d;
  write_frame(d.path / "a.exr", 8, 6, 21.5F);
  write_frame(d.path / "small.exr", 4, 6, 21.5F);
  write_frame(d.path / "other.exr", 8, 6, 21.5F, "MWIR");
  const auto message = [&](const std::string& frames) {
    std::ofstream(d.path / "f.toml", std::ios::trunc) << kImager << frames;
    try {
      (void)load_frame_list(d.path / "f.toml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message("[[frame]]\nfile = \"a.exr\"\nazimuth_deg = 0\nelevation_deg = 10\nelevation = 3\n")
            .find("unknown key") != std::string::npos);
  CHECK(message("[[frame]]\nfile = \"a.exr\"\nazimuth_deg = 0\nelevation_deg = 100\n")
            .find("elevation_deg") != std::string::npos);
  CHECK(message("[[frame]]\nfile = \"small.exr\"\nazimuth_deg = 0\nelevation_deg = 10\n")
            .find("8 x 6") != std::string::npos);
  CHECK(message("[[frame]]\nfile = \"a.exr\"\nazimuth_deg = 0\nelevation_deg = 10\n"
                "[[frame]]\nfile = \"other.exr\"\nazimuth_deg = 0\nelevation_deg = 10\n")
            .find("band differs") != std::string::npos);
  CHECK(message("[[frame]]\nfile = \"missing.exr\"\nazimuth_deg = 0\nelevation_deg = 10\n")
            .find("missing.exr") != std::string::npos);
  CHECK(message("").find("no frames") != std::string::npos);
}

}  // namespace
}  // namespace rv::lwir
