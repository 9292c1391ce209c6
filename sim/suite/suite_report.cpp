#include "suite_report.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "errors.h"
#include "files.h"
#include "json_reader.h"
#include "robustness_table.h"
#include "run_timing.h"
#include "text_format.h"

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

ojson StatsJson(const ClearanceStats& s) {
  return {{"passes", s.count}, {"min", JsonReal(s.min)}, {"p10", JsonReal(s.p10)}, {"median", JsonReal(s.median)},
          {"mean", JsonReal(s.mean)}};
}

}  // namespace

RunResult LoadRunResult(const RunEntry& entry) {
  RunResult r;
  r.entry = entry;
  if (!entry.ok) return r;
  const fs::path dir = fs::path(entry.root) / entry.dir;
  try {
    r.summary = LoadRunSummary((dir / "summary.json").string());
    r.solve_times = LoadRunTiming((dir / "timing.json").string()).solve_times;
  } catch (const InputError& e) {
    RunResult failed;
    failed.entry = entry;
    failed.entry.ok = false;
    failed.entry.error = WithoutSuitePath(e.what(), entry.root);
    return failed;
  }
  return r;
}

SuiteReport BuildSuiteReport(const std::string& suite, std::vector<RunResult> runs) {
  SuiteReport r;
  r.suite = suite;
  std::sort(runs.begin(), runs.end(), [](const RunResult& a, const RunResult& b) {
    return a.entry.unit != b.entry.unit ? a.entry.unit < b.entry.unit : a.entry.variant < b.entry.variant;
  });
  r.runs = std::move(runs);
  std::vector<PassRow> nominal_rows, biasing_rows;
  for (const Variant var : kVariants) {
    VariantSummary& v = r.variants[static_cast<int>(var)];
    v.variant = var;
    std::map<ObjectClass, std::vector<double>> by_class;
    std::set<std::string> solvers;
    std::vector<double> times;
    double iterations = 0.0;
    for (const RunResult& run : r.runs) {
      if (run.entry.variant != var) continue;
      ++v.runs;
      if (!run.entry.ok) {
        ++v.failed_runs;
        continue;
      }
      const RunMetrics& m = run.summary.metrics;
      for (const Pass& p : m.passes) {
        v.clearances.push_back(p.clearance);
        v.pass_speeds.push_back({p.ego_speed, p.clearance});
        by_class[p.object_class].push_back(p.clearance);
      }
      v.collisions += m.collisions;
      if (m.collisions > 0) ++v.runs_with_collision;
      v.at_fault_collisions += m.at_fault_collisions;
      for (const CollisionEvent& e : m.collision_events) ++v.collisions_by_kind[e.kind];
      v.max_tube_violation = std::max(v.max_tube_violation, m.max_tube_violation);
      if (m.max_tube_violation > r.tube_tolerance) ++v.runs_with_tube_violation;
      v.max_abs_yaw_rate = std::max(v.max_abs_yaw_rate, m.max_abs_yaw_rate);
      v.max_abs_lateral_accel = std::max(v.max_abs_lateral_accel, m.max_abs_lateral_accel);
      v.max_abs_lateral_jerk = std::max(v.max_abs_lateral_jerk, m.max_abs_lateral_jerk);
      v.max_rms_lateral_error = std::max(v.max_rms_lateral_error, m.rms_lateral_error);
      solvers.insert(run.summary.solver);
      v.solver_failures += m.solver_failures;
      iterations += m.mean_iterations * m.steps;
      v.steps += m.steps;
      times.insert(times.end(), run.solve_times.begin(), run.solve_times.end());
      v.comfort_run = Worst(v.comfort_run, m.comfort_run);
      v.comfort_passes = Worst(v.comfort_passes, m.comfort_passes);
      for (const Check& c : run.summary.checks) {
        auto it = std::find_if(v.checks.begin(), v.checks.end(),
                               [&](const VariantSummary::CheckAggregate& a) { return a.name == c.name; });
        const CheckBound bound = FindCheck(c.name).bound;
        if (it == v.checks.end()) {
          v.checks.push_back({c.name, c.value, c.limit, 0});
          it = v.checks.end() - 1;
        }
        if (bound == CheckBound::kMax ? c.value > it->worst : c.value < it->worst) it->worst = c.value;
        if (!c.ok) ++it->runs_failed;
      }
      const std::vector<PassRow> rows = PassRowsOf(run.entry.name, run.summary.seed, var, m);
      std::vector<PassRow>& variant_rows = var == Variant::kNominal ? nominal_rows : biasing_rows;
      variant_rows.insert(variant_rows.end(), rows.begin(), rows.end());
    }
    v.all = ComputeClearanceStats(v.clearances);
    std::vector<double> speeds;
    for (const SpeedClearancePoint& p : v.pass_speeds) {
      if (std::isfinite(p.speed)) speeds.push_back(p.speed);
    }
    v.speed = ComputeClearanceStats(speeds);
    for (const ObjectClass c : kObjectClasses) v.by_class[c] = ComputeClearanceStats(by_class[c]);
    for (const std::string& s : solvers) v.solver += (v.solver.empty() ? "" : ",") + s;
    v.mean_iterations = v.steps > 0 ? iterations / v.steps : 0.0;
    v.timing = ComputeSolveTimeStats(times);
  }
  // Time lost: pair each scenario's runs (sorted by unit, then variant).
  std::vector<double> lost;
  for (size_t i = 0; i + 1 < r.runs.size(); ++i) {
    const RunResult& a = r.runs[i];
    const RunResult& b = r.runs[i + 1];
    if (a.entry.unit != b.entry.unit || a.entry.variant != Variant::kNominal || b.entry.variant != Variant::kBiasing ||
        !a.entry.ok || !b.entry.ok) {
      continue;
    }
    const RunMetrics& n = a.summary.metrics;
    const RunMetrics& m = b.summary.metrics;
    if (!(n.final_speed > 0.5) || !std::isfinite(n.distance) || !std::isfinite(m.distance)) continue;
    lost.push_back((m.duration - n.duration) + (n.distance - m.distance) / n.final_speed);
  }
  if (!lost.empty()) {
    const ClearanceStats st = ComputeClearanceStats(lost);
    r.time_lost.scenarios = st.count;
    r.time_lost.median = st.median;
    r.time_lost.mean = st.mean;
    r.time_lost.max = *std::max_element(lost.begin(), lost.end());
  }
  // passes.csv in run order (unit, then variant); the paired view nominal → biasing.
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) continue;
    const std::vector<PassRow> rows =
        PassRowsOf(run.entry.name, run.summary.seed, run.entry.variant, run.summary.metrics);
    r.passes.insert(r.passes.end(), rows.begin(), rows.end());
  }
  r.paired = PairPasses(nominal_rows, biasing_rows);
  std::vector<ScenarioKey> scenarios;
  for (const RunResult& run : r.runs) {
    if (run.entry.ok) scenarios.emplace_back(run.entry.name, run.summary.seed);
  }
  r.gain = BootstrapMedianGain(scenarios, r.passes, r.paired);
  r.robustness = BuildRobustnessTable(r.runs);
  return r;
}

