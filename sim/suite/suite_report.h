#pragma once
// The results of a suite, aggregated from its runs: per variant the passing clearances overall
// and per class (the paper's Fig. 6), collisions, tube violations, comfort maxima and the
// solver's Table I statistics. SuiteSummaryJson is deterministic: byte-identical for equal run
// results however the runs were sharded; SuiteTimingJson carries the wall-clock figures.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checks.h"
#include "comfort.h"
#include "histogram_figure.h"
#include "json_reader.h"
#include "speed_clearance_figure.h"
#include "object_geometry.h"
#include "robustness_table.h"
#include "median_gain.h"
#include "paired_passes.h"
#include "passes_table.h"
#include "run_summary.h"
#include "shards.h"
#include "solvers/solve_time_stats.h"
#include "suite_statistics.h"

namespace clearance::sim {

/// One run of the suite: its manifest entry and, if it completed, what it wrote.
struct RunResult {
  RunEntry entry;
  RunSummary summary;               ///< valid when entry.ok
  std::vector<double> solve_times;  ///< [s], from timing.json (wall clock)
};

/// Reads `entry.root/entry.dir`/{summary,timing}.json. A run whose entry is not ok is returned
/// as is; a missing or malformed file turns the entry into a failure naming the file.
RunResult LoadRunResult(const RunEntry& entry);

struct VariantSummary {
  Variant variant = Variant::kNominal;
  int runs = 0;
  int failed_runs = 0;
  std::vector<double> clearances;  ///< all passes, in run order
  std::vector<SpeedClearancePoint> pass_speeds;  ///< the same passes: ego speed and clearance
  /// Per pass the ego's speed at closest approach: count, min, p10, median, mean [m/s].
  ClearanceStats speed;
  ClearanceStats all;
  std::map<ObjectClass, ClearanceStats> by_class;  ///< every class present in kObjectClasses
  int collisions = 0;              ///< sum of distinct colliding agents over runs
  int runs_with_collision = 0;
  int at_fault_collisions = 0;     ///< of those, the ego's fault (collision_events.h)
  std::map<CollisionKind, int> collisions_by_kind;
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
  /// The worst comfort over the runs: over each whole run and over its pass windows.
  ComfortMaxima comfort_run, comfort_passes;
  /// Per check (CheckDefinitions order): the worst value over the runs, the limit, and how many
  /// runs failed it.
  struct CheckAggregate {
    std::string name;
    double worst = 0.0;
    double limit = 0.0;
    int runs_failed = 0;
  };
  std::vector<CheckAggregate> checks;
};

/// The time the biasing run of a scenario loses against its nominal run: the extra time it needs
/// to cover the nominal run's distance, ΔT + ΔD / v, with v the nominal run's final speed
/// (both runs end at the duration or the route's end, cruising). Over the scenarios where both
/// runs succeeded and the nominal one ends moving (v > 0.5 m/s).
struct TimeLost {
  int scenarios = 0;
  double median = NAN, mean = NAN, max = NAN;  ///< [s]; negative: the biasing run was faster
};

struct SuiteReport {
  std::string suite;
  std::vector<RunResult> runs;     ///< ordered by (unit, variant)
  VariantSummary variants[2];      ///< [nominal, biasing]
  TimeLost time_lost;              ///< biasing against nominal
  double tube_tolerance = 0.01;    ///< [m]
  int shards = 1;
  std::vector<int> missing_shards;  ///< non-empty only for a partial report
  HistogramSettings histogram;
  /// The robustness table (robustness_table.h); empty unless the suite has perturbations.
  std::vector<RobustnessRow> robustness;
  std::vector<PassRow> passes;     ///< every pass of every successful run, in run order (passes.csv)
  Pairing paired;                  ///< nominal (a) with biasing (b)
  double paired_tolerance = 0.05;  ///< [m] a paired pass "got worse" when it lost more than this
  MedianGain gain;                 ///< biasing − nominal medians with bootstrap intervals

  int failed_runs() const { return variants[0].failed_runs + variants[1].failed_runs; }
};

SuiteReport BuildSuiteReport(const std::string& suite, std::vector<RunResult> runs);

nlohmann::ordered_json SuiteSummaryJson(const SuiteReport& r);  ///< deterministic

/// What summary.json's run_results keeps of one run, written by SuiteSummaryJson and read back
/// by `clearance compare` (which also builds one from a run directory's summary.json).
struct RunResultEntry {
  std::string name;
  Variant variant = Variant::kNominal;
  bool ok = false;
  std::string error;  ///< when !ok
  unsigned seed = 0;
  int passes = 0;
  double min_clearance = 0.0;
  int collisions = 0;
  int at_fault_collisions = 0;
  double max_tube_violation = 0.0;
  int solver_failures = 0;
  ComfortMaxima comfort_run, comfort_passes;
  std::vector<Check> checks;
};
RunResultEntry MakeRunResultEntry(const std::string& name, Variant variant, const RunSummary& s);
nlohmann::ordered_json RunResultEntryJson(const RunResultEntry& e);
RunResultEntry RunResultEntryFromJson(const JsonReader& r, const nlohmann::json& j, const std::string& path);

/// A suite's summary.json read back: its name and run_results. InputError naming the file.
struct SuiteSummaryRuns {
  std::string suite;
  std::vector<RunResultEntry> runs;
};
SuiteSummaryRuns LoadSuiteSummaryRuns(const std::string& path);
nlohmann::ordered_json SuiteTimingJson(const SuiteReport& r);

}  // namespace clearance::sim
