// `clearance replay RUN_DIR [--out DIR] [--gui] [--gui-delay S] [--gui-screenshot T ...]`
// Replays a recorded run — no controller, no simulation of the agents: what trajectories.csv
// holds. Without --gui it writes DIR/replay.html (default DIR: RUN_DIR), a page any browser
// plays (sim/figures/replay_page.h); with --gui it steps sumo-gui through the frames, every
// agent's footprint drawn at its recorded pose (sim/world/sumo_replay.h), and --gui-screenshot T
// writes the view at recorded time T as DIR/gui_<T>s.png. The map comes from RUN_DIR/scenario.yaml.
// Exit status 2 for a directory that is no run directory or a malformed file.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "commands.h"
#include "errors.h"
#include "files.h"
#include "replay_page.h"
#include "run_summary.h"
#include "scenario_yaml.h"
#include "sumo_replay.h"
#include "trajectories.h"

namespace clearance::cli {
namespace {

namespace fs = std::filesystem;
using namespace clearance::sim;

GuiColour ColourOf(const std::string& object_class) {
  return object_class == "ego" ? kGuiEgoColour : GuiClassColour(ObjectClassFromString(object_class));
}

}  // namespace

void AddReplayCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string run_dir;
    std::string out;
    bool gui = false;
    double gui_delay = 0.0;
    std::vector<double> gui_screenshots;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("replay", "Replay a recorded run: in a browser (replay.html) or in sumo-gui");
  cmd->add_option("run_dir", opt->run_dir, "A run directory (clearance run --out, or a suite's runs/<name>/<variant>)")
      ->required();
  cmd->add_option("--out", opt->out, "Where replay.html or the screenshots go (default: the run directory)");
  cmd->add_flag("--gui", opt->gui, "Replay in sumo-gui (needs an X display)");
  cmd->add_option("--gui-delay", opt->gui_delay, "With --gui: pause this long after every frame [s]")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--gui-screenshot", opt->gui_screenshots,
                  "With --gui: save the view at recorded time T [s] as DIR/gui_<T>s.png (repeatable)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->callback([run, opt] {
    *run = [opt] {
      if (!opt->gui && (opt->gui_delay > 0.0 || !opt->gui_screenshots.empty())) {
        throw InputError("--gui-delay, --gui-screenshot: need --gui");
      }
      const fs::path dir(opt->run_dir);
      if (!fs::is_directory(dir)) throw InputError(fmt::format("{}: not a directory", opt->run_dir));
      const fs::path trajectories = dir / "trajectories.csv";
      if (!fs::exists(trajectories)) {
        throw InputError(fmt::format("{}: no trajectories.csv: not a run directory, or written by a clearance "
                                     "that did not record trajectories, or run with --no-trajectories (run the scenario again)",
                                     opt->run_dir));
      }
      const Scenario scenario = LoadScenarioFile((dir / "scenario.yaml").string());
      const std::vector<TrajectoryFrame> frames = ReadTrajectoriesCsv(trajectories.string());
      const std::string map_file = (dir / "scenario.yaml").string() + ": map";
      const fs::path out = opt->out.empty() ? dir : fs::path(opt->out);
      CreateDirectories(out.string(), "--out directory");

      std::string title = scenario.name;
      if (fs::exists(dir / "summary.json")) {
        const RunSummary summary = LoadRunSummary((dir / "summary.json").string());
        title = fmt::format("{} — biasing {}, seed {}", summary.scenario, summary.biasing ? "on" : "off", summary.seed);
      }
      if (!opt->gui) {
        const RoadModel road = LoadSumoRoad(scenario.map, map_file);
        const fs::path page = out / "replay.html";
        WriteFileAtomic(page.string(), RenderReplayHtml(road, frames, title));
        std::cout << fmt::format("{}: {} frames, {:.2f} s -> {}\n", title, frames.size(), frames.back().t,
                                 page.string());
        return 0;
      }
      std::vector<ReplayFrame> replay;
      for (const TrajectoryFrame& f : frames) {
        ReplayFrame r;
        r.t = f.t;
        r.follow = Point(f.agents.front().box.x, f.agents.front().box.y);
        for (const TrajectorySample& a : f.agents) {
          const bool small = a.object_class == "pedestrian" || a.object_class == "cyclist";
          r.shapes.push_back({a.id, a.box, ColourOf(a.object_class), small});
        }
        replay.push_back(std::move(r));
      }
      SumoGuiSettings gui;
      gui.enabled = true;
      gui.delay = opt->gui_delay;
      std::vector<double> shots = opt->gui_screenshots;
      std::sort(shots.begin(), shots.end());
      for (const double t : shots) gui.screenshots.push_back({t, (out / GuiScreenshotName(t)).string()});
      const double step = frames.size() > 1 ? frames[1].t - frames[0].t : 0.05;
      ReplayInSumoGui(scenario.map, map_file, replay, step, gui);
      for (const GuiScreenshot& s : gui.screenshots) {
        if (!fs::exists(s.path)) std::cerr << fmt::format("warning: no screenshot at {} s (the run ended before)\n", s.time);
      }
      std::cout << fmt::format("{}: replayed {} frames, {:.2f} s in sumo-gui\n", title, frames.size(), frames.back().t);
      return 0;
    };
  });
}

}  // namespace clearance::cli
