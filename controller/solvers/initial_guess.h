#pragma once
// Cold-start input sequence for a solve without a warm start: the horizon is simulated under
// a simple tracking feedback, so the first iterate is near the reference instead of u = 0
// (which, on a curved reference, starts the solver metres away from the optimum).

#include "../mpc_problem.h"

namespace clearance {

/// κ_cmd = κ̄ − (ω² e + 2ζω v Δθ) / v², clipped to the curvature bounds, followed by
/// u = (κ_cmd − κ_des) / T clipped to the input bounds (ω = 0.8 rad/s, ζ = 0.9, T = 0.3 s).
Eigen::VectorXd FeedbackInitialGuess(const MpcProblem& problem);

}  // namespace clearance
