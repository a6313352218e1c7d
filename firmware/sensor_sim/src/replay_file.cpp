#include "rv/firmware/sensor_sim/replay_file.hpp"

#include <algorithm>
#include <fstream>
#include <memory>
#include <optional>
#include <string_view>

#include "rv/core/error.hpp"

namespace rv::firmware::sensor_sim {

namespace {

// The time field of a timed NMEA sentence, or nothing.
std::optional<std::string> nmea_time_field(std::string_view line) {
  if (line.size() < 7 || (line[0] != '$' && line[0] != '!') || line[6] != ',')
    return {};
  const std::string_view type = line.substr(3, 3);
  int field = 0;
  if (type == "GGA" || type == "RMC" || type == "ZDA" || type == "GST" || type == "GNS" ||
      type == "GBS" || type == "GRS")
    field = 1;
  else if (type == "GLL")
    field = 5;
  else
    return {};
  const std::string_view body = line.substr(0, line.find('*'));
  std::size_t start = 0;
  for (int i = 0; i < field; ++i) {
    start = body.find(',', start);
    if (start == std::string_view::npos)
      return {};
    ++start;
  }
  const std::size_t end = body.find(',', start);
  std::string_view value =
      body.substr(start, end == std::string_view::npos ? body.npos : end - start);
  if (value.empty())
    return {};
  return std::string(value);
}

}  // namespace

ReplayFile::ReplayFile(const std::filesystem::path& log, ReplayOptions options)
    : loop_(options.loop) {
  std::ifstream in(log, std::ios::binary);
  if (!in)
    throw rv::Error("cannot read the replay log '" + log.string() + "'");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.empty() || line[0] == '#')
      continue;
    lines.push_back(std::move(line));
  }
  if (in.bad())
    throw rv::Error("cannot read the replay log '" + log.string() + "'");
  if (lines.empty())
    throw rv::Error("the replay log '" + log.string() + "' has no lines to replay");
  line_count_ = lines.size();

  bool any_time = false;
  for (const std::string& line : lines)
    any_time = any_time || nmea_time_field(line).has_value();
  const std::size_t per_tick = options.lines_per_tick > 0 ? options.lines_per_tick
                               : any_time                 ? 0
                                                          : 1;
  if (per_tick > 0) {
    for (std::size_t i = 0; i < lines.size(); i += per_tick)
      groups_.emplace_back(
          lines.begin() + static_cast<std::ptrdiff_t>(i),
          lines.begin() + static_cast<std::ptrdiff_t>(std::min(lines.size(), i + per_tick)));
    return;
  }
  std::optional<std::string> group_time;
  for (std::string& line : lines) {
    const std::optional<std::string> time = nmea_time_field(line);
    if (time && group_time && *time != *group_time)
      groups_.emplace_back();
    if (time)
      group_time = time;
    if (groups_.empty())
      groups_.emplace_back();
    groups_.back().push_back(std::move(line));
  }
}

std::vector<std::string> ReplayFile::next() {
  if (next_ >= groups_.size()) {
    if (!loop_)
      return {};
    next_ = 0;
  }
  std::vector<std::string> group = groups_[next_++];
  if (next_ == groups_.size())
    ++loops_;
  return group;
}

LineGenerator make_replay_generator(const std::filesystem::path& log, ReplayOptions options) {
  auto replay = std::make_shared<ReplayFile>(log, options);
  return [replay] { return replay->next(); };
}

}  // namespace rv::firmware::sensor_sim
