#pragma once
// The files a closed-loop run leaves in its output directory (docs/outputs.md):
//
//   summary.json     scenario, biasing, seed and the RunMetrics (metrics.h)   — deterministic
//   timeseries.csv   one line per step: ego state, tube, input, selected objects, safety
//                                                                               — deterministic
//   timing.json      solver name and wall-clock solve time mean / p99 / max [ms]
//   timing.csv       one line per step: t, solve_time_ms, iterations, fallback
//
// Deterministic files carry no wall-clock value; numbers are written with fixed formats
// ({:.6f} for reals, plain integers), so equal inputs give byte-identical files. Every file is
// written to a temporary name in the same directory and renamed into place.

#include <string>

#include <nlohmann/json.hpp>

#include "metrics.h"
#include "run_record.h"

namespace clearance::sim {

/// Identifies the run beyond what RunRecord holds.
struct RunInfo {
  std::string solver = "nlopt-slsqp";  ///< solver backend name (summary.json and timing.json)
};

/// summary.json content (key order fixed).
nlohmann::ordered_json SummaryJson(const RunRecord& record, const RunMetrics& metrics, const RunInfo& info);
/// timing.json content.
nlohmann::ordered_json TimingJson(const RunRecord& record, const RunInfo& info);
/// timeseries.csv content, header line first.
std::string TimeseriesCsv(const RunRecord& record);
/// timing.csv content, header line first.
std::string TimingCsv(const RunRecord& record);

/// Computes nothing: writes the four files above into `dir` (created if missing). InputError
/// if `dir` cannot be created or written.
void WriteRunOutputs(const std::string& dir, const RunRecord& record, const RunMetrics& metrics,
                     const RunInfo& info);

/// Serializes JSON with 2-space indentation, floating-point numbers as {:.6f} (−0 as 0,
/// non-finite as null), integers as integers; a trailing newline. Stable across runs.
std::string DumpJson(const nlohmann::ordered_json& j);

/// A real number as {:.6f}, "-0.000000" normalized to "0.000000"; "nan"/"inf" spelled out.
std::string FormatReal(double v);

/// A CSV field: quoted (with "" for ") when it holds a comma, quote or line break.
std::string CsvField(const std::string& s);

/// Writes `content` to `path` through `path.tmp.<pid>` and rename(2). InputError on failure.
void WriteFileAtomic(const std::string& path, const std::string& content);

}  // namespace clearance::sim
