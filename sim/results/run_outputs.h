#pragma once
// The files a closed-loop run leaves in its output directory (docs/outputs.md):
//
//   summary.json     identity and metrics (run_summary.h)                       — deterministic
//   timeseries.csv   one line per step: ego state, tube, input, selected objects, safety
//                                                                               — deterministic
//   measured.csv     one line per step: the ego state the controller was given    — deterministic
//   timing.json      solver name, every step's solve time, mean / p99 / max (run_timing.h)
//   timing.csv       one line per step: t, solve_time_ms, iterations, fallback
//   trajectories.csv the ego and every agent at every step (trajectories.h)     — deterministic
//   profile.json     the paper's Fig. 5 data (run_profile.h; only when the record has a route
//                    centreline)                                                — deterministic
//
// (`clearance run` adds scenario.yaml, figure.svg and profile.svg.) Deterministic files carry no wall-clock
// value; numbers are written with fixed formats ({:.6f} for reals, plain integers), so equal
// inputs give byte-identical files. Every file is written atomically (files.h).

#include <string>

#include "metrics.h"
#include "run_record.h"
#include "run_summary.h"

namespace clearance::sim {

/// timeseries.csv content, header line first.
std::string TimeseriesCsv(const RunRecord& record);
/// measured.csv content, header line first.
std::string MeasuredCsv(const RunRecord& record);
/// timing.csv content, header line first.
std::string TimingCsv(const RunRecord& record);

/// Writes the files above into `dir` (created if missing), summary.json last: its
/// presence marks a complete run directory; trajectories.csv only with `trajectories` (it holds
/// every agent at every step: ~50 MB for a city drive). IoError if `dir` cannot be created or
/// written.
void WriteRunOutputs(const std::string& dir, const RunRecord& record, const RunSummary& summary,
                     bool trajectories = true);

}  // namespace clearance::sim
