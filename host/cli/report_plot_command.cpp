// rview report plot TABLE.csv -o PLOT.png --x COLUMN --y COLUMN [--series COLUMN] [--log-x]
//   [--log-y] [--title TEXT]
// A line plot of two numeric columns of a CSV (header line, comma-separated, no quoted
// fields), one curve per value of --series: for benchmark scripts (tools/bench) that compare
// error against run time of RenderView and a peer.
#include <spdlog/fmt/fmt.h>
#include <CLI/CLI.hpp>

#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "rv/core/error.hpp"
#include "rv/core/parse.hpp"
#include "rv/report/line_plot.hpp"

namespace rv::cli {
namespace {
struct PlotArgs {
  std::string table, output, x, y, series, title;
  bool log_x = false, log_y = false;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ','))
    out.push_back(field);
  if (!line.empty() && line.back() == ',')
    out.emplace_back();
  return out;
}

void run_plot(const GlobalOptions& options, const PlotArgs& a) {
  std::ifstream in(a.table);
  if (!in)
    throw Error({.file = a.table}, "cannot open the table");
  std::string line;
  if (!std::getline(in, line))
    throw Error({.file = a.table, .line = 1, .expected = "a header line"}, "empty table");
  const auto header = split(line);
  const auto column = [&](const std::string& name) -> std::size_t {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name)
        return i;
    throw Error({.file = a.table, .line = 1, .field = name, .expected = "a column of the header"},
                "no such column");
  };
  const std::size_t xi = column(a.x), yi = column(a.y);
  const bool by_series = !a.series.empty();
  const std::size_t si = by_series ? column(a.series) : 0;
  std::map<std::string, report::Series> curves;
  std::vector<std::string> order;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty())
      continue;
    const auto fields = split(line);
    if (fields.size() != header.size())
      throw Error({.file = a.table,
                   .line = number,
                   .expected = std::to_string(header.size()) + " fields",
                   .got = std::to_string(fields.size())},
                  "bad row");
    const std::string name = by_series ? fields[si] : a.y;
    if (!curves.count(name))
      order.push_back(name);
    auto& c = curves[name];
    c.name = name;
    c.x.push_back(
        parse_finite_double(trim(fields[xi]), {.file = a.table, .line = number, .field = a.x}));
    c.y.push_back(
        parse_finite_double(trim(fields[yi]), {.file = a.table, .line = number, .field = a.y}));
  }
  std::vector<report::Series> series;
  for (const auto& name : order)
    series.push_back(curves[name]);
  const auto stats = report::write_line_plot_png(
      a.output,
      {.title = a.title, .x_label = a.x, .y_label = a.y, .log_x = a.log_x, .log_y = a.log_y},
      series);
  print_result(options,
               {{"plot", a.output},
                {"series", order},
                {"points_drawn", stats.points_drawn},
                {"points_skipped", stats.points_skipped}},
               [&] {
                 fmt::print("wrote {} ({} curves, {} points)\n", a.output, order.size(),
                            stats.points_drawn);
               });
}
}  // namespace

void add_report_commands(CLI::App& app, const GlobalOptions& options) {
  CLI::App* report_cmd = app.add_subcommand("report", "Run reports");
  report_cmd->require_subcommand(1);
  auto a = std::make_shared<PlotArgs>();
  CLI::App* plot =
      report_cmd->add_subcommand("plot", "Line plot of two columns of a CSV, one curve per series");
  plot->add_option("table", a->table, "CSV with a header line")->required();
  plot->add_option("-o,--output", a->output, "PNG to write")->required();
  plot->add_option("--x", a->x, "Column for the x axis")->required();
  plot->add_option("--y", a->y, "Column for the y axis")->required();
  plot->add_option("--series", a->series, "Column whose values name the curves");
  plot->add_option("--title", a->title, "Plot title");
  plot->add_flag("--log-x", a->log_x, "Logarithmic x axis");
  plot->add_flag("--log-y", a->log_y, "Logarithmic y axis");
  plot->callback([&options, a] { run_plot(options, *a); });
}

}  // namespace rv::cli
