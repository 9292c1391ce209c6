// Closed-loop benchmark: wall time per simulated second of each scenario, split into SUMO
// (stepping, ego placement, collision checks), perception + planning (perception, prediction,
// planner, object selection) and solving (the receding-horizon MPC step), with biasing off
// and on. Timing is measured here and reported, never asserted in tests.
//
//   closed_loop_bench [--solver NAME] [--scenarios DIR] [--car [--unmatched]] [--repeat K] [NAME ...]
//
// --repeat K runs the whole list K times, interleaved (scenario A, B, ..., then again), and
// prints each column's median over the K runs: on a shared VM single runs vary by ±15 % and
// more, and interleaving spreads a slow spell over every scenario rather than one.
//
// --car runs each scenario on the richer car of issue 10 instead of the MPC's own model: the
// dynamic single-track plant, longitudinal dynamics and the robustness suite's `noise_low`
// sensing (docs/scenario_format.md, plant and sensing); the `plant` column is the car's share
// (it is included in `sumo`, as before plants had their own column). --car also matches the
// controller to that car as docs/scenario_format.md tells users to (`clearance identify`:
// understeer feedforward, the MPC's lag = the car's rise time at the scenario's target speed);
// --unmatched leaves the controller as the scenario sets it, which on this car swings the ego
// out of its tube with biasing and makes the solver work harder.

#include <algorithm>
#include <array>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "curvature_step.h"
#include "errors.h"
#include "metrics.h"
#include "scenario_yaml.h"
#include "solvers/solve_time_stats.h"
#include "solvers/solver.h"
#include "suite_statistics.h"
#include "sumo_run.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

// One run's row: sumo, plant, perception+planning, solving, total [ms per simulated second],
// solve p99 [ms], set-up [s].
using Row = std::array<double, 7>;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Closed-loop benchmark: wall time per simulated second by part of the loop"};
  std::string solver = SolverNames().front();
  std::string dir = CLEARANCE_SOURCE_DIR "/scenarios";
  std::vector<std::string> names = {"two_pedestrians", "parked_cars", "cyclist", "crossing_pedestrian",
                                    "grid_traffic", "two_pedestrians_righthand"};
  app.add_option("--solver", solver, "MPC backend")->check(CLI::IsMember(SolverNames()))->capture_default_str();
  app.add_option("--scenarios", dir, "Directory of the scenario files")->capture_default_str();
  bool car = false, unmatched = false;
  app.add_flag("--car", car,
               "Dynamic bicycle, longitudinal dynamics and sensing noise instead of the MPC's own model, the "
               "controller matched to it");
  app.add_flag("--unmatched", unmatched, "With --car: leave the controller as the scenario sets it")->needs("--car");
  int repeat = 1;
  app.add_option("--repeat", repeat, "Runs of the whole list, interleaved; the median of each column is printed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("names", names, "Scenario names (file stems)");
  CLI11_PARSE(app, argc, argv);

  std::cout << fmt::format("solver: {}; car: {}; wall time [ms] per simulated second{}\n", solver,
                           !car ? "the scenario's"
                                : fmt::format("dynamic_bicycle + longitudinal + noise, controller {}",
                                              unmatched ? "unmatched" : "matched"),
                           repeat > 1 ? fmt::format(", median of {} interleaved runs", repeat) : "");
  std::cout << fmt::format("{:<28} {:>7} {:>6} {:>9} {:>7} {:>10} {:>9} {:>9} {:>9} {:>8}\n", "scenario", "biasing",
                           "sim_s", "sumo", "plant", "perc+plan", "solving", "total", "solve_p99", "setup_s");
  try {
    // rows[i][j]: run j of list entry i (scenario × biasing).
    std::vector<std::vector<Row>> rows(2 * names.size());
    std::vector<double> simulated(rows.size(), 0.0);
    for (int rep = 0; rep < repeat; ++rep) {
      for (size_t n = 0; n < names.size(); ++n) {
        for (bool biasing : {false, true}) {
          Scenario s = LoadScenarioFile(dir + "/" + names[n] + ".yaml");
          s.controller.solver = solver;
          s.controller.biasing.enabled = biasing;
          if (car) {
            s.plant.model = PlantModel::kDynamicBicycle;
            s.plant.longitudinal.enabled = true;
            s.sensing.position_noise = 0.02;
            s.sensing.heading_noise = 0.0035;
            s.sensing.curvature_noise = 0.0005;
            s.sensing.speed_noise = 0.05;
            s.sensing.agent_position_noise = 0.05;
            s.sensing.agent_velocity_noise = 0.1;
            if (!unmatched) {
              const ControllerMatch m = MatchController(s.plant, s.controller.vehicle.tau, s.planner.target_speed);
              s.plant.actuator.understeer_gradient = m.understeer_gradient;
              s.plant.actuator.tau = m.actuator_tau;
              s.controller.vehicle.tau = m.controller_tau;
              s.controller.delay_compensation = m.delay_compensation;
            }
          }
          const ClosedLoopResult r = RunInSumo(s);
          const ClosedLoopTiming& t = r.timing;
          const double per = t.simulated > 0 ? 1000.0 / t.simulated : 0.0;
          const SolveTimeStats solve = ComputeSolveTimeStats(SolveTimes(r.record));
          const size_t i = 2 * n + (biasing ? 1 : 0);
          simulated[i] = t.simulated;
          rows[i].push_back({(t.world + t.plant) * per,  // SUMO and the car
                             t.plant * per, t.perception_planning * per, t.solving * per,
                             (t.world + t.plant + t.perception_planning + t.solving) * per, solve.p99_ms, t.setup});
        }
      }
    }
    for (size_t i = 0; i < rows.size(); ++i) {
      Row m;
      for (size_t c = 0; c < m.size(); ++c) {
        std::vector<double> column;
        for (const Row& row : rows[i]) column.push_back(row[c]);
        std::sort(column.begin(), column.end());
        m[c] = Percentile(column, 0.5);
      }
      std::cout << fmt::format("{:<28} {:>7} {:>6.1f} {:>9.2f} {:>7.2f} {:>10.2f} {:>9.2f} {:>9.2f} {:>9.2f} {:>8.3f}\n",
                               names[i / 2], i % 2 ? "on" : "off", simulated[i], m[0], m[1], m[2], m[3], m[4], m[5],
                               m[6]);
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {  // e.g. the ego left the network
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
