// The dynamic single-track plant (sim/plant/dynamic_bicycle.h): steady cornering as linear
// tyre theory says (understeer), kinematic at low speed, well posed at standstill.

#include <cmath>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "dynamic_bicycle.h"
#include "curvature_step.h"
#include "kinematic_plant.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

constexpr double kTs = 0.05, kTau = 0.25, kWheelbase = 2.588;

DynamicBicyclePlant Make(double speed, double kappa) {
  State x0 = State::Zero();
  x0(kKappa) = x0(kKappaDes) = kappa;
  return DynamicBicyclePlant(DynamicBicycleParams{}, ActuatorConfig{}, LongitudinalConfig{}, kTau, kWheelbase, 0.001,
                             x0, speed);
}

}  // namespace

TEST_CASE("dynamic bicycle: steady cornering at 13.9 m/s has the linear-tyre understeer") {
  const DynamicBicycleParams p;
  const double v = 13.9, kappa_s = 0.02;  // steering for a 50 m radius
  DynamicBicyclePlant car = Make(v, kappa_s);
  for (int k = 0; k < 100; ++k) car.Step(0.0, SpeedCommand{v, v}, kTs);  // 5 s: the transient is over
  // r = v δ / (L + K v²), K = m (l_r / C_f − l_f / C_r) / L (Rajamani 2012, eq. 3.xx).
  const double K = UndersteerGradient(p, kWheelbase);
  REQUIRE(K > 0.0);  // an understeering car
  const double delta = std::atan(kappa_s * kWheelbase);
  const double r_expected = v * delta / (kWheelbase + K * v * v);
  CHECK(car.yaw_rate() == Approx(r_expected).epsilon(0.01));  // small-angle theory vs atan2 model
  CHECK(car.yaw_rate() < v * kappa_s);                        // less than the kinematic car
  // The reported curvature is the driven one: v κ = r.
  CHECK(car.speed() * car.state()(kKappa) == Approx(car.yaw_rate()).epsilon(1e-9));
}

TEST_CASE("dynamic bicycle: below the blend speed it drives like the kinematic car") {
  const double v = 2.0, kappa = 0.05;
  DynamicBicyclePlant dyn = Make(v, kappa);
  ActuatorConfig a;
  a.tau = kTau;
  State x0 = State::Zero();
  x0(kKappa) = x0(kKappaDes) = kappa;
  KinematicPlant kin(a, {}, kTau, kWheelbase, 0.001, x0, v);
  for (int k = 0; k < 100; ++k) {
    const double u = 0.05 * std::sin(0.2 * k);
    dyn.Step(u, SpeedCommand{v, v}, kTs);
    kin.Step(u, SpeedCommand{v, v}, kTs);
  }
  CHECK(dyn.yaw_rate() == Approx(v * dyn.state()(kKappa)).epsilon(1e-6));
  CHECK((dyn.state() - kin.state()).head<4>().norm() < 1e-3);
}

TEST_CASE("dynamic bicycle: through the blend and down to standstill it stays finite and stops turning") {
  DynamicBicyclePlant car = Make(8.0, 0.03);
  double v = 8.0;
  for (int k = 0; k < 200; ++k) {
    v = std::max(0.0, v - 2.0 * kTs);
    car.Step(0.0, SpeedCommand{v, v}, kTs);
    REQUIRE(car.state().allFinite());
  }
  CHECK(car.speed() == 0.0);
  CHECK(std::abs(car.yaw_rate()) < 1e-6);
  CHECK(std::abs(car.lateral_velocity()) < 1e-6);
  const State at_rest = car.state();
  for (int k = 0; k < 20; ++k) car.Step(0.0, SpeedCommand{0.0, 0.0}, kTs);
  CHECK((car.state().head<3>() - at_rest.head<3>()).norm() < 1e-9);
}

