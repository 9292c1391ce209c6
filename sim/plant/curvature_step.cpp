#include "curvature_step.h"

#include <vector>

#include "dynamic_bicycle.h"

namespace clearance::sim {

CurvatureStepResponse MeasureCurvatureStep(const PlantConfig& config, double controller_tau, double v, double kappa,
                                           double duration) {
  constexpr double kStep = 1e-3;  // [s]
  PlantConfig c = config;
  c.longitudinal.enabled = false;  // the speed stays v
  const std::unique_ptr<Plant> car = MakePlant(c, controller_tau, State::Zero(), v);
  car->Step(kappa / kStep, SpeedCommand{v, v}, kStep);  // the command ramps to kappa in one step
  std::vector<double> response;
  for (double t = 0.0; t < duration; t += kStep) {
    car->Step(0.0, SpeedCommand{v, v}, kStep);
    response.push_back(car->state()(kKappa));
  }
  CurvatureStepResponse r;
  const double final = response.back();
  r.gain = final / kappa;
  // Sample i is at t = (i + 2) kStep after the ramp's start, i.e. (i + 1.5) kStep after its
  // mean; before sample 0 the shortfall is ≈ 1.
  r.mean_delay = 1.5 * kStep;
  bool risen = false;
  for (size_t i = 0; i < response.size(); ++i) {
    const double fraction = response[i] / final;
    r.mean_delay += (1.0 - fraction) * kStep;
    if (!risen && fraction >= 0.632) {
      r.rise_63 = (static_cast<double>(i) + 1.5) * kStep;
      risen = true;
    }
  }
  return r;
}

ControllerMatch MatchController(const PlantConfig& config, double controller_tau, double v) {
  ControllerMatch m;
  m.understeer_gradient = config.model == PlantModel::kDynamicBicycle
                              ? UndersteerGradient(config.dynamic_bicycle, config.wheelbase)
                              : config.actuator.understeer_gradient;
  m.actuator_tau = config.actuator.tau > 0.0 ? config.actuator.tau : controller_tau;
  m.delay_compensation = config.actuator.steer_delay;
  PlantConfig matched = config;  // the car the matched controller drives, without the dead time
  matched.actuator.understeer_gradient = m.understeer_gradient;
  matched.actuator.tau = m.actuator_tau;
  matched.actuator.steer_delay = 0.0;
  m.controller_tau = MeasureCurvatureStep(matched, controller_tau, v).rise_63;
  return m;
}

}  // namespace clearance::sim
