#include "vehicle_model.h"

#include <cmath>

namespace clearance {
namespace {

// ∂f/∂x of the continuous dynamics; ∂f/∂u is the constant unit vector e_5.
StateJacobian DynamicsJacobian(const State& x, double v, double tau) {
  StateJacobian F = StateJacobian::Zero();
  F(kX, kTheta) = -v * std::sin(x(kTheta));
  F(kY, kTheta) = v * std::cos(x(kTheta));
  F(kTheta, kKappa) = v;
  F(kKappa, kKappa) = -1.0 / tau;
  F(kKappa, kKappaDes) = 1.0 / tau;
  return F;
}

}  // namespace

State Dynamics(const State& x, double u, double v, double tau) {
  State dx;
  dx(kX) = v * std::cos(x(kTheta));
  dx(kY) = v * std::sin(x(kTheta));
  dx(kTheta) = v * x(kKappa);
  dx(kKappa) = (x(kKappaDes) - x(kKappa)) / tau;
  dx(kKappaDes) = u;
  return dx;
}

State Rk4Step(const State& x, double u, double v, double tau, double Ts) {
  const State k1 = Dynamics(x, u, v, tau);
  const State k2 = Dynamics(x + 0.5 * Ts * k1, u, v, tau);
  const State k3 = Dynamics(x + 0.5 * Ts * k2, u, v, tau);
  const State k4 = Dynamics(x + Ts * k3, u, v, tau);
  return x + Ts / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

State Rk4Step(const State& x, double u, double v, double tau, double Ts, StateJacobian* A,
              InputJacobian* B) {
  const InputJacobian fu = InputJacobian::Unit(kKappaDes);
  const StateJacobian I = StateJacobian::Identity();

  const State x1 = x;
  const State k1 = Dynamics(x1, u, v, tau);
  const StateJacobian F1 = DynamicsJacobian(x1, v, tau);
  const StateJacobian K1x = F1;
  const InputJacobian K1u = fu;

  const State x2 = x + 0.5 * Ts * k1;
  const State k2 = Dynamics(x2, u, v, tau);
  const StateJacobian F2 = DynamicsJacobian(x2, v, tau);
  const StateJacobian K2x = F2 * (I + 0.5 * Ts * K1x);
  const InputJacobian K2u = F2 * (0.5 * Ts * K1u) + fu;

  const State x3 = x + 0.5 * Ts * k2;
  const State k3 = Dynamics(x3, u, v, tau);
  const StateJacobian F3 = DynamicsJacobian(x3, v, tau);
  const StateJacobian K3x = F3 * (I + 0.5 * Ts * K2x);
  const InputJacobian K3u = F3 * (0.5 * Ts * K2u) + fu;

  const State x4 = x + Ts * k3;
  const State k4 = Dynamics(x4, u, v, tau);
  const StateJacobian F4 = DynamicsJacobian(x4, v, tau);
  const StateJacobian K4x = F4 * (I + Ts * K3x);
  const InputJacobian K4u = F4 * (Ts * K3u) + fu;

  if (A != nullptr) *A = I + Ts / 6.0 * (K1x + 2.0 * K2x + 2.0 * K3x + K4x);
  if (B != nullptr) *B = Ts / 6.0 * (K1u + 2.0 * K2u + 2.0 * K3u + K4u);
  return x + Ts / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

State IntegratePlant(const State& x, double u, double v, double tau, double duration,
                     int substeps) {
  State out = x;
  const double h = duration / substeps;
  for (int i = 0; i < substeps; ++i) out = Rk4Step(out, u, v, tau, h);
  return out;
}

double SteeringAngle(double kappa, double wheelbase) { return std::atan(kappa * wheelbase); }

}  // namespace clearance
