#include "report_markdown.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "robustness_table.h"
#include "text_format.h"

namespace clearance::sim {
namespace {

std::string Cell(double v, const char* fmt_spec = "{:.2f}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(fmt_spec), v) : "–";
}

// Text from files and child processes in a code span: any bytes, one intact span.
std::string Code(const std::string& text) {
  std::string t = MarkdownText(text);
  for (size_t p = t.find("\\`"); p != std::string::npos; p = t.find("\\`", p)) t.replace(p, 2, "'");
  for (size_t p = t.find("\\|"); p != std::string::npos; p = t.find("\\|", p)) t.erase(p, 1);
  return "`" + t + "`";
}

// "+0.230 m (95 % bootstrap interval +0.051 … +0.331 m)".
std::string WithInterval(const GainInterval& g) {
  return fmt::format("{} m (95 % bootstrap interval {} … {} m)", Cell(g.estimate, "{:+.3f}"), Cell(g.lo, "{:+.3f}"),
                     Cell(g.hi, "{:+.3f}"));
}

// Passes matched by (scenario, seed, agent, agent_pass) across the two variants.
std::string PairedMarkdown(const SuiteReport& r) {
  const double tol = r.paired_tolerance;
  const std::vector<PassPair> worse = WorsePairs(r.paired, tol);
  std::string s = "\n## Passes paired across variants\n\n";
  s += fmt::format("{} passes matched nominal → biasing by (scenario, seed, agent, agent_pass); {} nominal and {} "
                   "biasing passes have no partner. **{} got worse with biasing by more than {:g} m.** "
                   "Δ = biasing − nominal clearance.\n\n",
                   r.paired.pairs.size(), r.paired.only_a.size(), r.paired.only_b.size(), worse.size(), tol);
  s += fmt::format("Median Δ: {}, resampling scenarios as for the medians above.\n\n",
                   WithInterval(r.gain.paired_median));
  s += fmt::format("| class | matched | worse (Δ < −{0:g} m) | better (Δ > {0:g} m) | worst Δ [m] |\n", tol);
  s += "|---|---:|---:|---:|---:|\n";
  for (const auto& [c, cs] : SummarizeByClass(r.paired, tol)) {
    if (cs.matched == 0) continue;
    s += fmt::format("| {} | {} | {} | {} | {} |\n", ToString(c), cs.matched, cs.worse, cs.better,
                     Cell(cs.worst_delta, "{:+.3f}"));
  }
  if (!worse.empty()) {
    s += fmt::format("\nPasses that got worse by more than {:g} m, worst first:\n\n", tol);
    s += "| scenario | agent | pass | class | side | nominal [m] | biasing [m] | Δ [m] |\n";
    s += "|---|---|---:|---|---|---:|---:|---:|\n";
    for (const PassPair& q : worse) {
      s += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {:+.3f} |\n", q.a.scenario, q.a.agent,
                       q.a.agent_pass, ToString(q.a.object_class), SideName(q.b.side), q.a.clearance,
                       q.b.clearance, q.delta());
    }
  }
  return s;
}

// Every collision of every run, classified at its first contact (collision_events.h); nothing
// when there is none.
std::string CollisionsMarkdown(const SuiteReport& r) {
  std::string rows;
  int count = 0;
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) continue;
    for (const CollisionEvent& e : run.summary.metrics.collision_events) {
      ++count;
      rows += fmt::format("| {} | {} | {} | {} | {:.2f} | {} | {} | {:.2f} | {:.2f} | {} |\n",
                          MarkdownText(run.entry.name), VariantName(run.entry.variant), MarkdownText(e.agent),
                          ToString(e.object_class), e.time, ToString(e.kind), e.at_fault ? "yes" : "no", e.ego_speed,
                          e.agent_speed, e.footprints_touch ? "yes" : "no (SUMO's report)");
    }
  }
  if (count == 0) return "";
  return fmt::format(
             "\n## Collisions\n\n{} collisions, each at its first contact, classified as nuPlan's at-fault "
             "collision metric does (docs/outputs.md, \"Collisions and fault\"): not at fault when the ego "
             "stood or the agent came from behind.\n\n"
             "| scenario | variant | agent | class | time [s] | kind | at fault | ego speed [m/s] | agent speed [m/s] | "
             "footprints touch |\n|---|---|---|---|---:|---|---|---:|---:|---|\n",
             count) +
         rows;
}