RunResultEntry MakeRunResultEntry(const std::string& name, Variant variant, const RunSummary& s) {
  RunResultEntry e;
  e.name = name;
  e.variant = variant;
  e.ok = true;
  e.seed = s.seed;
  const RunMetrics& m = s.metrics;
  e.passes = static_cast<int>(m.passes.size());
  e.min_clearance = m.min_clearance;
  e.collisions = m.collisions;
  e.at_fault_collisions = m.at_fault_collisions;
  e.max_tube_violation = m.max_tube_violation;
  e.solver_failures = m.solver_failures;
  e.comfort_run = m.comfort_run;
  e.comfort_passes = m.comfort_passes;
  e.checks = s.checks;
  return e;
}

ojson RunResultEntryJson(const RunResultEntry& e) {
  ojson o;
  o["name"] = e.name;
  o["variant"] = VariantName(e.variant);
  o["ok"] = e.ok;
  if (!e.ok) {
    o["error"] = e.error;
    return o;
  }
  o["passes"] = e.passes;
  o["min_clearance"] = JsonReal(e.min_clearance);
  o["collisions"] = e.collisions;
  o["max_tube_violation"] = e.max_tube_violation;
  // Issue 9: what `clearance compare` needs of each run.
  o["seed"] = e.seed;
  o["solver_failures"] = e.solver_failures;
  o["comfort"] = {{"run", ComfortToJson(e.comfort_run)}, {"passes", ComfortToJson(e.comfort_passes)}};
  o["checks"] = ChecksToJson(e.checks);
  o["at_fault_collisions"] = e.at_fault_collisions;  // issue 12
  return o;
}

