// `clearance run SCENARIO [--biasing on|off] [--speed-from-safety on|off] [--solver NAME] [--seed N] [--out DIR] [--overwrite]
//                         [--record-problems DIR] [--profile] [--thresholds FILE]
//                         [--fail-on GROUP,...] [--no-trajectories] [--gui] [--gui-delay S] [--gui-screenshot T ...]`
// Runs one scenario in closed loop with SUMO and writes into DIR: summary.json,
// timeseries.csv, trajectories.csv (not with --no-trajectories), profile.json (deterministic), timing.json, timing.csv
// (wall clock), scenario.yaml (the fully resolved configuration), figure.svg, profile.svg and
// the marker .clearance-run listing them. DIR must not exist, be empty, or (with --overwrite) be
// an earlier run's directory holding nothing but what that run wrote (common/output_dir.h);
// anything else is refused before the run starts. DIR is assembled as DIR.tmp-XXXXXX and
// renamed into place only when everything is written; on failure or SIGINT/SIGTERM it is
// removed (and by the SIGABRT handler should libsumo abort), so a DIR that exists is complete.
// A --record-problems directory left by a failed run holds a file INCOMPLETE.
// The checks in summary.json use the limits of --thresholds (default: checks.h). With
// --fail-on, a completed run exits 1 when a check of a named group fails (collision, tube,
// comfort, road, ttc, progress, speed, or all), naming each on stderr; otherwise it exits 0.
// With --gui the same run is shown in sumo-gui (drawing only: the files are the same), and
// --gui-screenshot T writes sumo-gui's view at simulated time T as DIR/gui_<T>s.png.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "commands.h"
#include "errors.h"
#include "files.h"
#include "interrupt.h"
#include "output_dir.h"
#include "metrics.h"
#include "profile_figure.h"
#include "run_figure.h"
#include "run_outputs.h"
#include "run_profile.h"
#include "scenario_yaml.h"
#include "solvers/solver.h"
#include "sumo_run.h"
#include "thresholds.h"

