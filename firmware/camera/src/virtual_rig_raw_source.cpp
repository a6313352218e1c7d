// Reading a virtual-rig run's manifest (docs/formats/virtual-rig-captures.md) for the
// simulated cameras.
#include <nlohmann/json.hpp>

#include <array>
#include <cerrno>
#include <fstream>
#include <iterator>
#include <sstream>

#include "rv/core/error.hpp"
#include "rv/firmware/raw_source.hpp"

namespace rv::firmware {

namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw_system_error(errno, "cannot open '" + path.string() + "' for reading");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  if (in.bad())
    throw_system_error(errno, "cannot read '" + path.string() + "'");
  return bytes;
}

std::size_t role_index(CameraRole role) {
  return static_cast<std::size_t>(role);
}

// The role a manifest frame belongs to, or -1 for frames of no camera role.
int frame_role(const nlohmann::json& frame) {
  using Table = std::array<std::pair<const char*, CameraRole>, 3>;
  static const Table kByKind{{{"sky-mirror", CameraRole::up},
                              {"ground-mirror", CameraRole::down},
                              {"at-range", CameraRole::range}}};
  static const Table kByCamera{
      {{"sky", CameraRole::up}, {"ground", CameraRole::down}, {"range", CameraRole::range}}};
  const bool by_kind = frame.contains("kind");
  const auto& table = by_kind ? kByKind : kByCamera;
  const nlohmann::json& key = by_kind ? frame["kind"] : frame.value("camera", nlohmann::json());
  if (!key.is_string())
    return -1;
  for (const auto& [name, role] : table) {
    if (key.get<std::string>() == name)
      return static_cast<int>(role);
  }
  return -1;
}

}  // namespace

VirtualRigRawSource::VirtualRigRawSource(const fs::path& run_dir) {
  const fs::path manifest_path = run_dir / "manifest.json";
  const std::vector<std::uint8_t> bytes = read_bytes(manifest_path);
  const auto bad = [&](const std::string& field, const std::string& expected,
                       const std::string& got) {
    return Error(
        ErrorContext{
            .file = manifest_path.string(), .field = field, .expected = expected, .got = got},
        "not a virtual-rig capture manifest");
  };
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(bytes.begin(), bytes.end());
  } catch (const nlohmann::json::parse_error& error) {
    throw Error(ErrorContext{.file = manifest_path.string()},
                std::string("invalid JSON: ") + error.what());
  }
  if (!manifest.is_object() || manifest.value("schema", "") != "rv.sim.manifest/1") {
    throw bad("schema", "'rv.sim.manifest/1'",
              manifest.is_object() && manifest.contains("schema") ? manifest["schema"].dump()
                                                                  : "nothing");
  }
  if (!manifest.contains("frames") || !manifest["frames"].is_array()) {
    throw bad("frames", "an array of frames", "nothing");
  }
  for (std::size_t i = 0; i < manifest["frames"].size(); ++i) {
    const nlohmann::json& frame = manifest["frames"][i];
    if (!frame.is_object())
      continue;
    const int role = frame_role(frame);
    if (role < 0)
      continue;
    const std::string field = "frames[" + std::to_string(i) + "].raw";
    if (!frame.contains("raw") || !frame["raw"].is_string()) {
      throw bad(field, "the raw file's path relative to the run directory",
                frame.contains("raw") ? frame["raw"].dump() : "nothing");
    }
    paths_[role] = run_dir / frame["raw"].get<std::string>();
  }
  for (CameraRole role : {CameraRole::up, CameraRole::down, CameraRole::range}) {
    if (paths_[role_index(role)].empty()) {
      throw bad("frames",
                "a frame for role '" + std::string(to_string(role)) +
                    "' (kind sky-mirror, ground-mirror or at-range)",
                "none");
    }
  }
}

const fs::path& VirtualRigRawSource::path(CameraRole role) const {
  return paths_[role_index(role)];
}

RawFile VirtualRigRawSource::raw_file(std::size_t, CameraRole role) {
  const fs::path& file = path(role);
  return RawFile{.name = file.filename().string(), .bytes = read_bytes(file)};
}

RawFile SyntheticRawSource::raw_file(std::size_t capture_index, CameraRole role) {
  std::ostringstream header;
  header << "RVSIMRAW role=" << to_string(role) << " capture=" << capture_index << "\n";
  const std::string text = header.str();
  RawFile file{.name = "synthetic-" + std::string(to_string(role)) + ".raw",
               .bytes = std::vector<std::uint8_t>(text.begin(), text.end())};
  // xorshift64 seeded by role and capture: the same bytes for the same capture.
  std::uint64_t state =
      std::uint64_t{0x9E3779B97F4A7C15} ^ (capture_index * 3 + role_index(role) + 1);
  while (file.bytes.size() < size_bytes_) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    file.bytes.push_back(static_cast<std::uint8_t>(state >> 56));
  }
  return file;
}

}  // namespace rv::firmware
