#pragma once
// The results of a scenario suite (docs/suites.md), rebuilt from its run directories:
//
//   DIR/shards/<I>_of_<N>.json   one manifest per shard: which runs it made and how they ended
//   DIR/runs/<name>/{nominal,biasing}/   each run's own `clearance run` directory
//
// From these the report writes into its output directory:
//   clearance_nominal.csv, clearance_biasing.csv   one passing clearance per line (Fig. 6 data)
//   histogram.svg, histogram.png                   the two histograms side by side (Fig. 6)
//   summary.json                                   per variant and class statistics — deterministic
//   timing.json                                    solver wall-clock statistics per variant
//   report.md                                      tables (Table I layout for the solver), figures
// Everything but timing.json and report.md is byte-identical for equal run results, however the
// runs were sharded.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "histogram_figure.h"
#include "metrics.h"
#include "object_geometry.h"

namespace clearance::sim {

/// Every suite run is made twice on the same seed: biasing off ("nominal") and on ("biasing").
enum class Variant { kNominal, kBiasing };
constexpr Variant kVariants[] = {Variant::kNominal, Variant::kBiasing};
const char* VariantName(Variant v);              ///< "nominal" / "biasing"
Variant VariantFromName(const std::string& name);  ///< InputError otherwise

/// One run as a shard manifest records it.
struct RunEntry {
  int unit = 0;          ///< index of its scenario in the suite's list (orders the outputs)
  std::string name;      ///< scenario or variation name
  Variant variant = Variant::kNominal;
  std::string dir;       ///< run directory, relative to the suite directory (e.g. runs/x/nominal)
  bool ok = false;       ///< the run finished and wrote its directory
  std::string error;     ///< why not, when !ok
  std::string root;      ///< the suite directory it was found in (not written to manifests)
};

struct ShardManifest {
  std::string suite;     ///< suite name
  int shard = 0;         ///< this shard, 0-based
  int shards = 1;        ///< number of shards
  int units = 0;         ///< number of scenarios in the whole suite
  std::vector<RunEntry> runs;
};
nlohmann::ordered_json ManifestJson(const ShardManifest& m);
ShardManifest ManifestFromJson(const nlohmann::json& j, const std::string& where);
/// DIR/shards/<I>_of_<N>.json
std::string ManifestPath(const std::string& suite_dir, int shard, int shards);

/// A passed agent as summary.json lists it.
struct PassRow {
  std::string agent;
  ObjectClass object_class = ObjectClass::kCar;
  Side side = Side::kLeft;
  double clearance = 0.0;
  double time = 0.0;
};

/// One run's results, read back from its directory.
struct RunResult {
  RunEntry entry;
  int steps = 0;
  int collisions = 0;
  double min_clearance = 0.0;  ///< +inf without passes
  double max_tube_violation = 0.0;
  double max_abs_yaw_rate = 0.0;
  double max_abs_lateral_accel = 0.0;
  double max_abs_lateral_jerk = 0.0;
  double rms_lateral_error = 0.0;
  std::string solver;
  int solver_failures = 0;
  double mean_iterations = 0.0;
  std::vector<PassRow> passes;
  std::vector<double> solve_times;  ///< [s], from timing.csv (wall clock)
};

/// Reads `entry.root/entry.dir`/summary.json and timing.csv. A run whose entry is not ok is
/// returned as is; a missing or malformed summary turns the entry into a failure naming the file.
RunResult LoadRunResult(const RunEntry& entry);

/// Reads every manifest under each `dirs[i]/shards/`, checks that they belong to one suite and
/// that all N shards are there exactly once, and returns the runs (`root` set to the suite dir
/// they came from) ordered by (unit, variant). InputError naming the directory and what is
/// missing or inconsistent (a shard missing or twice, a run listed twice, another suite).
/// With `missing_shards` non-null, missing shards are listed there instead of refused (a partial
/// report, e.g. of a Slurm array still running).
std::vector<RunEntry> CollectRuns(const std::vector<std::string>& dirs, std::string* suite_name,
                                  std::vector<int>* missing_shards = nullptr, int* shards = nullptr);

/// count, min, p10, median, mean (NaN when empty). Percentiles interpolate linearly between
/// order statistics: p_q = x[(n−1) q] (the "type 7" definition).
struct ClearanceStats {
  int count = 0;
  double min = 0.0, p10 = 0.0, median = 0.0, mean = 0.0;
};
ClearanceStats ComputeClearanceStats(std::vector<double> values);
double Percentile(const std::vector<double>& sorted, double q);

struct VariantSummary {
  Variant variant = Variant::kNominal;
  int runs = 0;
  int failed_runs = 0;
  std::vector<double> clearances;  ///< all passes, in run order
  ClearanceStats all;
  std::map<ObjectClass, ClearanceStats> by_class;  ///< every class present in kObjectClasses
  int collisions = 0;              ///< sum of distinct colliding agents over runs
  int runs_with_collision = 0;
  double max_tube_violation = 0.0;
  int runs_with_tube_violation = 0;  ///< runs with max_tube_violation > tube_tolerance
  double max_abs_yaw_rate = 0.0;
  double max_abs_lateral_accel = 0.0;
  double max_abs_lateral_jerk = 0.0;
  double max_rms_lateral_error = 0.0;
  std::string solver;              ///< solver name(s), comma-separated if runs differ
  int solver_failures = 0;
  double mean_iterations = 0.0;    ///< weighted by steps
  int steps = 0;
  SolveTimeStats timing;           ///< over every step of every run (wall clock)
};

struct SuiteReport {
  std::string suite;
  std::vector<RunResult> runs;     ///< ordered by (unit, variant)
  VariantSummary variants[2];      ///< [nominal, biasing]
  double tube_tolerance = 0.01;    ///< [m]
  int shards = 1;
  std::vector<int> missing_shards;  ///< non-empty only for a partial report
  HistogramSettings histogram;
};

SuiteReport BuildSuiteReport(const std::string& suite, std::vector<RunResult> runs);

nlohmann::ordered_json SuiteSummaryJson(const SuiteReport& r);  ///< deterministic
nlohmann::ordered_json SuiteTimingJson(const SuiteReport& r);
std::string ClearanceCsv(const VariantSummary& v);             ///< one "{:.6f}" per line
std::string ReportMarkdown(const SuiteReport& r, bool have_png);

/// Writes all report files into `out_dir` (atomically each). The PNG is made with rsvg-convert;
/// if it is not installed the report says so and *png_error tells why (no PNG is written).
void WriteSuiteReport(const std::string& out_dir, const SuiteReport& r, std::string* png_error);

/// `clearance report DIR...`: collect, load, build and write into out_dir. Returns the number of
/// failed runs.
/// With `partial`, missing shards are allowed and named in the report.
int RebuildReport(const std::vector<std::string>& dirs, const std::string& out_dir, std::string* png_error,
                  bool partial = false);

}  // namespace clearance::sim