std::string ComfortMarkdown(const SuiteReport& r) {
  std::string s =
      "\n## Comfort over the whole run and over the pass windows\n\n"
      "Worst over the runs. Pass windows: each pass's longitudinal-overlap interval extended by 1 s on each "
      "side.\n\n"
      "| variant | window | max lat. accel [m/s²] | max lat. jerk [m/s³] | max yaw rate [rad/s] | "
      "max yaw accel [rad/s²] | min lon. accel [m/s²] | max lon. accel [m/s²] | max lon. jerk [m/s³] |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary& v : r.variants) {
    for (const auto& [window, c] : {std::pair<const char*, const ComfortMaxima*>{"run", &v.comfort_run},
                                    std::pair<const char*, const ComfortMaxima*>{"passes", &v.comfort_passes}}) {
      s += fmt::format("| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n",
                       VariantName(v.variant), window, c->max_abs_lateral_accel, c->max_abs_lateral_jerk,
                       c->max_abs_yaw_rate, c->max_abs_yaw_accel, c->min_longitudinal_accel,
                       c->max_longitudinal_accel, c->max_abs_longitudinal_jerk);
    }
  }
  return s;
}

std::string ChecksMarkdown(const SuiteReport& r) {
  std::string s =
      "\n## Checks\n\nPer run (summary.json `checks`, docs/outputs.md): the worst value over the runs and how "
      "many runs fail the limit.\n\n| check | limit | nominal worst | nominal runs failed | biasing worst | "
      "biasing runs failed |\n|---|---:|---:|---:|---:|---:|\n";
  for (const CheckDefinition& d : CheckDefinitions()) {
    std::string row = fmt::format("| {} ", d.name);
    bool have_limit = false;
    std::string cells;
    for (const VariantSummary& v : r.variants) {
      const auto it = std::find_if(v.checks.begin(), v.checks.end(),
                                   [&](const VariantSummary::CheckAggregate& a) { return a.name == d.name; });
      if (it == v.checks.end()) {
        cells += "| – | – ";
        continue;
      }
      if (!have_limit) {
        row += fmt::format("| {} {}{} ", d.bound == CheckBound::kMax ? "≤" : "≥", it->limit,
                           std::string(d.unit).empty() ? "" : std::string(" ") + d.unit);
        have_limit = true;
      }
      cells += fmt::format("| {} | {} ", it->worst == INFINITY ? "∞" : Cell(it->worst, "{:.3f}"), it->runs_failed);
    }
    if (!have_limit) row += "| – ";
    s += row + cells + "|\n";
  }
  return s;
}

}  // namespace

