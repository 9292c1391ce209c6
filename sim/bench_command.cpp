// `clearance bench [--problems DIR] [--out FILE.json] [--solvers NAME...] [--write-problems DIR]`:
// replays closed-loop problem sequences on every backend and prints the paper's Table I layout,
// solver × (nominal, biasing) × (mean, p99, max) solve time [ms], with mean iterations and the
// agreement with the converged reference: the mean and largest relative excess of the cost over
// the best cost any iterate-to-convergence backend reached on the same problem.
//
// A sequence is a directory of problem files (one per control step, in file-name order), as
// `clearance run --record-problems DIR` writes them; DIR is either one sequence or a directory
// of sequences. Without --problems, built-in sequences are generated in-process: a closed loop
// of the controller (converged SQP) around a kinematic plant on a straight, a curved and an
// S-shaped reference with parked cars, pedestrians, cyclists and oncoming traffic
// (--write-problems saves them), once with biasing disabled ("nominal") and once enabled
// ("biasing"). Each sequence is replayed in order, every solve warm-started from the previous
// step's solution shifted by one stage (ShiftedWarmStart), as in the loop. A recorded sequence
// counts as "biasing" when its first problem has biasing enabled.
//
// Wall times are measured here and only here; they go to stdout and to --out, never into a
// file that must be deterministic.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "input_error.h"
#include "object_selector.h"
#include "problem_json.h"
#include "receding_horizon_controller.h"
#include "solvers/solve_time_stats.h"
#include "solvers/solver.h"

namespace clearance::cli {
namespace {

namespace fs = std::filesystem;

struct Sequence {
  std::string name;
  std::vector<MpcProblem> problems;
  bool biasing() const { return !problems.empty() && problems.front().biasing.enabled; }
};

// ---------------------------------------------------------------------------------------------
// Built-in sequences.

// A reference path from a curvature profile, tabulated every kStep metres by midpoint
// integration (as tests/data/make_problems.py does).
class Path {
 public:
  static constexpr double kStep = 0.05;
  Path(double length, const std::function<double(double)>& curvature) {
    double x = 0.0, y = 0.0, theta = 0.0;
    for (double s = 0.0; s <= length + kStep; s += kStep) {
      const double kap = curvature(s);
      poses_.push_back({x, y, theta, kap});
      const double th_mid = theta + 0.5 * kap * kStep;
      x += kStep * std::cos(th_mid);
      y += kStep * std::sin(th_mid);
      theta += kap * kStep;
    }
  }
  ReferencePose At(double s) const {
    const double f = std::clamp(s / kStep, 0.0, static_cast<double>(poses_.size() - 1));
    const size_t i = std::min(static_cast<size_t>(f), poses_.size() - 2);
    const double a = f - static_cast<double>(i);
    const ReferencePose& p = poses_[i];
    const ReferencePose& q = poses_[i + 1];
    return {p.x + a * (q.x - p.x), p.y + a * (q.y - p.y), p.theta + a * (q.theta - p.theta),
            p.kappa + a * (q.kappa - p.kappa)};
  }
  // Arc length of the point nearest to (x, y), searched around `guess`.
  double Project(double x, double y, double guess) const {
    double best = guess, best_d2 = INFINITY;
    for (double s = guess - 2.0; s <= guess + 2.0; s += 0.01) {
      const ReferencePose p = At(s);
      const double d2 = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = s;
      }
    }
    return best;
  }

