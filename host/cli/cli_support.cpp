#include "cli_support.hpp"

#include <filesystem>
#include <iostream>

#include "rv/core/error.hpp"

namespace rv::cli {

void print_result(const GlobalOptions& options, const nlohmann::json& result,
                  const std::function<void()>& human) {
  if (options.json) {
    std::cout << result.dump(2) << '\n';
  } else {
    human();
  }
}

void require_report_dir(const std::string& dir) {
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw Error(
        {.file = dir, .field = "--report-dir", .expected = "an existing directory", .got = "none"},
        "report directory does not exist");
}

}  // namespace rv::cli
