// `clearance suite SUITE [--out DIR] [-j N] [--shard I/N] [--solver NAME] [--speed-from-safety on|off]
//                        [--timeout S]
//                        [--slurm [--tasks N] [--partition P]] [--no-report] [--no-progress] [--list]
//                        [--resume] [--thresholds FILE] [--no-trajectories]`
// Runs a scenario suite (docs/suites.md): every scenario nominal and biasing on the same seed,
// each run a `clearance run` child process, N at a time. Exit status 0 when every run
// succeeded, 1 when any failed (each is recorded with its error; the suite goes on), 2 on bad
// input; 130/143 when interrupted by SIGINT/SIGTERM (children terminated, the manifest keeps
// what finished; --resume completes it). With --slurm the suite is submitted as a Slurm job array (one shard per task, `sbatch
// --wait`) and the report is merged when the array is done.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "commands.h"
#include "errors.h"
#include "report_files.h"
#include "slurm.h"
#include "thresholds.h"
#include "solvers/solver.h"
#include "suite_file.h"
#include "suite_runner.h"
#include "variations.h"

namespace clearance::cli {
namespace {

namespace fs = std::filesystem;
using namespace clearance::sim;

int DefaultJobs() { return std::max(1u, std::thread::hardware_concurrency()); }

// The closing lines of a suite: per variant, the clearance statistics, safety and comfort
// maxima of the report just written, and where the figures and the report are.
void PrintSummary(const SuiteReport& r, const fs::path& dir) {
  std::cout << fmt::format("{:<8} {:>5} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>10} {:>9} {:>8} {:>8}\n", "variant",
                           "runs", "failed", "passes", "min", "p10", "median", "mean", "collisions", "max_tube",
                           "yaw_rate", "lat_acc");
  for (const VariantSummary& v : r.variants) {
    const ClearanceStats& c = v.all;
    std::cout << fmt::format("{:<8} {:>5} {:>6} {:>6} {:>6.2f} {:>6.2f} {:>6.2f} {:>6.2f} {:>10} {:>9.3f} {:>8.3f} {:>8.3f}\n",
                             VariantName(v.variant), v.runs, v.failed_runs, c.count, c.min, c.p10, c.median, c.mean,
                             v.collisions, v.max_tube_violation, v.max_abs_yaw_rate, v.max_abs_lateral_accel);
  }
  std::cout << "clearance [m], max_tube [m], yaw_rate [rad/s], lat_acc [m/s^2]\n";
  std::cout << fmt::format("histogram: {}  (and histogram.svg)\nreport:    {}  (and report.html)\n",
                           (dir / "histogram.png").string(), (dir / "report.md").string());
}

}  // namespace

void AddSuiteCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string suite;
    std::string out;
    int jobs = 0;
    std::string shard = "0/1";
    std::string solver;
    std::string speed_from_safety;
    std::string thresholds;
    double timeout = 0.0;
    bool slurm = false;
    int tasks = 0;
    std::string partition;
    bool no_report = false;
    bool no_progress = false;
    bool list = false;
    bool resume = false;
    bool no_trajectories = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("suite", "Run a scenario suite (nominal and biasing), in parallel or on Slurm");
  cmd->add_option("suite", opt->suite, "Suite file (YAML, docs/suites.md)")->required();
  cmd->add_option("--out", opt->out, "Suite directory (default: results/suite_<name>)");
  cmd->add_option("-j,--jobs", opt->jobs, "Parallel runs (default: the number of cores; 1 per Slurm task)");
  cmd->add_option("--shard", opt->shard, "Run only the deterministic slice I of N (scenario index mod N == I)")
      ->capture_default_str();
  cmd->add_option("--solver", opt->solver, "MPC backend for every run (default: each scenario's)")
      ->check(CLI::IsMember(SolverNames()));
  cmd->add_option("--speed-from-safety", opt->speed_from_safety,
                  "planner.speed_from_safety for every run, both variants (default: each scenario's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--thresholds", opt->thresholds, "Thresholds file (YAML) for every run's checks (docs/outputs.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--timeout", opt->timeout, "Kill a run after this many seconds of wall time (0: never)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--slurm", opt->slurm, "Submit as a Slurm job array (sbatch --wait), then merge the report");
  cmd->add_option("--tasks", opt->tasks, "Slurm array tasks = shards (default: the number of scenarios, at most 64)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--partition", opt->partition, "Slurm partition (default: the cluster's default)");
  cmd->add_flag("--no-report", opt->no_report, "Do not rebuild the report at the end");
  cmd->add_flag("--resume", opt->resume, "Keep the runs an interrupted suite finished; run only the missing and failed ones");
  cmd->add_flag("--no-trajectories", opt->no_trajectories,
                "No run writes trajectories.csv (the city suite: 6.5 GB with them, 0.2 GB without)");
  cmd->add_flag("--no-progress", opt->no_progress, "No progress line");
  cmd->add_flag("--list", opt->list, "Print the scenarios (index, name, seed, agents, target speed, duration) and exit");
  cmd->callback([run, opt] {
    *run = [opt] {
      const SuiteConfig suite = LoadSuiteFile(opt->suite);
      const Shard shard = ParseShard(opt->shard);
      if (opt->list) {
        const std::vector<SuiteUnit> units = ExpandSuite(suite);
        const std::vector<int> mine = ShardUnits(static_cast<int>(units.size()), shard);
        for (const int u : mine) {
          const Scenario& s = units[u].scenario;
          std::cout << fmt::format("{:4d} {:<28} seed {:>6}  {:>2} agents  target {:.3f} m/s  {:g} s\n", u,
                                   units[u].name, s.seed, s.agents.size(), s.planner.target_speed, s.duration);
        }
        std::cout << fmt::format("{} of {} scenarios, {} runs\n", mine.size(), units.size(), 2 * mine.size());
        return 0;
      }
      SuiteRunOptions o;
      o.out = opt->out.empty() ? fmt::format("results/suite_{}", suite.name) : opt->out;
      o.shard = shard;
      o.executable = SelfExecutable();
      if (!opt->solver.empty()) o.run_args = {"--solver", opt->solver};
      if (!opt->speed_from_safety.empty()) {
        o.run_args.insert(o.run_args.end(), {"--speed-from-safety", opt->speed_from_safety});
      }
      if (!opt->thresholds.empty()) {
        LoadThresholds(opt->thresholds);  // bad input is refused here, not in every run
        o.run_args.insert(o.run_args.end(), {"--thresholds", fs::absolute(opt->thresholds).string()});
      }
      if (opt->no_trajectories) o.run_args.push_back("--no-trajectories");
      o.timeout = opt->timeout;
      o.progress = !opt->no_progress;
      o.report = !opt->no_report;
      o.resume = opt->resume;

      if (!opt->slurm) {
        o.jobs = opt->jobs > 0 ? opt->jobs : DefaultJobs();
        const SuiteRunSummary s = RunSuite(suite, o);
        std::cout << fmt::format("suite {}: {} runs, {} failed -> {}\n", suite.name, s.runs, s.failed,
                                 fs::absolute(o.out).lexically_normal().string());
        if (s.report) PrintSummary(*s.report, fs::absolute(o.out).lexically_normal());
        return s.failed > 0 ? 1 : 0;
      }

      // Slurm: one shard per array task, each with -j jobs; blocks until the array is done.
      if (shard.count != 1) throw InputError("--slurm and --shard cannot be combined (--tasks sets the shards)");
      const int units = static_cast<int>(ExpandSuite(suite).size());
      SlurmOptions slurm;
      slurm.tasks = opt->tasks > 0 ? opt->tasks : std::min(units, 64);
      slurm.jobs_per_task = opt->jobs > 0 ? opt->jobs : 1;
      slurm.partition = opt->partition;
      const fs::path dir = fs::absolute(o.out).lexically_normal();
      const int status = SubmitToSlurm(fs::absolute(opt->suite).string(), suite.name, o, slurm);
      if (status != 0) std::cerr << fmt::format("warning: sbatch --wait exited with status {} (some task failed)\n", status);
      if (opt->no_report) return status == 0 ? 0 : 1;
      std::string png_error;
      SuiteReport report;
      try {
        report = RebuildReport({dir.string()}, dir.string(), &png_error);
      } catch (const InputError& e) {
        std::cerr << "error: merging the shards: " << e.what() << '\n';
        return 1;
      }
      if (!png_error.empty()) std::cerr << "warning: no histogram.png: " << png_error << '\n';
      std::cout << fmt::format("suite {}: {} Slurm tasks, {} failed runs -> {}\n", suite.name, slurm.tasks,
                               report.failed_runs(), dir.string());
      PrintSummary(report, dir);
      return report.failed_runs() > 0 ? 1 : 0;
    };
  });
}

}  // namespace clearance::cli
