#pragma once
// The dynamic single-track car (`plant.model: dynamic_bicycle`): a rigid body in the plane
// with linear tyres, its steering from the actuator (actuator_dynamics.h) and its speed from
// the longitudinal dynamics or the planner's command. States at the centre of gravity
// (Rajamani, Vehicle Dynamics and Control, 2nd ed. 2012, §2.3):
//
//   Ẋ = v_x cos ψ − v_y sin ψ      Ẏ = v_x sin ψ + v_y cos ψ      ψ̇ = r
//   v̇_y = (F_yf cos δ + F_yr) / m − v_x r
//   ṙ   = (l_f F_yf cos δ − l_r F_yr) / I_z
//   F_yf = C_f (δ − atan2(v_y + l_f r, v_x)),   F_yr = −C_r atan2(v_y − l_r r, v_x)
//
// with δ = atan(κ_s b) the front-wheel angle of the actuator's steering curvature κ_s and
// v_x the speed. Below blend_speed_high the derivatives of v_y and r are blended with those of
// the kinematic bicycle (v_y = l_r r, r = v_x κ_s), fully kinematic below blend_speed_low, as
// Kabzan et al. do (IEEE RA-L 4(4), 2019, "Learning-based model predictive control for
// autonomous racing", §III): the tyre model is singular at standstill. The kinematic part also
// pulls v_y and r to their kinematic values (time constant 0.05 s), so a car that slows down
// comes to rest without residual yaw.
//
// Reported (plant.h): the rear axle (X − l_r cos ψ, Y − l_r sin ψ), θ = ψ, and the curvature
// the car drives, κ = r / v_x (blended with κ_s at low speed), so that v κ is the yaw rate.
// Parameters: a Renault Zoe-class car, sources in docs/scenario_format.md ("plant").

#include <optional>
#include <string>

#include <Eigen/Core>

#include "actuator_dynamics.h"
#include "longitudinal_dynamics.h"
#include "plant.h"
#include "validation.h"

namespace clearance::sim {

struct DynamicBicycleParams {
  double mass = 1550.0;                        ///< [kg]
  double yaw_inertia = 2530.0;                 ///< I_z [kg·m²]
  double cg_to_front_axle = 1.087;             ///< l_f [m]; l_r = wheelbase − l_f
  double cornering_stiffness_front = 70000.0;  ///< C_f, per axle [N/rad]
  double cornering_stiffness_rear = 75000.0;   ///< C_r, per axle [N/rad]
  double blend_speed_low = 3.0;                ///< fully kinematic below [m/s]
  double blend_speed_high = 5.0;               ///< fully dynamic above [m/s]
  /// InputError naming `where`.field; l_f must lie strictly inside the wheelbase.
  void Validate(const std::string& where, double wheelbase) const;
};

inline constexpr DoubleField<DynamicBicycleParams> kDynamicBicycleFields[] = {
    {"mass", &DynamicBicycleParams::mass},
    {"yaw_inertia", &DynamicBicycleParams::yaw_inertia},
    {"cg_to_front_axle", &DynamicBicycleParams::cg_to_front_axle},
    {"cornering_stiffness_front", &DynamicBicycleParams::cornering_stiffness_front},
    {"cornering_stiffness_rear", &DynamicBicycleParams::cornering_stiffness_rear},
    {"blend_speed_low", &DynamicBicycleParams::blend_speed_low},
    {"blend_speed_high", &DynamicBicycleParams::blend_speed_high},
};

/// The understeer gradient K = m (l_r / C_f − l_f / C_r) / L [rad/(m/s²)] of the linear model:
/// at steady state δ = L κ + K v² κ (Rajamani 2012, §3.3). What `plant.actuator.
/// understeer_gradient` should be set to for the car to drive the commanded curvature.
double UndersteerGradient(const DynamicBicycleParams& p, double wheelbase);

class DynamicBicyclePlant final : public Plant {
 public:
  DynamicBicyclePlant(const DynamicBicycleParams& params, const ActuatorConfig& actuator,
                      const LongitudinalConfig& longitudinal, double controller_tau, double wheelbase,
                      double substep, const State& x0, double speed);

  void Step(double u, const SpeedCommand& speed, double duration) override;
  const State& state() const override { return x_; }
  double speed() const override { return vx_; }

  /// Lateral velocity at the centre of gravity [m/s] and yaw rate [rad/s] (tests).
  double lateral_velocity() const { return z_(3); }
  double yaw_rate() const { return z_(4); }

  using Vector6 = Eigen::Matrix<double, 6, 1>;  // X, Y, ψ, v_y, r, κ_s

 private:
  Vector6 Derivative(const Vector6& z, double t, double vx, double ax) const;
  double Blend(double vx) const;
  void UpdateReported();

  DynamicBicycleParams p_;
  double wheelbase_, lf_, lr_;
  double substep_;
  ActuatorDynamics actuator_;
  std::optional<LongitudinalDynamics> longitudinal_;
  Vector6 z_;
  double vx_;
  double t_ = 0.0;
  State x_;
};

}  // namespace clearance::sim
