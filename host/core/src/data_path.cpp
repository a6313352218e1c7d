#include "rv/core/data_path.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "rv/core/build_info.hpp"
#include "rv/core/error.hpp"

namespace rv {

std::filesystem::path data_directory() {
  if (const char* env = std::getenv("RV_DATA_DIR"); env != nullptr && *env != '\0') {
    return std::filesystem::path(env);
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "renderview";
    if (std::filesystem::is_directory(installed, ec))
      return installed;
  }
  return std::filesystem::path(build_info::source_data_dir);
}

std::filesystem::path data_file(std::string_view relative) {
  const auto dir = data_directory();
  auto path = dir / std::filesystem::path(relative);
  if (!std::filesystem::is_regular_file(path)) {
    throw Error({.file = path.string(),
                 .expected = "a built-in data file (set RV_DATA_DIR to the calib/data folder)"},
                "built-in data file not found");
  }
  return path;
}

}  // namespace rv
