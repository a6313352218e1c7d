#include "rv/image/sidecar.hpp"

#include <string>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv::image {
void write_json_sidecar(const std::filesystem::path& path, const nlohmann::json& value) {
  std::string text;
  try {
    text = value.dump(2) + "\n";
  } catch (const nlohmann::json::exception& error) {  // invalid UTF-8 in a string
    throw Error({.file = path.string()}, std::string("cannot encode JSON: ") + error.what());
  }
  write_file_atomically(path, text);
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  return JsonReader::parse_file(path, "JSON").json();
}

}  // namespace rv::image
