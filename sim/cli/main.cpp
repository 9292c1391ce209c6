#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "commands.h"
#include "errors.h"
#include "interrupt.h"
#ifdef CLEARANCE_WITH_SUMO
#include "sumo_session.h"
#endif

namespace {

int RunCommand(const clearance::cli::Runner& run) {
  try {
    return run();
  } catch (const clearance::Interrupted& e) {
    std::cerr << "error: " << e.what() << '\n';
    return e.exit_status();
  } catch (const clearance::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const clearance::IoError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  clearance::InstallInterruptHandlers();
  CLI::App app{"clearance: closed-loop lateral MPC with clearance biasing (Seccamonte et al.)"};
  app.require_subcommand(1);
  clearance::cli::Runner run;
  clearance::cli::AddSolveCommand(app, &run);
#ifdef CLEARANCE_WITH_SUMO
  clearance::cli::AddRunCommand(app, &run);
  clearance::cli::AddSuiteCommand(app, &run);
  clearance::cli::AddReplayCommand(app, &run);
  clearance::cli::AddIdentifyCommand(app, &run);
#endif
  clearance::cli::AddReportCommand(app, &run);
  clearance::cli::AddBenchCommand(app, &run);
  clearance::cli::AddCompareCommand(app, &run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  const int code = RunCommand(run);
#ifdef CLEARANCE_WITH_SUMO
  if (clearance::sim::SumoGuiLeftOpen()) {  // its files are written; see SumoGuiLeftOpen
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(code);
  }
#endif
  return code;
}
