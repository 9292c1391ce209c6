#pragma once
// Identifying a car's steering response for the MPC's model: drive the car straight at a
// constant speed, step the curvature command by a small amount and record the curvature the car
// reports. The MPC's model is a first-order lag of the command (controller/vehicle_model.h,
// `vehicle.tau`) with unit gain; a car that is not that model (an actuator with its own lag or
// dead time, the dynamic single-track body's yaw dynamics and understeer) is summarized by
//   gain        κ(∞) / command (1/(1 + K v²/L) for an understeering car without feedforward),
//   mean_delay  ∫ (1 − κ(t)/κ(∞)) dt, the first moment (for a first-order lag: its τ),
//   rise_63     the time κ first reaches 63.2 % of κ(∞) (for a first-order lag: its τ too).
// rise_63 is the textbook time constant of a first-order fit; docs/scenario_format.md ("Matching
// the controller to the car") shows what it gives for the dynamic bicycle.

#include "plant_config.h"

namespace clearance::sim {

struct CurvatureStepResponse {
  double gain = 0.0;
  double mean_delay = 0.0;  ///< [s]
  double rise_63 = 0.0;     ///< [s]
};

/// The response of the car of `config` (with `controller_tau` as the MPC's lag, see MakePlant)
/// at speed `v` [m/s] to a command step of `kappa` [1/m], ramped in over 1 ms and recorded for
/// `duration` [s] at 1 ms.
CurvatureStepResponse MeasureCurvatureStep(const PlantConfig& config, double controller_tau, double v,
                                           double kappa = 0.005, double duration = 6.0);

/// The settings that match the controller to the car of `config` at speed v
/// (docs/scenario_format.md, "Matching the controller to the car"): the steering's understeer
/// feedforward (the dynamic bicycle's gradient; the configured one for the kinematic car), the
/// actuator's own lag pinned (it defaults to the MPC's), the MPC's lag set to the 63 % rise
/// time of the car so set up, without its dead time, and the dead time as the delay
/// compensation.
struct ControllerMatch {
  double understeer_gradient = 0.0;  ///< plant.actuator.understeer_gradient [rad/(m/s²)]
  double actuator_tau = 0.0;         ///< plant.actuator.tau [s]
  double controller_tau = 0.0;       ///< controller.vehicle.tau [s]
  double delay_compensation = 0.0;   ///< controller.delay_compensation [s]
};
ControllerMatch MatchController(const PlantConfig& config, double controller_tau, double v);

}  // namespace clearance::sim
