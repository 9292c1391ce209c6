#pragma once
// Receding-horizon loop around a Solver: warm-starts each solve from the previous plan shifted
// by one stage, applies the first input, and falls back safely when a solve fails.

#include <memory>
#include <optional>

#include "solvers/solver.h"

namespace clearance {

struct ControlOutput {
  double u = 0.0;         ///< input to apply now [1/(m·s)], always finite and within bounds
  bool fallback = false;  ///< true when u comes from the previous plan, not from this solve
  SolverResult result;    ///< this step's solve (its status says why a fallback happened)
};

class RecedingHorizonController {
 public:
  /// `feasibility_tolerance`: a solution violating a constraint by more is rejected.
  explicit RecedingHorizonController(std::unique_ptr<Solver> solver, double feasibility_tolerance = 1e-3);

  /// Solves `problem` (its x0 is the measured state). On failure, applies the previous plan's
  /// input for this time (the shifted plan), or u = 0 (hold κ_des) when there is none, and
  /// counts the failure. InputError for an invalid problem is passed on: that is a caller bug.
  ControlOutput Step(const MpcProblem& problem);

  /// Forgets the plan (e.g. after a teleport of the ego).
  void Reset();

  int failures() const { return failures_; }
  const Solver& solver() const { return *solver_; }

 private:
  std::unique_ptr<Solver> solver_;
  double feasibility_tolerance_;
  std::optional<DecisionVariables> plan_;  // last accepted solution
  int plan_age_ = 0;                       // control steps since plan_ was computed
  int failures_ = 0;
};

}  // namespace clearance
