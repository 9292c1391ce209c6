// `clearance identify SCENARIO [--speed V]`: the steering response of the scenario's car
// (its `plant:`) against the MPC's model, and the settings that match the controller to it
// (docs/scenario_format.md, "Matching the controller to the car"). Prints a short report on
// stdout; bad input: message on stderr, exit 2.

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "commands.h"
#include "curvature_step.h"
#include "scenario_yaml.h"

namespace clearance::cli {

void AddIdentifyCommand(CLI::App& app, Runner* run) {
  struct Options {
    std::string scenario;
    double speed = 0.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "identify", "Measure the scenario's car's steering response; print how to match the controller to it");
  cmd->add_option("scenario", opt->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--speed", opt->speed, "Speed of the measurement [m/s] (default: the scenario's target speed)")
      ->check(CLI::Range(0.1, 60.0));
  cmd->callback([run, opt] {
    *run = [opt] {
      using namespace clearance::sim;
      const Scenario s = LoadScenarioFile(opt->scenario);
      const double v = opt->speed > 0.0 ? opt->speed : s.planner.target_speed;
      const PlantConfig& car = s.plant;
      const double tau = s.controller.vehicle.tau;
      PlantConfig no_dead_time = car;  // the dead time is the delay compensation's business
      no_dead_time.actuator.steer_delay = 0.0;
      const CurvatureStepResponse r = MeasureCurvatureStep(no_dead_time, tau, v);
      const ControllerMatch m = MatchController(car, tau, v);
      std::cout << fmt::format("car of {} ({}) at {:.2f} m/s, a {} 1/m step of the curvature command:\n",
                               opt->scenario, ToString(car.model), v, 0.005);
      std::cout << fmt::format("  gain {:.3f}, mean delay {:.3f} s, 63 % rise time {:.3f} s", r.gain, r.mean_delay,
                               r.rise_63);
      if (m.delay_compensation > 0.0) {
        std::cout << fmt::format(", plus {:.3f} s steering dead time", m.delay_compensation);
      }
      std::cout << fmt::format("\n  the MPC's model: gain 1, vehicle.tau {:.3f} s\n", tau);
      if (s.plant.IsDefault()) {
        std::cout << "this is the MPC's own model (no `plant:`): nothing to match\n";
        return 0;
      }
      std::cout << "to match the controller to this car:\n";
      if (car.model == PlantModel::kDynamicBicycle) {
        std::cout << fmt::format("  plant.actuator.understeer_gradient: {:.5f}   (now {:g}; the car's understeer gradient)\n",
                                 m.understeer_gradient, car.actuator.understeer_gradient);
      } else if (std::abs(r.gain - 1.0) > 0.01) {
        std::cout << fmt::format("  the car drives {:.3f} of the command at steady state\n", r.gain);
      }
      std::cout << fmt::format("  plant.actuator.tau: {:.3f}   (pins the actuator's own lag)\n", m.actuator_tau);
      std::cout << fmt::format("  controller.vehicle.tau: {:.2f}   (the 63 % rise time)\n", m.controller_tau);
      if (m.delay_compensation > 0.0) {
        std::cout << fmt::format("  controller.delay_compensation: {:.3f}\n", m.delay_compensation);
      }
      return 0;
    };
  });
}

}  // namespace clearance::cli
