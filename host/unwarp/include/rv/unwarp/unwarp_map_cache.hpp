#pragma once
// The unwarp map cached on disk, computed once per calibration and grid (issue 8): a file
// DIR/<key>.rvmap named by unwarp_map_key, written atomically, read back only when its key,
// sizes and categories check out (a damaged or foreign file is rebuilt, never trusted).
// Layout (little-endian, docs/reference/unwarping.md): the 16-byte magic "RVUNWARPMAP1\0\0\0\0",
// the 64-character key, uint64 height, supersample, frame width, frame height, double
// max_sample_spacing_px, then category[pixels] (uint8), incidence_rad[pixels],
// sample_u_px[pixels·n²], sample_v_px[pixels·n²] (float32).
#include <filesystem>
#include <optional>

#include "rv/unwarp/unwarp_map.hpp"

namespace rv::unwarp {

// The default cache folder: $XDG_CACHE_HOME/renderview/unwarp, else
// ~/.cache/renderview/unwarp, else the system temporary folder's renderview-unwarp.
std::filesystem::path default_unwarp_map_cache_dir();

std::filesystem::path unwarp_map_cache_path(const std::filesystem::path& dir,
                                            const std::string& key);

// The cached map for `key`, or nullopt when there is none or it does not check out.
std::optional<UnwarpMap> read_cached_unwarp_map(const std::filesystem::path& dir,
                                                const std::string& key);

// Writes the map atomically (creating DIR); rv::Error naming the file on failure.
void write_cached_unwarp_map(const std::filesystem::path& dir, const UnwarpMap& map);

struct CachedMap {
  UnwarpMap map;
  bool from_cache = false;
  double build_seconds = 0;  // building or reading
};

// The map from the cache when present, else built and (when dir is not empty) cached.
CachedMap cached_unwarp_map(const std::filesystem::path& dir,
                            const calib::mirror::UnifiedIntrinsics& intrinsics,
                            const calib::mirror::MirrorOrientation& orientation, int frame_width_px,
                            int frame_height_px, const UnwarpMapOptions& options,
                            unsigned threads = 2);

}  // namespace rv::unwarp
