#pragma once
// Helpers shared by the camera tests: writing a file's bytes and reading them back.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace rv::test {

inline std::vector<std::uint8_t> bytes_of(const std::string& text) {
  return {text.begin(), text.end()};
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// `size` pseudo-random bytes (all 256 values occur), different per `salt`.
inline std::vector<std::uint8_t> binary_bytes(std::size_t size, unsigned salt) {
  std::vector<std::uint8_t> bytes(size);
  std::uint32_t state = 2463534242u + salt;
  for (auto& byte : bytes) {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    byte = static_cast<std::uint8_t>(state);
  }
  return bytes;
}

}  // namespace rv::test
