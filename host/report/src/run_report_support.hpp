#pragma once
// Private to rv_report: what the run report's section builders share. A RunFolder reads the
// artefacts of a run folder (a missing file is "not produced", a malformed one an rv::Error
// naming it) and turns their paths into links relative to the report; the cell helpers turn
// JSON values into table text without ever inventing a number (absent -> an em dash).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rv/report/html_report.hpp"

namespace rv::report::detail {

using nlohmann::json;

inline constexpr std::string_view kAbsent = "—";  // the cell of a value the JSON lacks

class RunFolder {
 public:
  RunFolder(std::filesystem::path run_dir, std::filesystem::path report_dir);

  const std::filesystem::path& run_dir() const noexcept { return run_dir_; }
  bool exists(const std::string& relative) const;
  // The link from the report's folder to RUN_DIR/relative ('/'-separated).
  std::string href(const std::string& relative) const;
  // RUN_DIR/relative parsed, or nullopt when the file does not exist. Throws rv::Error naming
  // the file when it is not JSON or holds a number beyond a double's range.
  std::optional<json> load(const std::string& relative) const;
  // Files under the run folder (relative, '/'-separated, sorted) whose name satisfies `keep`.
  template <typename Predicate>
  std::vector<std::string> find_files(Predicate keep) const;

 private:
  std::vector<std::string> all_files() const;
  std::filesystem::path run_dir_;
  std::filesystem::path report_dir_;
};

template <typename Predicate>
std::vector<std::string> RunFolder::find_files(Predicate keep) const {
  std::vector<std::string> kept;
  for (const auto& name : all_files())
    if (keep(name))
      kept.push_back(name);
  return kept;
}

// The value at a path of object keys, or nullptr when any step is absent or not an object.
const json* find(const json& root, std::initializer_list<std::string_view> keys);

// Table text of a JSON value: numbers by format_report_number, strings as they are, booleans
// "yes"/"no", null or absent as kAbsent, short arrays inline, objects as compact JSON.
std::string cell(const json* value);
inline std::string cell(const json& root, std::initializer_list<std::string_view> keys) {
  return cell(find(root, keys));
}
// "value ± sigma" when both are numbers (format_report_value_sigma), else cell(value).
std::string cell_with_sigma(const json* value, const json* sigma);
// The number at `value`, if it is one.
std::optional<double> number_at(const json* value);

// Adds an image block if RUN_DIR/relative exists, else records it as missing.
void add_image(HtmlSection& section, const RunFolder& run, const std::string& relative,
               std::string caption);
// Records `relative` as not produced by this run, with the sentence the page shows.
void mark_missing(HtmlSection& section, const std::string& relative);
// A generic view of any JSON object: its scalars as one key/value table, nested objects as
// their own tables (dotted captions), arrays of objects as tables with one column per key.
void add_json_tables(HtmlSection& section, const json& value, const std::string& caption);

// The sections, in the order the report shows them (one builder per file of this library).
HtmlSection composite_section(const RunFolder& run);
HtmlSection render_section(const RunFolder& run);
HtmlSection sphere_section(const RunFolder& run);
HtmlSection colour_calibration_section(const RunFolder& run);
HtmlSection sensor_calibration_section(const RunFolder& run);
HtmlSection mirror_calibration_section(const RunFolder& run);
HtmlSection convergence_section(const RunFolder& run);
HtmlSection validation_section(const RunFolder& run);
HtmlSection timings_section(const RunFolder& run);

}  // namespace rv::report::detail
