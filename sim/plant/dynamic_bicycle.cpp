#include "dynamic_bicycle.h"

#include <algorithm>
#include <cmath>

namespace clearance::sim {
namespace {

constexpr double kRelaxTime = 0.05;  // [s] the kinematic part's pull toward kinematic v_y and r

}  // namespace

void DynamicBicycleParams::Validate(const std::string& where, double wheelbase) const {
  RequirePositive(mass, where + ".mass");
  RequirePositive(yaw_inertia, where + ".yaw_inertia");
  RequirePositive(cg_to_front_axle, where + ".cg_to_front_axle");
  if (!(cg_to_front_axle < wheelbase)) {
    FailField(where + ".cg_to_front_axle", fmt::format("must be < the wheelbase ({})", wheelbase), cg_to_front_axle);
  }
  RequirePositive(cornering_stiffness_front, where + ".cornering_stiffness_front");
  RequirePositive(cornering_stiffness_rear, where + ".cornering_stiffness_rear");
  RequirePositive(blend_speed_low, where + ".blend_speed_low");
  RequireFinite(blend_speed_high, where + ".blend_speed_high");
  if (!(blend_speed_high > blend_speed_low)) {
    FailField(where + ".blend_speed_high", fmt::format("must be > blend_speed_low ({})", blend_speed_low),
              blend_speed_high);
  }
}

double UndersteerGradient(const DynamicBicycleParams& p, double wheelbase) {
  const double lf = p.cg_to_front_axle, lr = wheelbase - lf;
  return p.mass * (lr / p.cornering_stiffness_front - lf / p.cornering_stiffness_rear) / wheelbase;
}

DynamicBicyclePlant::DynamicBicyclePlant(const DynamicBicycleParams& params, const ActuatorConfig& actuator,
                                         const LongitudinalConfig& longitudinal, double controller_tau,
                                         double wheelbase, double substep, const State& x0, double speed)
    : p_(params),
      wheelbase_(wheelbase),
      lf_(params.cg_to_front_axle),
      lr_(wheelbase - params.cg_to_front_axle),
      substep_(substep),
      actuator_(actuator, controller_tau, wheelbase, x0(kKappaDes)),
      vx_(speed),
      x_(x0) {
  if (longitudinal.enabled) longitudinal_.emplace(longitudinal, speed);
  const double c = std::cos(x0(kTheta)), s = std::sin(x0(kTheta));
  // Start on the kinematic solution of the given curvature: no slip, r = v κ.
  const double r = speed * x0(kKappa);
  z_ << x0(kX) + lr_ * c, x0(kY) + lr_ * s, x0(kTheta), lr_ * r, r, x0(kKappa);
  UpdateReported();
  x_(kKappaDes) = x0(kKappaDes);
}

double DynamicBicyclePlant::Blend(double vx) const {
  return std::clamp((vx - p_.blend_speed_low) / (p_.blend_speed_high - p_.blend_speed_low), 0.0, 1.0);
}

DynamicBicyclePlant::Vector6 DynamicBicyclePlant::Derivative(const Vector6& z, double t, double vx,
                                                             double ax) const {
  const double psi = z(2), vy = z(3), r = z(4), kappa_s = z(5);
  const double kappa_rate = actuator_.KappaRate(t, kappa_s, vx);
  const double lambda = Blend(vx);
  double vy_dot = 0.0, r_dot = 0.0;
  if (lambda > 0.0) {
    const double delta = std::atan(kappa_s * wheelbase_);
    const double fyf = p_.cornering_stiffness_front * (delta - std::atan2(vy + lf_ * r, vx));
    const double fyr = -p_.cornering_stiffness_rear * std::atan2(vy - lr_ * r, vx);
    vy_dot += lambda * ((fyf * std::cos(delta) + fyr) / p_.mass - vx * r);
    r_dot += lambda * ((lf_ * fyf * std::cos(delta) - lr_ * fyr) / p_.yaw_inertia);
  }
  if (lambda < 1.0) {
    const double r_kin = vx * kappa_s;
    const double r_kin_dot = ax * kappa_s + vx * kappa_rate;
    r_dot += (1.0 - lambda) * (r_kin_dot + (r_kin - r) / kRelaxTime);
    vy_dot += (1.0 - lambda) * (lr_ * r_kin_dot + (lr_ * r_kin - vy) / kRelaxTime);
  }
  Vector6 d;
  d << vx * std::cos(psi) - vy * std::sin(psi), vx * std::sin(psi) + vy * std::cos(psi), r, vy_dot, r_dot,
      kappa_rate;
  return d;
}

void DynamicBicyclePlant::Step(double u, const SpeedCommand& speed, double duration) {
  actuator_.Command(t_, u);
  if (longitudinal_) {
    longitudinal_->SetCommand(speed.from, speed.to, duration);
  } else {
    vx_ = speed.to;
  }
  const int n = std::max(1, static_cast<int>(std::lround(duration / substep_)));
  const double h = duration / n;
  for (int i = 0; i < n; ++i) {
    const double t0 = t_ + i * h;
    const double v0 = vx_;
    if (longitudinal_) {
      longitudinal_->Step(h);
      vx_ = longitudinal_->speed();
    }
    const double v1 = vx_;
    const double ax = (v1 - v0) / h;
    auto f = [&](const Vector6& q, double s) { return Derivative(q, t0 + s, v0 + ax * s, ax); };
    const Vector6 k1 = f(z_, 0.0);
    const Vector6 k2 = f(z_ + 0.5 * h * k1, 0.5 * h);
    const Vector6 k3 = f(z_ + 0.5 * h * k2, 0.5 * h);
    const Vector6 k4 = f(z_ + h * k3, h);
    z_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  t_ += duration;
  UpdateReported();
}

void DynamicBicyclePlant::UpdateReported() {
  const double psi = z_(2);
  const double lambda = Blend(vx_);
  const double kappa = lambda > 0.0 ? lambda * z_(4) / vx_ + (1.0 - lambda) * z_(5) : z_(5);
  x_ << z_(0) - lr_ * std::cos(psi), z_(1) - lr_ * std::sin(psi), psi, kappa, actuator_.CommandedKappaDes(t_);
}

}  // namespace clearance::sim
