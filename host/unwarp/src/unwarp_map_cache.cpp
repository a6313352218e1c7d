#include "rv/unwarp/unwarp_map_cache.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv::unwarp {
namespace {

constexpr char kMagic[16] = {'R', 'V', 'U', 'N', 'W', 'A', 'R', 'P',
                             'M', 'A', 'P', '1', 0,   0,   0,   0};

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_array(std::string& out, const std::vector<T>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

}  // namespace

std::filesystem::path default_unwarp_map_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "renderview" / "unwarp";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "renderview" / "unwarp";
  return std::filesystem::temp_directory_path() / "renderview-unwarp";
}

std::filesystem::path unwarp_map_cache_path(const std::filesystem::path& dir,
                                            const std::string& key) {
  return dir / (key + ".rvmap");
}

std::optional<UnwarpMap> read_cached_unwarp_map(const std::filesystem::path& dir,
                                                const std::string& key) {
  const auto path = unwarp_map_cache_path(dir, key);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in)
    return std::nullopt;
  const auto get = [&](auto& v) {
    return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof(v)));
  };
  const auto get_array = [&](auto& v, std::size_t n) {
    v.resize(n);
    return static_cast<bool>(
        in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(v[0]))));
  };
  char magic[16];
  char stored_key[64];
  std::uint64_t height = 0, n = 0, fw = 0, fh = 0;
  double spacing = 0;
  if (!get(magic) || std::memcmp(magic, kMagic, 16) != 0 || !get(stored_key) ||
      std::string(stored_key, 64) != key || !get(height) || !get(n) || !get(fw) || !get(fh) ||
      !get(spacing))
    return std::nullopt;
  if (height < 2 || height > 16384 || n < 1 || n > 8 || fw < 8 || fh < 8 || fw > 1u << 20 ||
      fh > 1u << 20)
    return std::nullopt;
  UnwarpMap map;
  map.grid = sphere::LatLongGrid::with_height(height);
  map.supersample = static_cast<int>(n);
  map.frame_width_px = static_cast<int>(fw);
  map.frame_height_px = static_cast<int>(fh);
  map.max_sample_spacing_px = spacing;
  map.key = key;
  const std::size_t pixels = map.grid.pixel_count(), ns = map.samples_per_pixel();
  // The size must be exactly what the header says before anything large is allocated.
  const std::size_t expected = 16 + 64 + 4 * 8 + 8 + pixels * (1 + 4) + 2 * pixels * ns * 4;
  if (size != expected)
    return std::nullopt;
  if (!get_array(map.category, pixels) || !get_array(map.incidence_rad, pixels) ||
      !get_array(map.sample_u_px, pixels * ns) || !get_array(map.sample_v_px, pixels * ns))
    return std::nullopt;
  for (std::uint8_t c : map.category)
    if (c >= kMapCategoryCount)
      return std::nullopt;
  return map;
}

void write_cached_unwarp_map(const std::filesystem::path& dir, const UnwarpMap& map) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw Error(
        {.file = dir.string(), .field = "map_cache", .expected = "a folder that can be created"},
        "cannot create the map cache: " + ec.message());
  std::string out;
  out.reserve(128 + map.category.size() * 5 + map.sample_u_px.size() * 8);
  out.append(kMagic, 16);
  out.append(map.key.data(), std::min<std::size_t>(64, map.key.size()));
  out.append(64 - std::min<std::size_t>(64, map.key.size()), '\0');
  put(out, static_cast<std::uint64_t>(map.grid.height()));
  put(out, static_cast<std::uint64_t>(map.supersample));
  put(out, static_cast<std::uint64_t>(map.frame_width_px));
  put(out, static_cast<std::uint64_t>(map.frame_height_px));
  put(out, map.max_sample_spacing_px);
  put_array(out, map.category);
  put_array(out, map.incidence_rad);
  put_array(out, map.sample_u_px);
  put_array(out, map.sample_v_px);
  write_file_atomically(unwarp_map_cache_path(dir, map.key), out);
}

CachedMap cached_unwarp_map(const std::filesystem::path& dir,
                            const calib::mirror::UnifiedIntrinsics& intrinsics,
                            const calib::mirror::MirrorOrientation& orientation, int w, int h,
                            const UnwarpMapOptions& options, unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (!dir.empty()) {
    const std::string key = unwarp_map_key(intrinsics, orientation, w, h, options);
    if (auto cached = read_cached_unwarp_map(dir, key))
      return {std::move(*cached), true, seconds()};
  }
  CachedMap result{build_unwarp_map(intrinsics, orientation, w, h, options, threads), false, 0};
  if (!dir.empty())
    write_cached_unwarp_map(dir, result.map);
  result.build_seconds = seconds();
  return result;
}

}  // namespace rv::unwarp
