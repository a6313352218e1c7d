#pragma once
// The photon-transfer result and its report (docs/reference/photon-transfer.md):
//   ptc.json                       schema "rv.calib.ptc", version 1: every parameter per channel
//                                  with its 1σ uncertainty, or null with the reason
//   DIR/ptc-points.csv             the PTC steps, fit ranges, fitted values and deviations
//   DIR/ptc-fit-trace.csv          cost per solver iteration and run time, for every fit
//   DIR/ptc-CHANNEL.png            photon-transfer curve: σ²_y − σ²_y.dark against μ_y − μ_y.dark,
//                                  the K fit range and the fitted line
//   DIR/linearity-CHANNEL.png      relative deviation from the linearity fit, %
//   DIR/ptc-fit-cost.png           relative cost against iteration, every fit
//   DIR/ptc-fit-time.png           relative cost against solver time, every fit
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rv/calib/ptc_analysis.hpp"

namespace rv::calib {

inline constexpr const char* kPtcSchema = "rv.calib.ptc";
inline constexpr int kPtcSchemaVersion = 1;

struct PtcReport {
  std::vector<ChannelPtcResult> channels{};
  nlohmann::json inputs = nlohmann::json::object();  // what was analysed (paths, counts)
  double run_time_s = 0.0;                           // statistics + fits, wall time
};

nlohmann::json to_json(const PtcReport& report);
std::string points_csv(const PtcReport& report);
std::string fit_trace_csv(const PtcReport& report);

// Renders every file in memory, then writes each atomically into `dir` (which must exist).
// Returns the paths written. rv::Error if a plot cannot be drawn or a file cannot be written.
std::vector<std::filesystem::path> write_ptc_report(const PtcReport& report,
                                                    const std::filesystem::path& dir);

}  // namespace rv::calib
