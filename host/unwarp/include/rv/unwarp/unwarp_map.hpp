#pragma once
// The resampling map from a mirror camera's image to the latitude–longitude sphere
// (issue 8, docs/reference/unwarping.md). Computed once per calibration and grid, cached on
// disk (unwarp_map_cache.hpp), then applied to every frame of that camera (resample.hpp).
//
// For each output pixel the map holds n × n sample positions in the raw frame (full-
// resolution sensor pixels, OpenCV convention: pixel centres at integers, as the mirror
// calibration). The samples are the centres of n × n strata of equal solid angle in the
// pixel (equal steps in azimuth and in sin(elevation), so the mean over them estimates the
// pixel's solid-angle average), each projected through the unified model:
//   pixel = project(S R d)   (mirror_orientation.hpp).
// An output pixel is `measured` only when every one of its samples lands on the mirror
// (inside the rim, outside the blind spot and the mount, inside the frame with the margin the
// interpolation needs); otherwise it gets the category of the first thing in the way, so
// that the categories tile the sphere and their exact solid angles add up to 4π.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rv/calib/mirror/mirror_orientation.hpp"
#include "rv/calib/mirror/unified_model.hpp"
#include "rv/sphere/lat_long_grid.hpp"

namespace rv::unwarp {

enum class MapCategory : std::uint8_t {
  measured = 0,       // seen in the mirror
  blind_spot = 1,     // the camera's own reflection around the mirror axis
  mount = 2,          // the strut holding the camera (or a user mask)
  beyond_rim = 3,     // past the mirror's rim: the other mirror's half of the sphere
  outside_frame = 4,  // the mirror is cut by the frame's edge there (or the model is undefined)
};
inline constexpr std::size_t kMapCategoryCount = 5;
const char* to_string(MapCategory category);

// A wedge of azimuths hidden by a strut: the strut runs radially in the image, so it is a
// sector about the mirror axis; given as a world azimuth (from north, clockwise, the side of
// the rig the strut is on) and a half-width, both in degrees, in the nominal orientation.
struct MountWedge {
  double azimuth_deg = 90.0;
  double half_width_deg = 3.0;
};

struct UnwarpMapOptions {
  std::size_t height = 1024;         // output rows (width = 2 × height)
  int supersample = 2;               // n: n × n samples per output pixel, 1 … 8
  double rim_zenith_deg = 102.68;    // angle from the mirror axis where the rim is seen
  double rim_margin_deg = 0.5;       // kept clear of the rim (its bevel and edge blur)
  double blind_spot_deg = 5.0;       // half-angle about the axis of the camera's reflection
  std::vector<MountWedge> mounts{};  // struts
  // Optional user mask over the raw frame (width × height of the frame, 1 = not mirror, e.g.
  // a mount drawn by hand); a sample on a set pixel makes the output pixel `mount`.
  std::vector<std::uint8_t> frame_mask{};
  double frame_margin_px = 2.0;  // samples closer than this to the frame edge are outside
};

// rv::Error naming the option's field for values out of range (supersample outside 1–8,
// height < 2, angles not in (0°, 180°), margins < 0, a frame mask of the wrong size).
void validate(const UnwarpMapOptions& options, int frame_width_px, int frame_height_px);

// The rim's zenith angle seen from the camera: the rim at radius a on the paraboloid
// z = r²/(2p) is 2 atan(a/p) from the axis (the focal property of the paraboloid;
// docs/reference/mirror-model.md). The rig file's mirror geometry gives a and p.
double rim_zenith_deg(double rim_radius_mm, double focal_parameter_mm);

struct UnwarpMap {
  sphere::LatLongGrid grid{4, 2};
  int supersample = 1;
  int frame_width_px = 0, frame_height_px = 0;
  std::vector<std::uint8_t> category;  // per output pixel, a MapCategory
  // Per output pixel × n², sample positions (u, v) in the frame; meaningful where measured.
  std::vector<float> sample_u_px, sample_v_px;
  // Angle of incidence on the mirror at the pixel centre (rad), for the mirror reflectance:
  // the normal of a paraboloid bisects the ray to the camera and the world direction, so the
  // incidence is half the angle between the world direction and the mirror axis towards the
  // camera (exact for the single-viewpoint model, Nayar CVPR 1997).
  std::vector<float> incidence_rad;
  std::string key;  // hash of everything the map depends on (unwarp_map_key)

  std::size_t samples_per_pixel() const {
    return static_cast<std::size_t>(supersample) * static_cast<std::size_t>(supersample);
  }
  std::size_t count(MapCategory c) const;
  double solid_angle_sr(MapCategory c) const;  // exact, from the grid
  // Largest spacing between neighbouring samples of a measured pixel, in frame pixels: above
  // 2 px (one photosite pitch of a CFA channel) the samples would skip photosites and a small
  // sun could alias; the CLI reports it and suggests a larger n.
  double max_sample_spacing_px = 0;
};

// Builds the map (OpenMP-free; `threads` worker threads over rows). rv::Error for invalid
// intrinsics, orientation or options.
UnwarpMap build_unwarp_map(const calib::mirror::UnifiedIntrinsics& intrinsics,
                           const calib::mirror::MirrorOrientation& orientation, int frame_width_px,
                           int frame_height_px, const UnwarpMapOptions& options,
                           unsigned threads = 2);

// A user mask image (any 8-bit format OpenCV reads; non-zero = hidden) as a frame mask of 0/1;
// rv::Error naming the file when it cannot be read or is not frame_width × frame_height.
std::vector<std::uint8_t> read_frame_mask(const std::string& file, int frame_width_px,
                                          int frame_height_px);

// A hex digest of the intrinsics, orientation, frame size and options (SHA-256 of their
// canonical JSON), so a cached map is reused only for exactly the same inputs.
std::string unwarp_map_key(const calib::mirror::UnifiedIntrinsics& intrinsics,
                           const calib::mirror::MirrorOrientation& orientation, int frame_width_px,
                           int frame_height_px, const UnwarpMapOptions& options);

}  // namespace rv::unwarp