RunResultEntry RunResultEntryFromJson(const JsonReader& r, const nlohmann::json& j, const std::string& path) {
  r.Object(j, path);
  RunResultEntry e;
  e.name = r.String(j, "name", path);
  try {
    e.variant = VariantFromName(r.String(j, "variant", path));
  } catch (const InputError& err) {
    r.Fail(JsonReader::Join(path, "variant"), err.what());
  }
  e.ok = r.Boolean(j, "ok", path);
  if (!e.ok) {
    e.error = r.String(j, "error", path);
    return e;
  }
  e.passes = r.Int(j, "passes", path);
  e.min_clearance = r.NumberOrNull(j, "min_clearance", path, INFINITY);
  e.collisions = r.Int(j, "collisions", path);
  // Absent from reports written before the collisions were classified.
  if (r.Has(j, "at_fault_collisions")) e.at_fault_collisions = r.Int(j, "at_fault_collisions", path);
  e.max_tube_violation = r.Number(j, "max_tube_violation", path);
  e.seed = static_cast<unsigned>(r.Integer(j, "seed", path, 0, UINT_MAX));
  e.solver_failures = r.Int(j, "solver_failures", path);
  const std::string cpath = JsonReader::Join(path, "comfort");
  const nlohmann::json& comfort = r.Object(r.Member(j, "comfort", path), cpath);
  e.comfort_run = ComfortFromJson(r, r.Member(comfort, "run", cpath), JsonReader::Join(cpath, "run"));
  e.comfort_passes = ComfortFromJson(r, r.Member(comfort, "passes", cpath), JsonReader::Join(cpath, "passes"));
  e.checks = ChecksFromJson(r, r.Member(j, "checks", path), JsonReader::Join(path, "checks"));
  return e;
}

SuiteSummaryRuns LoadSuiteSummaryRuns(const std::string& path) {
  const nlohmann::json j = ParseJsonText(ReadTextFile(path, "suite summary"), path);
  const JsonReader r(path, JsonReader::UnknownKeys::kIgnore);
  r.Object(j, "");
  SuiteSummaryRuns out;
  out.suite = r.String(j, "suite", "");
  const nlohmann::json& runs = r.Array(r.Member(j, "run_results", ""), "run_results");
  for (size_t i = 0; i < runs.size(); ++i) {
    out.runs.push_back(RunResultEntryFromJson(r, runs[i], fmt::format("run_results[{}]", i)));
  }
  return out;
}

