#include "rv/firmware/file_hash.hpp"

#include <fstream>
#include <vector>

#include "rv/firmware/sha256.hpp"

namespace rv::firmware {

std::optional<StoredFile> hash_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::nullopt;
  Sha256 hash;
  std::vector<char> chunk(1 << 16);
  std::uint64_t size = 0;
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    hash.update(chunk.data(), n);
    size += n;
  }
  if (in.bad())
    return std::nullopt;
  return StoredFile{
      .file_name = path.filename().string(), .sha256 = to_hex(hash.finish()), .size_bytes = size};
}

}  // namespace rv::firmware
