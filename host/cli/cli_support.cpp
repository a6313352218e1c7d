#include "cli_support.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string_view>
#include <utility>
#include <vector>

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

nlohmann::json with_written_files(nlohmann::json result,
                                  const std::vector<std::filesystem::path>& written) {
  result["files"] = nlohmann::json::array();
  for (const auto& p : written)
    result["files"].push_back(p.string());
  return result;
}

Error with_flag_names(const CLI::App& app, const Error& error) {
  const std::string& field = error.context().field;
  if (field.empty() || field.starts_with("-"))
    return error;
  // Where an option's flag is not its field's name.
  static const std::pair<std::string_view, std::string_view> kAliases[] = {
      {"rim_zenith_deg", "--rim-deg"},
      {"mounts", "--mount"},
      {"frame_mask", "--mask"},
      {"seam_half_width_deg", "--seam-deg"},
      {"overlap_report_deg", "--overlap-deg"},
      {"time_override", "--time"},
      {"out_dir", "--output"},
      {"orientation", "--orient"}};
  std::string flag = "--" + field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  for (const auto& [name, alias] : kAliases)
    if (field == name)
      flag = alias;
  // The command that ran, and its parents up to the app itself.
  std::vector<const CLI::App*> chain{&app};
  for (const CLI::App* at = &app;;) {
    const auto parsed = at->get_subcommands();
    if (parsed.empty())
      break;
    at = parsed.front();
    chain.push_back(at);
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    if ((*it)->get_option_no_throw(flag) != nullptr) {
      ErrorContext context = error.context();
      context.field = flag;
      return Error(context, error.description());
    }
  }
  return error;
}

}  // namespace rv::cli