TEST_CASE("curvature step response: the first-order lag's τ, and the dynamic car's lag, gain and feedforward") {
  // The kinematic car with a first-order actuator: gain 1, both delay measures τ.
  PlantConfig kinematic;
  kinematic.actuator.tau = kTau;
  const CurvatureStepResponse lag = MeasureCurvatureStep(kinematic, kTau, 8.0);
  CHECK(lag.gain == Approx(1.0).epsilon(1e-6));
  CHECK(lag.mean_delay == Approx(kTau).margin(0.002));
  CHECK(lag.rise_63 == Approx(kTau).margin(0.002));

  // The dynamic car: the yaw dynamics add to the actuator's lag the mean delay −G'(0)/G(0) of
  // G(s) = r(s)/δ(s) of the linear single-track model (Rajamani 2012, eq. 2.31), and it drives
  // 1/(1 + K v²/L) of the commanded curvature unless the actuator adds the understeer feedforward.
  const DynamicBicycleParams p;
  const double K = UndersteerGradient(p, kWheelbase);
  CHECK(K == Approx(4.16e-3).epsilon(0.01));  // docs/scenario_format.md: 2.3 deg/g
  const double lf = p.cg_to_front_axle, lr = kWheelbase - lf;
  const double cf = p.cornering_stiffness_front, cr = p.cornering_stiffness_rear;
  for (const double v : {8.0, 13.9}) {
    CAPTURE(v);
    Eigen::Matrix2d A;
    A << -(cf + cr) / (p.mass * v), -v - (cf * lf - cr * lr) / (p.mass * v),
        -(lf * cf - lr * cr) / (p.yaw_inertia * v), -(lf * lf * cf + lr * lr * cr) / (p.yaw_inertia * v);
    const Eigen::Vector2d x1 = A.inverse() * Eigen::Vector2d(cf / p.mass, lf * cf / p.yaw_inertia);
    const Eigen::Vector2d x2 = A.inverse() * x1;
    const double yaw_delay = -x2(1) / x1(1);
    for (const bool feedforward : {false, true}) {
      CAPTURE(feedforward);
      PlantConfig car;
      car.model = PlantModel::kDynamicBicycle;
      car.actuator.tau = kTau;
      if (feedforward) car.actuator.understeer_gradient = K;
      const CurvatureStepResponse r = MeasureCurvatureStep(car, kTau, v);
      CHECK(r.gain == Approx(feedforward ? 1.0 : 1.0 / (1.0 + K * v * v / kWheelbase)).epsilon(0.005));
      CHECK(r.mean_delay == Approx(kTau + yaw_delay).margin(0.002));
      CHECK(r.rise_63 > r.mean_delay);
      CHECK(r.rise_63 < r.mean_delay + 0.03);
    }
  }
}

TEST_CASE("matching the controller to the car: feedforward, the actuator's lag pinned, the rise time without dead time") {
  // A first-order actuator slower than the MPC believes: its τ becomes the MPC's.
  PlantConfig slow;
  slow.actuator.tau = 0.4;
  const ControllerMatch lag = MatchController(slow, kTau, 8.0);
  CHECK(lag.understeer_gradient == 0.0);
  CHECK(lag.actuator_tau == 0.4);
  CHECK(lag.controller_tau == Approx(0.4).margin(0.002));
  CHECK(lag.delay_compensation == 0.0);

  // The dynamic car with 0.1 s of dead time and the actuator's lag left to default (the MPC's).
  PlantConfig car;
  car.model = PlantModel::kDynamicBicycle;
  car.actuator.steer_delay = 0.1;
  const ControllerMatch m = MatchController(car, kTau, 8.0);
  CHECK(m.understeer_gradient == UndersteerGradient(car.dynamic_bicycle, car.wheelbase));
  CHECK(m.actuator_tau == kTau);  // pinned: changing the MPC's τ must not change the car
  CHECK(m.delay_compensation == 0.1);
  PlantConfig matched = car;
  matched.actuator = ActuatorConfig{};
  matched.actuator.tau = kTau;
  matched.actuator.understeer_gradient = m.understeer_gradient;
  const CurvatureStepResponse r = MeasureCurvatureStep(matched, kTau, 8.0);
  CHECK(r.gain == Approx(1.0).epsilon(0.005));
  CHECK(m.controller_tau == r.rise_63);
  CHECK(m.controller_tau == Approx(0.35).margin(0.01));  // docs/scenario_format.md's table
}
