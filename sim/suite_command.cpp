// `clearance suite SUITE [--out DIR] [-j N] [--shard I/N] [--solver NAME] [--timeout S]
//                        [--slurm [--tasks N] [--partition P]] [--no-report] [--no-progress] [--list]`
// Runs a scenario suite (docs/suites.md): every scenario nominal and biasing on the same seed,
// each run a `clearance run` child process, N at a time. Exit status 0 when every run
// succeeded, 1 when any failed (each is recorded with its error; the suite goes on), 2 on bad
// input. With --slurm the suite is submitted as a Slurm job array (one shard per task, `sbatch
// --wait`) and the report is merged when the array is done.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "input_error.h"
#include "report.h"
#include "run_outputs.h"
#include "solvers/solver.h"
#include "suite.h"

namespace clearance::cli {
namespace {

namespace fs = std::filesystem;
using namespace clearance::sim;

// Single-quotes a word for /bin/sh.
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

int DefaultJobs() { return std::max(1u, std::thread::hardware_concurrency()); }

// The closing lines of a suite: per variant, the clearance statistics, safety and comfort
// maxima of DIR/summary.json, and where the figures and the report are.
void PrintSummary(const fs::path& dir) {
  const fs::path file = dir / "summary.json";
  std::ifstream in(file);
  if (!in) return;  // --no-report, or the report failed (already said)
  const nlohmann::json j = nlohmann::json::parse(in);
  std::cout << fmt::format("{:<8} {:>5} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>10} {:>9} {:>8} {:>8}\n", "variant",
                           "runs", "failed", "passes", "min", "p10", "median", "mean", "collisions", "max_tube",
                           "yaw_rate", "lat_acc");
  for (const char* v : {"nominal", "biasing"}) {
    if (!j["variants"].contains(v)) continue;
    const nlohmann::json& s = j["variants"][v];
    const nlohmann::json& c = s["clearance"];
    auto num = [](const nlohmann::json& x) { return x.is_number() ? x.get<double>() : NAN; };
    std::cout << fmt::format("{:<8} {:>5} {:>6} {:>6} {:>6.2f} {:>6.2f} {:>6.2f} {:>6.2f} {:>10} {:>9.3f} {:>8.3f} {:>8.3f}\n", v,
                             s["runs"].get<int>(), s["failed_runs"].get<int>(), c["passes"].get<int>(), num(c["min"]),
                             num(c["p10"]), num(c["median"]), num(c["mean"]), s["collisions"].get<int>(),
                             num(s["max_tube_violation"]), num(s["max_abs_yaw_rate"]), num(s["max_abs_lateral_accel"]));
  }
  std::cout << "clearance [m], max_tube [m], yaw_rate [rad/s], lat_acc [m/s^2]\n";
  std::cout << fmt::format("histogram: {}  (and histogram.svg)\nreport:    {}\n", (dir / "histogram.png").string(),
                           (dir / "report.md").string());
}

}  // namespace

void AddSuiteCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string suite;
    std::string out;
    int jobs = 0;
    std::string shard = "0/1";
    std::string solver;
    double timeout = 0.0;
    bool slurm = false;
    int tasks = 0;
    std::string partition;
    bool no_report = false;
    bool no_progress = false;
    bool list = false;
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
  cmd->add_option("--timeout", opt->timeout, "Kill a run after this many seconds of wall time (0: never)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--slurm", opt->slurm, "Submit as a Slurm job array (sbatch --wait), then merge the report");
  cmd->add_option("--tasks", opt->tasks, "Slurm array tasks = shards (default: the number of scenarios, at most 64)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--partition", opt->partition, "Slurm partition (default: the cluster's default)");
  cmd->add_flag("--no-report", opt->no_report, "Do not rebuild the report at the end");
  cmd->add_flag("--no-progress", opt->no_progress, "No progress line");
  cmd->add_flag("--list", opt->list, "Print the scenarios (name, seed, agents, shard) and exit; runs nothing");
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
                                   units[u].name, s.seed, s.agents.size(), s.ego.target_speed, s.duration);
        }
        std::cout << fmt::format("{} of {} scenarios, {} runs\n", mine.size(), units.size(), 2 * mine.size());
        return 0;
      }
      SuiteRunOptions o;
      o.out = opt->out.empty() ? fmt::format("results/suite_{}", suite.name) : opt->out;
      o.shard = shard;
      o.executable = SelfExecutable();
      if (!opt->solver.empty()) o.run_args = {"--solver", opt->solver};
      o.timeout = opt->timeout;
      o.progress = !opt->no_progress;
      o.report = !opt->no_report;

      if (!opt->slurm) {
        o.jobs = opt->jobs > 0 ? opt->jobs : DefaultJobs();
        const SuiteRunSummary s = RunSuite(suite, o);
        std::cout << fmt::format("suite {}: {} runs, {} failed -> {}\n", suite.name, s.runs, s.failed,
                                 fs::absolute(o.out).lexically_normal().string());
        if (o.report && shard.count == 1) PrintSummary(fs::absolute(o.out).lexically_normal());
        return s.failed > 0 ? 1 : 0;
      }

      // Slurm: one shard per array task, each with -j jobs; blocks until the array is done.
      if (shard.count != 1) throw InputError("--slurm and --shard cannot be combined (--tasks sets the shards)");
      const int units = static_cast<int>(ExpandSuite(suite).size());
      const int tasks = opt->tasks > 0 ? opt->tasks : std::min(units, 64);
      const int jobs = opt->jobs > 0 ? opt->jobs : 1;
      const fs::path dir = fs::absolute(o.out).lexically_normal();
      fs::create_directories(dir / "slurm");
      std::string script = "#!/bin/sh\n# Written by `clearance suite --slurm`: shard $SLURM_ARRAY_TASK_ID of " +
                           std::to_string(tasks) + " of suite " + suite.name + ".\nexec";
      for (const std::string& w :
           std::vector<std::string>{o.executable, "suite", fs::absolute(opt->suite).string(), "--out", dir.string(),
                                    "-j", std::to_string(jobs), "--no-progress", "--no-report"}) {
        script += " " + ShellQuote(w);
      }
      script += " --shard \"$SLURM_ARRAY_TASK_ID/" + std::to_string(tasks) + "\"";
      for (const std::string& a : o.run_args) script += " " + ShellQuote(a);
      if (o.timeout > 0) script += fmt::format(" --timeout {}", o.timeout);
      script += "\n";
      const fs::path job = dir / "slurm" / "job.sh";
      WriteFileAtomic(job.string(), script);
      fs::permissions(job, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
      std::vector<std::string> args = {"sbatch", "--wait", fmt::format("--array=0-{}", tasks - 1),
                                       "--job-name=clearance-" + suite.name, fmt::format("--cpus-per-task={}", jobs),
                                       "--output=" + (dir / "slurm" / "task_%a.log").string()};
      if (!opt->partition.empty()) args.push_back("--partition=" + opt->partition);
      args.push_back(job.string());
      std::string command;
      for (const std::string& a : args) command += (command.empty() ? "" : " ") + ShellQuote(a);
      std::cerr << "submitting: " << command << '\n';
      const int status = std::system(command.c_str());
      if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) == 127) {
        throw std::runtime_error("sbatch could not be run (is Slurm installed and SLURM_CONF set?)");
      }
      if (WEXITSTATUS(status) != 0) {
        std::cerr << fmt::format("warning: sbatch --wait exited with status {} (some task failed)\n",
                                 WEXITSTATUS(status));
      }
      if (opt->no_report) return WEXITSTATUS(status) == 0 ? 0 : 1;
      std::string png_error;
      int failed = 0;
      try {
        failed = RebuildReport({dir.string()}, dir.string(), &png_error);
      } catch (const InputError& e) {
        std::cerr << "error: merging the shards: " << e.what() << '\n';
        return 1;
      }
      if (!png_error.empty()) std::cerr << "warning: no histogram.png: " << png_error << '\n';
      std::cout << fmt::format("suite {}: {} Slurm tasks, {} failed runs -> {}\n", suite.name, tasks, failed,
                               dir.string());
      PrintSummary(dir);
      return failed > 0 ? 1 : 0;
    };
  });
}

}  // namespace clearance::cli
