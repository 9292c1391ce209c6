#include "actuator_dynamics.h"

#include <algorithm>
#include <cmath>

namespace clearance::sim {

void ActuatorConfig::Validate(const std::string& where) const {
  RequireInRange(steer_delay, 0.0, kMaxSteerDelay, where + ".steer_delay");
  RequireNonNegative(tau, where + ".tau");
  RequireNonNegative(max_kappa_rate, where + ".max_kappa_rate");
  RequireNonNegative(max_kappa, where + ".max_kappa");
  RequireInRange(steer_offset, -0.2, 0.2, where + ".steer_offset");
  RequireInRange(understeer_gradient, -0.05, 0.05, where + ".understeer_gradient");
}

bool ActuatorConfig::IsIdeal() const {
  const ActuatorConfig d;
  for (const auto& f : kActuatorFields) {
    if (this->*f.member != d.*f.member) return false;
  }
  return true;
}

ActuatorDynamics::ActuatorDynamics(const ActuatorConfig& config, double controller_tau, double wheelbase,
                                   double kappa_des0)
    : config_(config),
      tau_(config.tau > 0.0 ? config.tau : controller_tau),
      wheelbase_(wheelbase),
      kappa_des0_(kappa_des0) {}

void ActuatorDynamics::Command(double t, double u) {
  const double kappa0 = history_.empty() ? kappa_des0_ : CommandAt(t);
  history_.push_back({t, kappa0, u});
  // Segments whose whole span lies before t − delay are never looked up again; keep one
  // segment that starts at or before it.
  const double oldest_needed = t - config_.steer_delay;
  while (history_.size() > 1 && history_[1].t0 <= oldest_needed) history_.pop_front();
}

double ActuatorDynamics::CommandAt(double t) const {
  if (history_.empty() || t <= history_.front().t0) return history_.empty() ? kappa_des0_ : history_.front().kappa0;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->t0 <= t) return it->kappa0 + it->u * (t - it->t0);
  }
  return history_.front().kappa0;
}

double ActuatorDynamics::CommandedKappaDes(double t) const { return CommandAt(t); }

double ActuatorDynamics::KappaRate(double t, double kappa, double v) const {
  double target = CommandAt(t - config_.steer_delay);
  if (config_.steer_offset != 0.0 || config_.understeer_gradient != 0.0) {
    const double angle = std::atan(target * wheelbase_) + config_.understeer_gradient * v * v * target;
    target = std::tan(angle + config_.steer_offset) / wheelbase_;
  }
  if (config_.max_kappa > 0.0) target = std::clamp(target, -config_.max_kappa, config_.max_kappa);
  double rate = (target - kappa) / tau_;
  if (config_.max_kappa_rate > 0.0) rate = std::clamp(rate, -config_.max_kappa_rate, config_.max_kappa_rate);
  return rate;
}

}  // namespace clearance::sim
