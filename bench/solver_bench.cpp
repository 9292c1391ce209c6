// Solver benchmark (not a test): solve time of every backend on a fixed, seeded set of N = 60
// problems, without and with biasing, each from a cold start (warm-started closed-loop
// sequences are replayed by `clearance bench`). Prints mean / p99 / max [ms], mean
// iterations, failures, and the worst relative cost gap to the best backend on each problem.
//
//   build/bench/solver_bench [--count 60] [--seed 1] [--json FILE]

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bench_problems.h"
#include "solvers/nlopt_solver.h"
#include "solvers/solve_time_stats.h"
#include "solvers/solver.h"

using namespace clearance;

int main(int argc, char** argv) {
  CLI::App app{"Benchmark every MPC backend on a fixed problem set"};
  int count = 60;
  std::uint64_t seed = 1;
  std::string json_out;
  std::vector<std::string> solvers = SolverNames();
  app.add_option("--count", count, "Problems per variant")->capture_default_str();
  app.add_option("--seed", seed, "Problem-set seed")->capture_default_str();
  app.add_option("--solvers", solvers, "Backends to run")->capture_default_str();
  app.add_option("--json", json_out, "Also write the rows as JSON");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json rows = nlohmann::json::array();
  fmt::print("{:<14} {:<9} {:<5} {:>9} {:>9} {:>9} {:>7} {:>11} {:>6}\n", "solver", "variant", "start", "mean_ms",
             "p99_ms", "max_ms", "iters", "cost_gap", "fails");
  for (const bool biasing : {false, true}) {
    const std::vector<MpcProblem> problems = bench::MakeBenchProblems(count, biasing, seed);
    std::map<std::string, std::vector<SolverResult>> cold;
    for (const std::string& name : solvers) {
      // "nlopt-keep-s": the NLopt backend with an s variable at every stage with an object,
      // the alternative formulation measured against the default elimination.
      std::unique_ptr<Solver> solver =
          name == "nlopt-keep-s" ? std::make_unique<NloptSolver>(SolverOptions{}, false) : MakeSolver(name);
      for (const MpcProblem& p : problems) cold[name].push_back(solver->Solve(p));
    }
    std::vector<double> best(problems.size(), INFINITY);
    for (const auto& [name, results] : cold) {
      for (size_t i = 0; i < results.size(); ++i) {
        if (results[i].Usable(1e-6)) best[i] = std::min(best[i], results[i].cost);
      }
    }
    for (const std::string& name : solvers) {
      {
        const std::vector<SolverResult>& results = cold.at(name);
        std::vector<double> times;
        double iterations = 0, gap = 0;
        int failures = 0;
        for (size_t i = 0; i < results.size(); ++i) {
          times.push_back(results[i].solve_time);
          iterations += results[i].iterations / static_cast<double>(results.size());
          if (!results[i].Usable(1e-6)) ++failures;
          gap = std::max(gap, (results[i].cost - best[i]) / std::max(1e-9, std::abs(best[i])));
        }
        const SolveTimeStats t = ComputeSolveTimeStats(times);
        const char* start = "cold";
        fmt::print("{:<14} {:<9} {:<5} {:>9.3f} {:>9.3f} {:>9.3f} {:>7.1f} {:>11.2e} {:>6}\n", name,
                   biasing ? "biasing" : "nominal", start, t.mean_ms, t.p99_ms, t.max_ms, iterations, gap, failures);
        rows.push_back({{"solver", name}, {"biasing", biasing}, {"start", start},
                        {"problems", results.size()}, {"mean_ms", t.mean_ms}, {"p99_ms", t.p99_ms}, {"max_ms", t.max_ms},
                        {"mean_iterations", iterations}, {"max_rel_cost_gap", gap}, {"failures", failures}});
      }
    }
  }
  if (!json_out.empty()) std::ofstream(json_out) << rows.dump(1) << '\n';
  return 0;
}
