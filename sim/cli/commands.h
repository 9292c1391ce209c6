#pragma once
// Subcommands of the `clearance` program. Each Add*Command registers itself on the app and
// sets `*run` to the function that executes it; the function returns the exit status
// (0 ok, 1 run-time failure or I/O error, 2 bad input).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace clearance::cli {

using Runner = std::function<int()>;

void AddSolveCommand(CLI::App& app, Runner* run);
void AddRunCommand(CLI::App& app, Runner* run);
void AddSuiteCommand(CLI::App& app, Runner* run);
void AddReportCommand(CLI::App& app, Runner* run);
void AddBenchCommand(CLI::App& app, Runner* run);
void AddCompareCommand(CLI::App& app, Runner* run);
void AddReplayCommand(CLI::App& app, Runner* run);
void AddIdentifyCommand(CLI::App& app, Runner* run);

/// "gui_6.00s.png": the file a sumo-gui screenshot at simulated time t [s] is written to.
std::string GuiScreenshotName(double t);

}  // namespace clearance::cli
