#pragma once
// One iteration of a solver's progress, for the convergence reports (DESIGN.md, "Numbers to
// report"): shared by the fits (Ceres) and the calibration files that carry their traces, so
// that a model library holds a trace without linking a solver (issue 23).
namespace rv {

struct FitIteration {
  int iteration = 0;
  double cost = 0.0;       // ½ Σ r², Ceres' cost
  double time_s = 0.0;     // cumulative solver time
  double step_norm = 0.0;  // |Δparameters| of the step
};

}  // namespace rv
