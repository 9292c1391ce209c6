// `clearance bench [--problems DIR] [--out FILE.json] [--solvers NAME...] [--write-problems DIR]
//                  [--comfort off|on|both]`:
// replays closed-loop problem sequences (bench/problem_sequences.h) on every backend and prints
// the paper's Table I layout, solver × (nominal, biasing) × (mean, p99, max) solve time [ms],
// each also with the comfort rows (the default ComfortSettings, enabled, added to problems that
// have none: "+comfort" variants, beside the same problems without them),
// with mean iterations and the agreement with the converged reference: the mean and largest
// relative excess of the cost over the best cost any iterate-to-convergence backend reached on
// the same problem. Without --problems, the built-in sequences (--write-problems saves them).
// Wall times go to stdout and to --out, never into a file that must be deterministic.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "problem_json.h"
#include "problem_sequences.h"
#include "solvers/solve_time_stats.h"
#include "solvers/solver.h"

namespace clearance::cli {

using bench::ReplayRun;
using bench::Sequence;
using bench::BuiltInSequences;
using bench::LoadSequences;
using bench::WriteSequences;
using bench::Replay;

void AddBenchCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string problems;
    std::string out;
    std::string write_problems;
    std::vector<std::string> solvers = SolverNames();
    int steps = 60;
    int repeat = 1;
    std::string comfort = "both";
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "Replay closed-loop problem sequences on every backend (Table I)");
  cmd->add_option("--problems", opt->problems, "Directory of problem files, or of such directories");
  cmd->add_option("--out", opt->out, "Write the table rows as JSON");
  cmd->add_option("--solvers", opt->solvers, "Backends to run")->check(CLI::IsMember(SolverNames()))->capture_default_str();
  cmd->add_option("--steps", opt->steps, "Control steps per built-in sequence")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--repeat", opt->repeat, "Solves per problem (same warm start); the fastest is kept")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--write-problems", opt->write_problems, "Save the built-in sequences as problem files here");
  cmd->add_option("--comfort", opt->comfort,
                  "Variants with the comfort rows (default limits) added to problems without them")
      ->check(CLI::IsMember({"off", "on", "both"}))
      ->capture_default_str();
  cmd->callback([run, opt] {
    *run = [opt] {
      const std::vector<Sequence> recorded =
          opt->problems.empty() ? BuiltInSequences(opt->steps) : LoadSequences(opt->problems);
      if (!opt->write_problems.empty()) WriteSequences(recorded, opt->write_problems);
      // The same sequences with the comfort rows: problems that have none get the defaults.
      std::vector<Sequence> with_comfort = recorded;
      for (Sequence& seq : with_comfort) {
        for (MpcProblem& p : seq.problems) {
          if (!p.comfort.enabled) {
            p.comfort = ComfortSettings{};
            p.comfort.enabled = true;
          }
        }
      }
      std::vector<std::pair<const std::vector<Sequence>*, bool>> sets;
      if (opt->comfort != "on") sets.push_back({&recorded, false});
      if (opt->comfort != "off") sets.push_back({&with_comfort, true});
      std::cerr << fmt::format("{} sequences\n", recorded.size());

      nlohmann::json rows = nlohmann::json::array();
      fmt::print("{:<9} {:<16} {:>8} {:>9} {:>9} {:>9} {:>7} {:>10} {:>10} {:>10} {:>6}\n", "solver", "variant",
                 "problems", "mean_ms", "p99_ms", "max_ms", "iters", "mean_gap", "max_gap", "violation", "fails");
      for (const auto& [sequences_ptr, comfort] : sets)
      for (const bool biasing : {false, true}) {
        const std::vector<Sequence>& sequences = *sequences_ptr;
        std::vector<const Sequence*> selected;
        size_t count = 0;
        for (const Sequence& seq : sequences) {
          if (seq.biasing() != biasing) continue;
          selected.push_back(&seq);
          count += seq.problems.size();
        }
        if (count == 0) continue;
        std::map<std::string, ReplayRun> runs;
        for (const std::string& name : opt->solvers) runs[name] = Replay(name, selected, opt->repeat);
        // The converged reference: per problem, the best cost of any backend that converged
        // (real-time iteration excluded: its per-step iterate is not meant to be converged).
        std::vector<double> best(count, INFINITY);
        for (const auto& [name, r] : runs) {
          if (name.find("-rti") != std::string::npos) continue;
          for (size_t i = 0; i < count; ++i) best[i] = std::min(best[i], r.cost[i]);
        }
        for (const std::string& name : opt->solvers) {
          const ReplayRun& r = runs[name];
          const SolveTimeStats t = ComputeSolveTimeStats(r.solve_times);
          const double mean = t.mean_ms, p99 = t.p99_ms, max = t.max_ms;
          double iters = 0.0, gap = 0.0, mean_gap = 0.0;
          bool have_reference = false;  // a converged backend ran beside it (not only sqp-rti)
          for (size_t i = 0; i < count; ++i) {
            iters += static_cast<double>(r.iterations[i]) / count;
            if (std::isfinite(best[i])) {
              have_reference = true;
              const double g = (r.cost[i] - best[i]) / std::max(std::abs(best[i]), 1e-9);
              gap = std::max(gap, g);
              mean_gap += g / count;
            }
          }
          const std::string variant = std::string(biasing ? "biasing" : "nominal") + (comfort ? "+comfort" : "");
          auto gap_text = [&](double g) { return have_reference ? fmt::format("{:.2e}", g) : std::string("-"); };
          fmt::print("{:<9} {:<16} {:>8} {:>9.3f} {:>9.3f} {:>9.3f} {:>7.2f} {:>10} {:>10} {:>10.2e} {:>6}\n", name,
                     variant, count, mean, p99, max, iters, gap_text(mean_gap), gap_text(gap), r.max_violation,
                     r.failures);
          const nlohmann::json no_gap;  // null: no converged reference to measure against
          rows.push_back({{"solver", name},
                          {"biasing", biasing},
                          {"comfort", comfort},
                          {"problems", count},
                          {"mean_ms", mean},
                          {"p99_ms", p99},
                          {"max_ms", max},
                          {"mean_iterations", iters},
                          {"mean_relative_cost_gap", have_reference ? nlohmann::json(mean_gap) : no_gap},
                          {"max_relative_cost_gap", have_reference ? nlohmann::json(gap) : no_gap},
                          {"max_violation", r.max_violation},
                          {"failures", r.failures}});
        }
      }
      if (!opt->out.empty()) WriteJsonFile(opt->out, rows);
      return 0;
    };
  });
}

}  // namespace clearance::cli
