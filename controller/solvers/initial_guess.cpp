#include "initial_guess.h"

#include <algorithm>

namespace clearance {

Eigen::VectorXd FeedbackInitialGuess(const MpcProblem& problem) {
  constexpr double kOmega = 0.8, kZeta = 0.9, kInputTime = 0.3;
  const int N = problem.N();
  const VehicleLimits& lim = problem.vehicle;
  Eigen::VectorXd u(N);
  State x = problem.x0;
  for (int k = 0; k < N; ++k) {
    const Stage& st = problem.stages[k];
    const TrackingError e = ComputeTrackingError(x, st.ref);
    const double v = std::max(st.v, 1.0);
    const double kappa_cmd = std::clamp(
        st.ref.kappa - (kOmega * kOmega * e.lateral + 2.0 * kZeta * kOmega * v * e.heading) / (v * v),
        0.9 * lim.kappa_min, 0.9 * lim.kappa_max);
    u(k) = std::clamp((kappa_cmd - x(kKappaDes)) / kInputTime, lim.u_min, lim.u_max);
    x = Rk4Step(x, u(k), st.v, lim.tau, problem.horizon.Ts);
  }
  return u;
}

}  // namespace clearance