std::string ReportMarkdown(const SuiteReport& r, bool have_png) {
  const VariantSummary& n = r.variants[0];
  const VariantSummary& b = r.variants[1];
  std::string s = fmt::format("# Suite {}\n\n", Code(r.suite));
  s += fmt::format("{} runs ({} scenarios × nominal/biasing on the same seed), {} failed.\n\n", r.runs.size(),
                   r.runs.size() / 2, n.failed_runs + b.failed_runs);
  if (!r.missing_shards.empty()) {
    std::string list;
    for (const int i : r.missing_shards) list += (list.empty() ? "" : ", ") + std::to_string(i);
    s += fmt::format("**Partial report:** shard(s) {} of {} missing.\n\n", list, r.shards);
  }
  s += "## Lateral clearance while passing (the paper's Fig. 6)\n\n";
  s += have_png ? "![clearance histograms](histogram.png)\n\n" : "";
  s += fmt::format("[histogram.svg](histogram.svg) · data: [clearance_nominal.csv](clearance_nominal.csv), "
                   "[clearance_biasing.csv](clearance_biasing.csv) ({:g} m bins, 0–{:g} m).\n\n",
                   r.histogram.bin_width, r.histogram.max_clearance);
  s += "Clearance: the lateral gap between the two footprints while they overlap longitudinally, the minimum per "
       "pass [m].\n\n";
  s += "| variant | class | passes | min | p10 | median | mean |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    auto row = [&](const std::string& cls, const ClearanceStats& st) {
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", VariantName(v->variant), cls, st.count, Cell(st.min),
                       Cell(st.p10), Cell(st.median), Cell(st.mean));
    };
    row("all", v->all);
    for (const ObjectClass c : kObjectClasses) {
      if (v->by_class.at(c).count > 0) row(ToString(c), v->by_class.at(c));
    }
  }
  s += fmt::format("\nMedian gain, biasing − nominal: {}, from {} resamples of the {} scenarios, each with its "
                   "two runs (a drive's passes are not independent, and which drives a suite holds decides its mix "
                   "of passes).\n",
                   WithInterval(r.gain.suite_median), r.gain.resamples, r.gain.scenarios);
  s += PairedMarkdown(r);
  s += "\n## Speed and clearance per pass\n\n";
  s += "[speed_clearance.svg](speed_clearance.svg): one point per pass, the ego's speed at closest approach "
       "against the clearance.\n\n";
  s += "| variant | passes | min speed | p10 | median | mean [m/s] |\n|---|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} |\n", VariantName(v->variant), v->speed.count, Cell(v->speed.min),
                     Cell(v->speed.p10), Cell(v->speed.median), Cell(v->speed.mean));
  }
  s += fmt::format("\nTime lost by biasing against the nominal run (ΔT + ΔD / v_final of the nominal run), over {} "
                   "scenarios: median {} s, mean {} s, max {} s.\n",
                   r.time_lost.scenarios, Cell(r.time_lost.median), Cell(r.time_lost.mean), Cell(r.time_lost.max));
  s += "\n## Safety and comfort\n\n";
  s += fmt::format(
      "| variant | runs | failed | collisions (runs) | at fault | max tube violation [m] | runs > {:g} m | "
      "max yaw rate [rad/s] | max lat. accel [m/s²] | max lat. jerk [m/s³] | max RMS lat. error [m] |\n",
      r.tube_tolerance);
  s += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += fmt::format("| {} | {} | {} | {} ({}) | {} | {:.3f} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n",
                     VariantName(v->variant), v->runs, v->failed_runs, v->collisions, v->runs_with_collision,
                     v->at_fault_collisions, v->max_tube_violation, v->runs_with_tube_violation, v->max_abs_yaw_rate,
                     v->max_abs_lateral_accel, v->max_abs_lateral_jerk, v->max_rms_lateral_error);
  }
  s += CollisionsMarkdown(r);
  s += ComfortMarkdown(r);
  s += ChecksMarkdown(r);
  if (!r.robustness.empty()) {
    s += "\n## Robustness: the car is not the controller's model\n\n";
    s += "Per perturbation (docs/suites.md) over its scenarios; oscillation counts sign changes of the lateral "
         "error e and the input u per 10 s after the first 5 s of each run (hysteresis 1 mm and 0.001 1/(m·s)).\n\n";
    s += RobustnessMarkdown(r.robustness);
  }
  s += "\n## Solver (the paper's Table I; wall clock on this machine, N = 60)\n\n";
  s += "|  | Average | p99 | Maximum | fallbacks | mean iterations |\n|---|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += fmt::format("| {}{} | {:.2f} ms | {:.2f} ms | {:.2f} ms | {} | {:.1f} |\n", v->solver.empty() ? "–" : MarkdownText(v->solver),
                     v->variant == Variant::kBiasing ? " (biasing)" : "", v->timing.mean_ms, v->timing.p99_ms,
                     v->timing.max_ms, v->solver_failures, v->mean_iterations);
  }
  s += "\n## Runs\n\n| scenario | variant | passes | min clearance [m] | collisions | max tube violation [m] | "
       "figure |\n|---|---|---:|---:|---:|---:|---|\n";
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) continue;
    const RunMetrics& m = run.summary.metrics;
    s += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | [figure]({}/figure.svg) |\n", MarkdownText(run.entry.name),
                     VariantName(run.entry.variant), m.passes.size(), Cell(m.min_clearance, "{:.3f}"), m.collisions,
                     m.max_tube_violation, run.entry.dir);
  }
  bool any_failed = false;
  for (const RunResult& run : r.runs) any_failed |= !run.entry.ok;
  if (any_failed) {
    s += "\n## Failed runs\n\n";
    for (const RunResult& run : r.runs) {
      if (run.entry.ok) continue;
      s += fmt::format("- {} ({}): {}\n", Code(run.entry.name), VariantName(run.entry.variant),
                       MarkdownText(run.entry.error));
    }
  }
  return s;
}

}  // namespace clearance::sim
