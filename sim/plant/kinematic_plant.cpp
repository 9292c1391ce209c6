#include "kinematic_plant.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace clearance::sim {
namespace {

using Pose = Eigen::Vector4d;  // x, y, θ, κ

}  // namespace

KinematicPlant::KinematicPlant(const ActuatorConfig& actuator, const LongitudinalConfig& longitudinal,
                               double controller_tau, double wheelbase, double substep, const State& x0,
                               double speed)
    : ideal_(actuator.IsIdeal() && !longitudinal.enabled),
      controller_tau_(controller_tau),
      substep_(substep),
      actuator_(actuator, controller_tau, wheelbase, x0(kKappaDes)),
      x_(x0),
      v_(speed) {
  if (longitudinal.enabled) longitudinal_.emplace(longitudinal, speed);
}

void KinematicPlant::Step(double u, const SpeedCommand& speed, double duration) {
  if (ideal_) {
    x_ = IntegratePlant(x_, u, speed.to, controller_tau_, duration);
    v_ = speed.to;
    t_ += duration;
    return;
  }
  actuator_.Command(t_, u);
  if (longitudinal_) {
    longitudinal_->SetCommand(speed.from, speed.to, duration);
  } else {
    v_ = speed.to;
  }
  const int n = std::max(1, static_cast<int>(std::lround(duration / substep_)));
  const double h = duration / n;
  Pose p(x_(kX), x_(kY), x_(kTheta), x_(kKappa));
  for (int i = 0; i < n; ++i) {
    const double t0 = t_ + i * h;
    const double v0 = v_;
    if (longitudinal_) {
      longitudinal_->Step(h);
      v_ = longitudinal_->speed();
    }
    const double v1 = v_;
    // Speed linear over the sub-step (exact for the longitudinal model's piecewise-linear a).
    auto f = [&](const Pose& q, double s) {
      const double v = v0 + (v1 - v0) * (s / h);
      return Pose(v * std::cos(q(2)), v * std::sin(q(2)), v * q(3), actuator_.KappaRate(t0 + s, q(3), v));
    };
    const Pose k1 = f(p, 0.0);
    const Pose k2 = f(p + 0.5 * h * k1, 0.5 * h);
    const Pose k3 = f(p + 0.5 * h * k2, 0.5 * h);
    const Pose k4 = f(p + h * k3, h);
    p += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  t_ += duration;
  x_ << p(0), p(1), p(2), p(3), actuator_.CommandedKappaDes(t_);
}

}  // namespace clearance::sim
