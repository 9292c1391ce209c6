#pragma once
// The car's steering actuator (scenario key `plant.actuator`), between the controller's command
// and the curvature the car drives:
//
//   κ_cmd(t)     = ∫ u            the command the controller has sent (κ_des of the MPC)
//   κ_target(t)  = clamp(tan(atan(κ_c b) + K v² κ_c + δ_off) / b, ±max_kappa),  κ_c = κ_cmd(t − d)
//   κ̇           = clamp((κ_target − κ) / τ, ±max_kappa_rate)
//
// with dead time d = steer_delay, its own lag τ, an offset δ_off of the front-wheel angle, and
// curvature and rate limits (b the wheelbase, v the car's speed). K = understeer_gradient is the
// vehicle interface's understeer feedforward: the wheel angle of a commanded path curvature
// gets K·(lateral acceleration) added, so that a car with understeer gradient K drives the
// commanded curvature at steady state (as Apollo's lateral controller adds k_v v² κ to its
// steering feedforward). With every field at its default it is the MPC's own model:
// κ̇ = (κ_des − κ) / τ_MPC.

#include <deque>
#include <string>

#include "validation.h"

namespace clearance::sim {

struct ActuatorConfig {
  double steer_delay = 0.0;     ///< dead time from command to steering [s]
  double tau = 0.0;             ///< curvature lag [s]; 0 = the controller's vehicle.tau
  double max_kappa_rate = 0.0;  ///< |κ̇| limit [1/(m·s)]; 0 = none
  double max_kappa = 0.0;       ///< |κ| limit [1/m]; 0 = none
  double steer_offset = 0.0;    ///< offset of the front-wheel angle [rad], + left
  double understeer_gradient = 0.0;  ///< understeer feedforward K [rad/(m/s²)]; 0 = none
  void Validate(const std::string& where) const;
  /// Every field at its default: the MPC's own actuator.
  bool IsIdeal() const;
};

inline constexpr DoubleField<ActuatorConfig> kActuatorFields[] = {
    {"steer_delay", &ActuatorConfig::steer_delay},
    {"tau", &ActuatorConfig::tau},
    {"max_kappa_rate", &ActuatorConfig::max_kappa_rate},
    {"max_kappa", &ActuatorConfig::max_kappa},
    {"steer_offset", &ActuatorConfig::steer_offset},
    {"understeer_gradient", &ActuatorConfig::understeer_gradient},
};

/// Longest steering delay a scenario may ask for [s].
constexpr double kMaxSteerDelay = 1.0;

class ActuatorDynamics {
 public:
  /// `controller_tau` replaces tau = 0; `wheelbase` [m] converts the angle offset; the
  /// command starts at `kappa_des0`.
  ActuatorDynamics(const ActuatorConfig& config, double controller_tau, double wheelbase, double kappa_des0);

  /// The controller sends `u` at time `t` (not before the previous command): κ_cmd ramps at u
  /// from then on.
  void Command(double t, double u);
  /// κ_cmd(t), the command as sent (undelayed), for t at or after the first command.
  double CommandedKappaDes(double t) const;
  /// κ̇ at time t for the current curvature κ and speed v [m/s].
  double KappaRate(double t, double kappa, double v) const;

 private:
  struct Segment {
    double t0;      ///< when this input was sent
    double kappa0;  ///< κ_cmd(t0)
    double u;
  };
  double CommandAt(double t) const;  // κ_cmd(t), t may precede the history (then the start value)

  ActuatorConfig config_;
  double tau_;
  double wheelbase_;
  double kappa_des0_;
  std::deque<Segment> history_;  // oldest first; only what the delay still needs
};

}  // namespace clearance::sim
