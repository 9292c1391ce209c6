#pragma once
// Single-shooting ("condensed") view of the OCP for dense NLP backends: the states are
// eliminated through x_{k+1} = RK4(x_k, u_k), so everything is a function of u alone.
// Evaluate() rolls out the model and propagates the exact sensitivities
//   S_0 = 0,  S_{k+1} = A_k S_k + B_k e_kᵀ,   S_k = ∂x_k/∂u  (5 × N),
// from which the gradients of e_k, Δθ_k and Δκ_k with respect to u follow.

#include <vector>

#include <Eigen/Core>

#include "../mpc_problem.h"

namespace clearance {

class CondensedProblem {
 public:
  explicit CondensedProblem(const MpcProblem& problem);

  /// Rolls out u and its sensitivities; cheap to call again with the same u (cached).
  void Evaluate(const double* u);

  const MpcProblem& problem() const { return problem_; }
  const State& x(int k) const { return x_[k]; }
  const TrackingError& error(int k) const { return err_[k]; }
  /// ∂e_k/∂u, ∂Δθ_k/∂u, ∂κ_k/∂u as row vectors of length N (zero beyond column k−1).
  Eigen::Ref<const Eigen::RowVectorXd> lateral_gradient(int k) const { return de_.row(k); }
  Eigen::Ref<const Eigen::RowVectorXd> heading_gradient(int k) const { return dth_.row(k); }
  Eigen::Ref<const Eigen::RowVectorXd> curvature_gradient(int k) const { return dka_.row(k); }

  /// Tracking and input cost (everything in J but the slack and safety terms), and its gradient.
  double TrackingCost(double* gradient) const;

 private:
  const MpcProblem& problem_;
  int N_;
  std::vector<State> x_;
  std::vector<TrackingError> err_;
  Eigen::MatrixXd de_, dth_, dka_;  // (N+1) × N
  Eigen::VectorXd last_u_;
  bool valid_ = false;
};

}  // namespace clearance