 private:
  std::vector<ReferencePose> poses_;
};

// An agent moving along the path: arc length s0 + v·t, lateral offset l (+ left), its box.
struct PathAgent {
  ObjectClass object_class;
  double s0, v, lateral, length, width;
  bool oncoming = false;
};

struct Scenario {
  std::string name;
  double length;
  std::function<double(double)> curvature;
  double speed;
  std::vector<PathAgent> agents;
  double x0_offset = 0.0;
};

std::vector<Scenario> BuiltInScenarios() {
  // Agents are placed so the ego (starting at s = 0) meets them within the first 60 steps.
  return {
      {"straight_parked_pedestrian", 200.0, [](double) { return 0.0; }, 8.0,
       {{ObjectClass::kStatic, 14.0, 0.0, 2.1, 4.5, 1.9},
        {ObjectClass::kPedestrian, 30.0, 0.0, 1.9, 0.6, 0.6},
        {ObjectClass::kCar, 60.0, -8.0, -3.1, 4.5, 1.9, true}},
       0.3},
      {"curve_cyclist", 200.0, [](double s) { return s < 10.0 ? 0.0 : 0.03; }, 7.0,
       {{ObjectClass::kCyclist, 8.0, 3.0, 1.8, 1.8, 0.7}, {ObjectClass::kStatic, 30.0, 0.0, 2.2, 4.5, 1.9}},
       -0.2},
      {"s_curve_both_sides", 200.0, [](double s) { return 0.04 * std::sin(2.0 * M_PI * s / 60.0); }, 8.0,
       {{ObjectClass::kStatic, 12.0, 0.0, 2.1, 4.5, 1.9},
        {ObjectClass::kCar, 45.0, -7.0, -3.0, 4.5, 1.9, true},
        {ObjectClass::kPedestrian, 28.0, 0.0, 1.8, 0.6, 0.6}},
       0.0},
  };
}

MpcProblem ProblemAt(const Scenario& sc, const Path& path, const State& x, double s_ego, double time,
                     bool biasing) {
  MpcProblem p;
  p.biasing.enabled = biasing;
  p.x0 = x;
  const int N = p.N();
  const double Ts = p.horizon.Ts;
  std::vector<ReferencePose> refs;
  for (int k = 0; k <= N; ++k) {
    Stage st;
    st.v = sc.speed;
    st.ref = path.At(s_ego + sc.speed * Ts * k);
    // The lane: kerb 1.1 m to the left, up to 1.6 m into the oncoming lane on the right.
    st.e_lat_min = -1.6;
    st.e_lat_max = 1.1;
    refs.push_back(st.ref);
    p.stages.push_back(st);
  }
  std::vector<PredictedObject> objects;
  for (size_t i = 0; i < sc.agents.size(); ++i) {
    const PathAgent& a = sc.agents[i];
    PredictedObject o{fmt::format("agent{}", i), a.object_class, {}};
    for (int k = 0; k <= N; ++k) {
      const double s = a.s0 + a.v * (time + k * Ts);
      const ReferencePose r = path.At(s);
      o.footprints.push_back({r.x - a.lateral * std::sin(r.theta), r.y + a.lateral * std::cos(r.theta),
                              r.theta + (a.oncoming ? M_PI : 0.0), a.length, a.width});
    }
    objects.push_back(std::move(o));
  }
  const EgoFootprint ego;
  ApplySelection(SelectObjects(refs, ego, objects, SafetySettings{}, p.biasing.s_target), &p);
  return p;
}

// Closed loop: converged SQP, first input applied to the plant for one step, `steps` steps.
Sequence RunScenario(const Scenario& sc, int steps, bool biasing) {
  const Path path(sc.length, sc.curvature);
  RecedingHorizonController controller(MakeSolver("sqp"));
  const ReferencePose r0 = path.At(0.0);
  State x;
  x << r0.x - sc.x0_offset * std::sin(r0.theta), r0.y + sc.x0_offset * std::cos(r0.theta), r0.theta, r0.kappa,
      r0.kappa;
  Sequence seq{sc.name + (biasing ? "_biasing" : "_nominal"), {}};
  double s_ego = 0.0;
  const double Ts = Horizon{}.Ts;
  for (int t = 0; t < steps; ++t) {
    s_ego = path.Project(x(kX), x(kY), s_ego);
    MpcProblem p = ProblemAt(sc, path, x, s_ego, t * Ts, biasing);
    const ControlOutput out = controller.Step(p);
    x = IntegratePlant(x, out.u, sc.speed, p.vehicle.tau, Ts);
    seq.problems.push_back(std::move(p));
  }
  return seq;
}

// ---------------------------------------------------------------------------------------------
// Loading.

std::vector<fs::path> ProblemFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Sequence> LoadSequences(const std::string& root) {
  if (!fs::is_directory(root)) throw InputError(fmt::format("--problems: '{}' is not a directory", root));
  std::vector<fs::path> dirs;
  if (!ProblemFiles(root).empty()) {
    dirs.push_back(root);
  } else {
    for (const auto& entry : fs::directory_iterator(root)) {
      if (entry.is_directory()) dirs.push_back(entry.path());
    }
    std::sort(dirs.begin(), dirs.end());
  }
  std::vector<Sequence> out;
  for (const fs::path& d : dirs) {
    Sequence seq{d.filename().string(), {}};
    for (const fs::path& f : ProblemFiles(d)) seq.problems.push_back(LoadProblemFile(f.string()));
    if (!seq.problems.empty()) out.push_back(std::move(seq));
  }
  if (out.empty()) throw InputError(fmt::format("--problems: no problem files (*.json) under '{}'", root));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Replay and statistics.

struct Run {
  std::vector<double> solve_times;  // [s], one per problem
  std::vector<double> cost;
  std::vector<int> iterations;
  double max_violation = 0.0;
  int failures = 0;
};

// `repeat` > 1 solves each problem that many times from the same warm start (the result is
// identical: the backends are deterministic) and keeps the shortest time, to filter out
// preemption by other processes on a shared machine.
Run Replay(const std::string& solver_name, const std::vector<const Sequence*>& sequences, int repeat) {
  auto solver = MakeSolver(solver_name);
  Run run;
  for (const Sequence* seq : sequences) {
    std::optional<DecisionVariables> warm;
    for (const MpcProblem& p : seq->problems) {
      if (warm && warm->u.size() != p.N()) warm.reset();
      SolverResult r = solver->Solve(p, warm ? &*warm : nullptr);
      double seconds = r.solve_time;
      for (int i = 1; i < repeat; ++i) {
        r = solver->Solve(p, warm ? &*warm : nullptr);
        seconds = std::min(seconds, r.solve_time);
      }
      run.solve_times.push_back(seconds);
      run.cost.push_back(r.cost);
      run.iterations.push_back(r.iterations);
      run.max_violation = std::max(run.max_violation, r.constraint_violation);
      if (r.Usable(1e-6)) {
        warm = ShiftedWarmStart(r.z);
      } else {
        ++run.failures;
        warm.reset();
      }
    }
  }
  return run;
}

}  // namespace

void AddBenchCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string problems;
    std::string out;
    std::string write_problems;
    std::vector<std::string> solvers = SolverNames();
    int steps = 60;
    int repeat = 1;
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
  cmd->callback([run, opt] {
    *run = [opt] {
      std::vector<Sequence> sequences;
      if (!opt->problems.empty()) {
        sequences = LoadSequences(opt->problems);
      } else {
        for (const Scenario& sc : BuiltInScenarios()) {
          for (const bool biasing : {false, true}) sequences.push_back(RunScenario(sc, opt->steps, biasing));
        }
      }
      if (!opt->write_problems.empty()) {
        for (const Sequence& seq : sequences) {
          const fs::path dir = fs::path(opt->write_problems) / seq.name;
          fs::create_directories(dir);
          for (size_t i = 0; i < seq.problems.size(); ++i) {
            WriteJsonFile((dir / fmt::format("step_{:04d}.json", i)).string(), ProblemToJson(seq.problems[i]));
          }
        }
      }
      std::cerr << fmt::format("{} sequences\n", sequences.size());

      nlohmann::json rows = nlohmann::json::array();
      fmt::print("{:<9} {:<8} {:>8} {:>9} {:>9} {:>9} {:>7} {:>10} {:>10} {:>10} {:>6}\n", "solver", "variant",
                 "problems", "mean_ms", "p99_ms", "max_ms", "iters", "mean_gap", "max_gap", "violation", "fails");
      for (const bool biasing : {false, true}) {
        std::vector<const Sequence*> selected;
        size_t count = 0;
        for (const Sequence& seq : sequences) {
          if (seq.biasing() != biasing) continue;
          selected.push_back(&seq);
          count += seq.problems.size();
        }
        if (count == 0) continue;
        std::map<std::string, Run> runs;
        for (const std::string& name : opt->solvers) runs[name] = Replay(name, selected, opt->repeat);
        // The converged reference: per problem, the best cost of any backend that converged
        // (real-time iteration excluded: its per-step iterate is not meant to be converged).
        std::vector<double> best(count, INFINITY);
        for (const auto& [name, r] : runs) {
          if (name.find("-rti") != std::string::npos) continue;
          for (size_t i = 0; i < count; ++i) best[i] = std::min(best[i], r.cost[i]);
        }
        for (const std::string& name : opt->solvers) {
          const Run& r = runs[name];
          const SolveTimeStats t = ComputeSolveTimeStats(r.solve_times);
          const double mean = t.mean_ms, p99 = t.p99_ms, max = t.max_ms;
          double iters = 0.0, gap = 0.0, mean_gap = 0.0;
          for (size_t i = 0; i < count; ++i) {
            iters += static_cast<double>(r.iterations[i]) / count;
            if (std::isfinite(best[i])) {
              const double g = (r.cost[i] - best[i]) / std::max(std::abs(best[i]), 1e-9);
              gap = std::max(gap, g);
              mean_gap += g / count;
            }
          }
          const char* variant = biasing ? "biasing" : "nominal";
          fmt::print("{:<9} {:<8} {:>8} {:>9.3f} {:>9.3f} {:>9.3f} {:>7.2f} {:>10.2e} {:>10.2e} {:>10.2e} {:>6}\n", name,
                     variant, count, mean, p99, max, iters, mean_gap, gap, r.max_violation, r.failures);
          rows.push_back({{"solver", name},
                          {"biasing", biasing},
                          {"problems", count},
                          {"mean_ms", mean},
                          {"p99_ms", p99},
                          {"max_ms", max},
                          {"mean_iterations", iters},
                          {"mean_relative_cost_gap", mean_gap},
                          {"max_relative_cost_gap", gap},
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