namespace clearance::cli {
namespace {

namespace fs = std::filesystem;
using namespace clearance::sim;

void PrintProfile(const ClosedLoopTiming& t, std::ostream& os) {
  const double per = t.simulated > 0 ? 1.0 / t.simulated : 0.0;
  os << fmt::format(
      "profile: {} steps, {:.2f} s simulated; wall time per simulated second: SUMO {:.4f} s, "
      "perception+planning {:.4f} s, solving {:.4f} s, plant {:.4f} s, total {:.4f} s (setup {:.3f} s)\n",
      t.steps, t.simulated, t.world * per, t.perception_planning * per, t.solving * per, t.plant * per,
      (t.world + t.perception_planning + t.solving + t.plant) * per, t.setup);
}

}  // namespace

/// gui_6.00s.png: the file name of a screenshot at simulated time t.
std::string GuiScreenshotName(double t) { return fmt::format("gui_{:.2f}s.png", t); }

namespace {

// Removes the temporary output directory unless released (also should SUMO abort the process).
struct TempDir {
  explicit TempDir(fs::path p) : path(std::move(p)) { RemoveOnAbort(path.string()); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    ForgetOnAbort(path.string());
    if (!keep && !path.empty()) {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  }
  fs::path path;
  bool keep = false;
};

// Moves the complete run from `tmp` to `target`, which CheckOutputTarget allowed: absent, empty,
// or an earlier run of ours (then only the files its marker lists are removed).
void PlaceOutput(TempDir& tmp, const fs::path& target) {
  std::error_code ec;
  if (fs::is_directory(target, ec) && !fs::is_empty(target, ec)) {
    const fs::path old = target.string() + ".old-" + tmp.path.extension().string().substr(5);
    fs::rename(target, old, ec);
    if (ec) throw IoError(fmt::format("{}: cannot move the earlier run aside: {}", target.string(), ec.message()));
    fs::rename(tmp.path, target, ec);
    if (ec) {
      fs::rename(old, target);
      throw IoError(fmt::format("{}: cannot rename into place: {}", target.string(), ec.message()));
    }
    if (!RemoveOwnOutput(old.string(), OutputKind::kRun)) {
      std::cerr << fmt::format("warning: {} kept: it held files the earlier run did not write\n", old.string());
    }
  } else {
    if (fs::is_directory(target, ec)) fs::remove(target, ec);  // empty
    fs::rename(tmp.path, target, ec);
    if (ec) throw IoError(fmt::format("{}: cannot rename into place: {}", target.string(), ec.message()));
  }
  tmp.keep = true;
}

// The check groups of a --fail-on list; InputError for an unknown one.
std::vector<std::string> FailOnGroups(const std::string& list) {
  const std::vector<std::string> known = CheckGroups();
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    if (name == "all") {
      out.insert(out.end(), known.begin(), known.end());
    } else if (std::find(known.begin(), known.end(), name) != known.end()) {
      out.push_back(name);
    } else {
      std::string names;
      for (const std::string& k : known) names += k + ", ";
      throw InputError(fmt::format("--fail-on: unknown check group '{}' (known: {}all)", name, names));
    }
    start = comma + 1;
  }
  return out;
}

}  // namespace

void AddRunCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string scenario;
    std::string biasing;
    std::string speed_from_safety;
    std::string solver;
    long long seed = -1;
    std::string out;
    std::string record_problems;
    bool profile = false;
    std::string thresholds;
    std::string fail_on;
    bool overwrite = false;
    bool no_trajectories = false;
    bool gui = false;
    double gui_delay = 0.0;
    std::vector<double> gui_screenshots;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario in closed loop with SUMO; write results");
  cmd->add_option("scenario", opt->scenario, "Scenario file (YAML, docs/scenario_format.md)")->required();
  cmd->add_option("--biasing", opt->biasing, "Clearance biasing (default: the scenario's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--speed-from-safety", opt->speed_from_safety,
                  "Slow down where the predicted safety is small (default: the scenario's planner.speed_from_safety)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--solver", opt->solver, "MPC backend (default: the scenario's)")
      ->check(CLI::IsMember(SolverNames()));
  cmd->add_option("--seed", opt->seed, "SUMO seed, 0..2147483647 (default: the scenario's)")->check(CLI::Range(0LL, 2147483647LL));
  cmd->add_option("--out", opt->out, "Output directory (default: results/<name>_biasing_<on|off>): new or empty");
  cmd->add_flag("--overwrite", opt->overwrite, "Replace an earlier run in --out (only the files that run wrote)");
  cmd->add_flag("--no-trajectories", opt->no_trajectories,
                "Do not write trajectories.csv (every agent at every step, ~50 MB a city drive; `clearance replay` needs it)");
  cmd->add_option("--record-problems", opt->record_problems, "Write every step's problem file here");
  cmd->add_flag("--profile", opt->profile, "Print wall time per simulated second by part of the loop");
  cmd->add_option("--thresholds", opt->thresholds, "Thresholds file (YAML) with the check limits (docs/outputs.md)");
  cmd->add_option("--fail-on", opt->fail_on,
                  "Exit 1 when a check of these groups fails: collision,tube,comfort,road,ttc,progress,speed or all");
  cmd->add_flag("--gui", opt->gui, "Show the run in sumo-gui (needs an X display; the outputs are the same)");
  cmd->add_option("--gui-delay", opt->gui_delay, "With --gui: pause this long after every step [s]")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--gui-screenshot", opt->gui_screenshots,
                  "With --gui: save sumo-gui's view at simulated time T [s] as DIR/gui_<T>s.png (repeatable)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->callback([run, opt] {
    *run = [opt] {
      Scenario scenario = LoadScenarioFile(opt->scenario);
      if (!opt->biasing.empty()) scenario.controller.biasing.enabled = opt->biasing == "on";
      if (!opt->solver.empty()) scenario.controller.solver = opt->solver;
      if (!opt->speed_from_safety.empty()) scenario.planner.speed_from_safety.enabled = opt->speed_from_safety == "on";
      if (opt->seed >= 0) scenario.seed = static_cast<unsigned>(opt->seed);
      scenario.Validate();
      const Thresholds thresholds = opt->thresholds.empty() ? Thresholds{} : LoadThresholds(opt->thresholds);
      const std::vector<std::string> fail_on = opt->fail_on.empty() ? std::vector<std::string>{} : FailOnGroups(opt->fail_on);

      const std::string out = !opt->out.empty()
                                  ? opt->out
                                  : fmt::format("results/{}_biasing_{}", scenario.name,
                                                scenario.controller.biasing.enabled ? "on" : "off");
      fs::path target = fs::absolute(out).lexically_normal();
      if (target.filename().empty()) target = target.parent_path();
      CheckOutputTarget(out, OutputKind::kRun, opt->overwrite, "--out");
      CreateDirectories(target.parent_path().string(), "parent directory of --out");
      TempDir tmp{MakeSiblingTempDir(target.string())};

      if (!opt->gui && (opt->gui_delay > 0.0 || !opt->gui_screenshots.empty())) {
        throw InputError("--gui-delay, --gui-screenshot: need --gui");
      }
      ClosedLoopOptions options;
      options.record_problems_dir = opt->record_problems;
      SumoWorldSettings world;
      world.gui.enabled = opt->gui;
      world.gui.delay = opt->gui_delay;
      std::vector<double> shots = opt->gui_screenshots;
      std::sort(shots.begin(), shots.end());
      for (const double t : shots) world.gui.screenshots.push_back({t, (tmp.path / GuiScreenshotName(t)).string()});
      ClosedLoopResult result;
      try {
        result = RunInSumo(scenario, options, world);
      } catch (...) {
        if (!opt->record_problems.empty() && fs::is_directory(opt->record_problems)) {
          std::ofstream(fs::path(opt->record_problems) / "INCOMPLETE") << "the run failed; this sequence is partial\n";
        }
        throw;
      }

      RunSummary summary{scenario.name, scenario.controller.biasing.enabled, scenario.seed, {}, result.solver,
                         ComputeMetrics(result.record), {}};
      if (scenario.ego.random_route.length > 0.0) summary.generated_route = result.route;
      summary.checks = EvaluateChecks(summary.metrics, thresholds.checks);
      const RunMetrics& metrics = summary.metrics;
      WriteFileAtomic((tmp.path / "scenario.yaml").string(), ScenarioToYaml(scenario));
      WriteRunSvg((tmp.path / "figure.svg").string(), result.record, metrics);
      WriteProfileSvg((tmp.path / "profile.svg").string(), {ComputeRunProfile(result.record, metrics)},
                      fmt::format("{} — lateral profile, biasing {}", scenario.name,
                                  scenario.controller.biasing.enabled ? "on" : "off"));
      WriteRunOutputs(tmp.path.string(), result.record, summary, !opt->no_trajectories);

      for (const GuiScreenshot& shot : world.gui.screenshots) {
        if (!fs::exists(shot.path)) {
          std::cerr << fmt::format("warning: no screenshot at {} s: the run ended at {:.2f} s\n", shot.time,
                                   metrics.steps * options.step_length);
        }
      }
      std::vector<std::string> written;
      for (const auto& e : fs::directory_iterator(tmp.path)) written.push_back(e.path().filename().string());
      MarkOutput(tmp.path.string(), OutputKind::kRun, written);
      PlaceOutput(tmp, target);

      std::cout << fmt::format(
          "{}: biasing {}, seed {}, {} steps ({}), solver {} ({} fallbacks); collisions {}, "
          "min clearance {:.3f} m, max tube violation {:.3f} m -> {}\n",
          scenario.name, scenario.controller.biasing.enabled ? "on" : "off", scenario.seed, metrics.steps,
          result.end_reason, result.solver, result.solver_failures, metrics.collisions, metrics.min_clearance,
          metrics.max_tube_violation, target.string());
      if (opt->profile) PrintProfile(result.timing, std::cout);
      int status = 0;
      for (const Check& c : summary.checks) {
        const CheckDefinition& d = FindCheck(c.name);
        if (c.ok || std::find(fail_on.begin(), fail_on.end(), d.group) == fail_on.end()) continue;
        std::cerr << fmt::format("check failed: {} ({}) {:.3f} {} {:.3f}{}\n", c.name, d.group, c.value,
                                 d.bound == CheckBound::kMax ? ">" : "<", c.limit,
                                 std::string(d.unit).empty() ? "" : std::string(" ") + d.unit);
        status = 1;
      }
      return status;
    };
  });
}

}  // namespace clearance::cli
