#pragma once
// NLopt backend: dense SLSQP on the condensed problem.
//
// Variables: u (N), tube slack ε (N+1) and the safety variables s_k only at stages where an
// object is selected (elsewhere s_k = s_target exactly, at zero cost). The states are eliminated
// by single shooting (CondensedProblem), so the only nonlinear constraints are the tube and the
// safety constraints; the curvature bounds are linear in u. All gradients are analytic.
// See docs/solvers.md for the measurements behind this choice.

#include "solver.h"

namespace clearance {

class NloptSolver final : public Solver {
 public:
  /// `eliminate_single_sided_safety`: see DenseNlp; on by default (measured faster, same optimum).
  explicit NloptSolver(const SolverOptions& options = {}, bool eliminate_single_sided_safety = true);
  std::string Name() const override { return "nlopt-slsqp"; }

 protected:
  BackendResult DoSolve(const MpcProblem& problem, const DecisionVariables& initial) override;

 private:
  SolverOptions options_;
  bool eliminate_single_sided_safety_;
};

}  // namespace clearance