ojson SuiteSummaryJson(const SuiteReport& r) {
  ojson j;
  j["suite"] = r.suite;
  j["runs"] = r.runs.size();
  ojson failed = ojson::array();
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) failed.push_back({{"name", run.entry.name}, {"variant", VariantName(run.entry.variant)}});
  }
  j["failed_runs"] = failed;
  if (!r.missing_shards.empty()) j["missing_shards"] = r.missing_shards;  // partial reports only
  j["histogram"] = {{"bin_width", r.histogram.bin_width}, {"max_clearance", r.histogram.max_clearance}};
  j["tube_tolerance"] = r.tube_tolerance;
  ojson variants;
  for (const VariantSummary& v : r.variants) {
    ojson o;
    o["runs"] = v.runs;
    o["failed_runs"] = v.failed_runs;
    o["clearance"] = StatsJson(v.all);
    ojson classes;
    for (const ObjectClass c : kObjectClasses) classes[ToString(c)] = StatsJson(v.by_class.at(c));
    o["clearance_by_class"] = classes;
    o["pass_speed"] = StatsJson(v.speed);
    o["collisions"] = v.collisions;
    o["runs_with_collision"] = v.runs_with_collision;
    o["max_tube_violation"] = v.max_tube_violation;
    o["runs_with_tube_violation"] = v.runs_with_tube_violation;
    o["max_abs_yaw_rate"] = v.max_abs_yaw_rate;
    o["max_abs_lateral_accel"] = v.max_abs_lateral_accel;
    o["max_abs_lateral_jerk"] = v.max_abs_lateral_jerk;
    o["max_rms_lateral_error"] = v.max_rms_lateral_error;
    o["solver"] = {{"name", v.solver}, {"failures", v.solver_failures}, {"mean_iterations", v.mean_iterations},
                   {"steps", v.steps}};
    // Issue 9: the worst comfort over whole runs and over pass windows; the checks.
    o["comfort"] = {{"run", ComfortToJson(v.comfort_run)}, {"passes", ComfortToJson(v.comfort_passes)}};
    ojson checks = ojson::object();
    for (const VariantSummary::CheckAggregate& c : v.checks) {
      checks[c.name] = {{"worst", JsonReal(c.worst)}, {"limit", c.limit}, {"runs_failed", c.runs_failed}};
    }
    o["checks"] = checks;
    // Issue 12: of the collisions, the ego's fault, and each kind (collision_events.h).
    o["at_fault_collisions"] = v.at_fault_collisions;
    ojson kinds = ojson::object();
    for (const auto& [kind, count] : v.collisions_by_kind) kinds[ToString(kind)] = count;
    o["collisions_by_kind"] = kinds;
    variants[VariantName(v.variant)] = o;
  }
  j["variants"] = variants;
  if (!r.robustness.empty()) j["robustness"] = RobustnessJson(r.robustness);  // suites with perturbations
  j["time_lost"] = {{"scenarios", r.time_lost.scenarios}, {"median", JsonReal(r.time_lost.median)},
                    {"mean", JsonReal(r.time_lost.mean)}, {"max", JsonReal(r.time_lost.max)}};
  ojson runs = ojson::array();
  for (const RunResult& run : r.runs) {
    RunResultEntry e;
    if (run.entry.ok) {
      e = MakeRunResultEntry(run.entry.name, run.entry.variant, run.summary);
    } else {
      e.name = run.entry.name;
      e.variant = run.entry.variant;
      e.error = run.entry.error;
    }
    runs.push_back(RunResultEntryJson(e));
  }
  j["run_results"] = runs;
  // Issue 9: passes paired nominal → biasing by (scenario, seed, agent, agent_pass).
  ojson paired;
  paired["tolerance"] = r.paired_tolerance;
  paired["matched"] = r.paired.pairs.size();
  paired["unmatched"] = {{"nominal", r.paired.only_a.size()}, {"biasing", r.paired.only_b.size()}};
  paired["worse"] = WorsePairs(r.paired, r.paired_tolerance).size();
  ojson by_class;
  for (const auto& [c, cs] : SummarizeByClass(r.paired, r.paired_tolerance)) {
    by_class[ToString(c)] = {{"matched", cs.matched}, {"worse", cs.worse}, {"better", cs.better},
                             {"worst_delta", JsonReal(cs.worst_delta)}};
  }
  paired["by_class"] = by_class;
  j["paired_passes"] = paired;
  auto interval = [](const GainInterval& i) {
    return ojson{{"estimate", JsonReal(i.estimate)}, {"lo", JsonReal(i.lo)}, {"hi", JsonReal(i.hi)}};
  };
  j["median_gain"] = {{"scenarios", r.gain.scenarios},
                      {"resamples", r.gain.resamples},
                      {"suite_median", interval(r.gain.suite_median)},
                      {"paired_median", interval(r.gain.paired_median)}};
  return j;
}

ojson SuiteTimingJson(const SuiteReport& r) {
  ojson j;
  j["suite"] = r.suite;
  for (const VariantSummary& v : r.variants) {
    j[VariantName(v.variant)] = {{"name", v.solver},       {"samples", v.timing.samples}, {"mean_ms", v.timing.mean_ms},
                                 {"p99_ms", v.timing.p99_ms}, {"max_ms", v.timing.max_ms}};
  }
  return j;
}

}  // namespace clearance::sim
