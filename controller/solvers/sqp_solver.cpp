#include "sqp_solver.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "../comfort_rows.h"
#include "../stage_cost.h"

namespace clearance {
namespace {

constexpr int kU = kQpStateSize;  // stage-vector index of Δu
constexpr int kS = kU + 1;        // Δs
constexpr int kE = kU + 2;        // Δε
constexpr int kC = kU + 3;        // Δσ (comfort slack)
using StageRow = Eigen::Matrix<double, 1, kQpStageSize>;

bool HasSafetyVariable(const MpcProblem& p, int k) {
  return p.biasing.enabled && p.biasing.alpha > 0.0 && (p.stages[k].left || p.stages[k].right);
}

// Real-time iteration solves its one QP less exactly than converged SQP does, since that QP's
// step is all it takes. Measured on the recorded SUMO sequences (bench/problems, 720
// warm-started steps, each with and without the comfort rows; `clearance bench`):
// - tolerance (t and λ complementarity, primal residual): at the QP's general 1e-10 and cap 60
//   the RTI QP took 4.7 iterations per step and 60 on one (1.4 ms); at 1e-8 3.8, at 1e-6 3.65,
//   no step capped. 1e-5 ends RTI's repeated-call fixed point 2e-6 above the SQP cost.
// - dual tolerance (relative to max(1, ‖g‖∞)): the QP's general 1e-8 was what kept 266 of the
//   720 steps with the comfort rows at a second iteration. At 1e-4, biasing + comfort 2.06 ->
//   1.61 iterations per step, biasing 1.85 -> 1.37; noisy car (below) 5.67 -> 5.18. Beyond
//   1e-4 the primal tests decide (3e-4 and 1e-3: 1.48 both).
// - warm-start floor: the QP starts from the multiplier estimates of the iterate (the row
//   that binds takes its marginal cost) and from t = b, both floored (RiccatiQp::Solve).
//   Converged SQP floors its first QP at 1e-2 (kQpFirstFloor); RTI at 3e-5, next to the
//   estimated active set, unless that start's dual residual exceeds max(1, ‖g‖∞) (wrong
//   estimates: from so close to the boundary the QP would crawl), then at 1e-2 after all.
//   Biasing + comfort: 3.7 -> 2.3 QP iterations per step, about a fifth less mean solve time
//   (README). On the noisy car (closed_loop_bench --car, parked_cars, 1000 steps) 6.3 -> 5.7.
//   Without the residual test the 3e-5 floor gave 9.3 there (a fifth of the steps capped), and
//   the 20-call convergence test from a zero-input start failed (every QP capped). With the
//   dual tolerance at 1e-4, floors 1e-5 to 1e-6 save 2-5 % of the bench's iterations but cap
//   more QPs on the car (46-55 of 1000 against 37).
// - safety rows that tie: when the gaps of the left and right rows differ by less than
//   kRtiSafetyTie (units of s), each takes half of μ rather than all on the smaller gap
//   (within a tie the QP's step in e decides the side). Biasing + comfort: 2.28 -> 2.06 QP
//   iterations per step, steps of 6 or more 61 -> 29; the bands 0.003 and 0.03 do the same,
//   0.001 less. Converged SQP keeps the one-sided estimate, so that its iterates, and with
//   them the default results, stay bit for bit.
// The relative cost gap to converged SQP was unchanged to three digits throughout (it is RTI's
// linearization, ~6e-4 mean with biasing; nominal: at most 4e-8). The line search of the SQP
// step still guards a capped QP's step.
constexpr double kRtiSafetyTie = 0.01;
constexpr double kRtiQpTolerance = 1e-6;
constexpr double kRtiQpDualTolerance = 1e-4;
constexpr int kRtiQpIterations = 15;
constexpr double kRtiQpFloor = 3e-5;
// The first QP of a warm-started converged-SQP call; RTI's when it distrusts its estimates.
constexpr double kQpFirstFloor = 1e-2;

RiccatiQpOptions QpOptionsFor(SqpMode mode) {
  RiccatiQpOptions o;
  if (mode == SqpMode::kRealTimeIteration) {
    o.tolerance = kRtiQpTolerance;
    o.dual_tolerance = kRtiQpDualTolerance;
    o.max_iterations = kRtiQpIterations;
  }
  return o;
}

}  // namespace

SqpSolver::SqpSolver(const SolverOptions& options, SqpMode mode)
    : options_(options), mode_(mode), qp_(QpOptionsFor(mode)) {
  options_.Validate();
}

void SqpSolver::Setup(int N) {
  if (static_cast<int>(stages_.size()) == N + 1) return;
  stages_.assign(N + 1, StageData{});
  u_.assign(N, 0.0);
  u_trial_.assign(N, 0.0);
  du_.assign(N, 0.0);
  qp_.Resize(N);
}

double SqpSolver::Evaluate(const MpcProblem& p, const double* u, bool jacobians, double rho,
                           double* kappa_violation) {
  const int N = p.N();
  const VehicleLimits& lim = p.vehicle;
  const double st = p.biasing.s_target;
  double J = 0.0, viol = 0.0;
  stages_[0].x = p.x0;
  for (int k = 0; k <= N; ++k) {
    StageData& d = stages_[k];
    const Stage& stage = p.stages[k];
    if (k < N) {
      stages_[k + 1].x = jacobians ? Rk4Step(d.x, u[k], stage.v, lim.tau, p.horizon.Ts, &d.A, &d.B)
                                   : Rk4Step(d.x, u[k], stage.v, lim.tau, p.horizon.Ts);
    }
    const TrackingError e = ComputeTrackingError(d.x, stage.ref);
    d.e = e.lateral;
    d.slack = std::max({0.0, e.lateral - stage.e_lat_max, stage.e_lat_min - e.lateral});
    d.s = p.biasing.enabled ? SafetyUpperBound(p, k, e.lateral) : st;
    d.sigma = p.comfort.enabled ? ComfortRowAt(p, k).Excess(d.x(kKappa), stages_[std::min(k + 1, N)].x(kKappa)) : 0.0;
    AddStageCost(p, k, e, k < N ? u[k] : 0.0, d.slack, d.s, d.sigma, &J);
    if (k >= 1) viol += std::max({0.0, d.x(kKappa) - lim.kappa_max, lim.kappa_min - d.x(kKappa)});
  }
  *kappa_violation = viol;
  return J + rho * viol;
}

void SqpSolver::BuildQp(const MpcProblem& p, const double* u) {
  const int N = p.N();
  const Weights& w = p.weights;
  const VehicleLimits& lim = p.vehicle;
  const double st = p.biasing.s_target;
  const bool rti = mode_ == SqpMode::kRealTimeIteration;
  for (int k = 0; k <= N; ++k) {
    const StageData& d = stages_[k];
    const Stage& stage = p.stages[k];
    QpStage& q = qp_.stage(k);
    const bool terminal = k == N;
    const TrackingWeights tw = StageTrackingWeights(w, terminal);
    const double wl = tw.lateral, wh = tw.heading, wc = tw.curvature;
    const TrackingError e = ComputeTrackingError(d.x, stage.ref);
    StageRow ge = StageRow::Zero();
    ge(kX) = -std::sin(stage.ref.theta);
    ge(kY) = std::cos(stage.ref.theta);

    q.H.setZero();
    q.g.setZero();
    q.rows = 0;
    StageData& dm = stages_[k];
    std::fill(std::begin(dm.lambda_guess), std::end(dm.lambda_guess), 0.0);
    if (!terminal) {
      q.A = d.A;
      q.B.setZero();
      q.B.col(0) = d.B;
    }
    // Tracking: Gauss–Newton, exact for residuals affine in x.
    double lateral_curvature = 2.0 * wl;
    q.g += 2.0 * wl * e.lateral * ge.transpose();
    q.H(kTheta, kTheta) += 2.0 * wh;
    q.g(kTheta) += 2.0 * wh * e.heading;
    q.H(kKappa, kKappa) += 2.0 * wc;
    q.g(kKappa) += 2.0 * wc * e.curvature;
    // Input.
    if (!terminal) {
      q.H(kU, kU) = 2.0 * w.r_input;
      q.g(kU) = 2.0 * w.r_input * u[k];
      StageRow c = StageRow::Zero();
      c(kU) = 1.0;
      q.AddRow(c, lim.u_max - u[k]);
      q.AddRow(-c, u[k] - lim.u_min);
    } else {
      q.H(kU, kU) = 1.0;  // no u_N: solves to Δu_N = 0
    }
    if (k >= 1) {
      StageRow c = StageRow::Zero();
      c(kKappa) = 1.0;
      q.AddRow(c, lim.kappa_max - d.x(kKappa));
      q.AddRow(-c, d.x(kKappa) - lim.kappa_min);
    }
    // Tube and slack.
    q.H(kE, kE) = 2.0 * w.slack_quadratic;
    q.g(kE) = SlackCostDerivative(w, d.slack);
    {
      // Multiplier estimates from stationarity in ε at ε*: the violated side of the tube takes
      // the marginal slack cost, otherwise the row ε ≥ 0 does.
      const double marginal = SlackCostDerivative(w, d.slack);
      const bool above = d.slack > 0.0 && d.e > stage.e_lat_max, below = d.slack > 0.0 && !above;
      dm.lambda_guess[q.rows] = above ? marginal : 0.0;
      dm.lambda_guess[q.rows + 1] = below ? marginal : 0.0;
      dm.lambda_guess[q.rows + 2] = d.slack > 0.0 ? 0.0 : marginal;
      StageRow c = ge;
      c(kE) = -1.0;
      q.AddRow(c, stage.e_lat_max + d.slack - d.e);
      c = -ge;
      c(kE) = -1.0;
      q.AddRow(c, d.e - stage.e_lat_min + d.slack);
      StageRow ce = StageRow::Zero();
      ce(kE) = -1.0;
      q.AddRow(ce, d.slack);
    }
    // Safety.
    if (HasSafetyVariable(p, k)) {
      q.H(kS, kS) = 2.0 * p.biasing.alpha;
      q.g(kS) = SafetyCostDerivative(p.biasing, d.s);
      const double mu = 2.0 * p.biasing.alpha * (st - d.s);  // multiplier of the binding row
      double binding_gap = INFINITY, binding_f2 = 0.0;
      int binding_row = -1;
      double gaps[2];
      int sides = 0;
      auto add = [&](const SideObject& o, double sign) {
        const double dist = o.d_ref + sign * d.e;
        const double bound = o.safety.Value(dist, st) + o.s_lon;
        StageRow c = -sign * o.safety.Derivative(dist, st) * ge;
        c(kS) = 1.0;
        if (bound - d.s < binding_gap) {
          binding_gap = bound - d.s;
          binding_f2 = o.safety.SecondDerivative(dist, st);
          if (binding_row >= 0) dm.lambda_guess[binding_row] = 0.0;
          binding_row = q.rows;
          dm.lambda_guess[binding_row] = std::max(mu, 0.0);
        }
        gaps[sides++] = bound - d.s;
        q.AddRow(c, bound - d.s);
      };
      if (stage.left) add(*stage.left, -1.0);
      if (stage.right) add(*stage.right, +1.0);
      if (rti && sides == 2 && std::abs(gaps[0] - gaps[1]) < kRtiSafetyTie) {
        // Both sides bind: which one takes μ after the step depends on the step in e, so
        // each starts from half (RTI only, see kRtiSafetyTie).
        dm.lambda_guess[q.rows - 2] = dm.lambda_guess[q.rows - 1] = 0.5 * std::max(mu, 0.0);
      }
      if (k >= 1 && mu > 0.0) lateral_curvature += std::max(-mu * binding_f2, -wl);
    } else {
      q.H(kS, kS) = 1.0;  // s is not a variable here: Δs = 0
    }
    // Comfort: rows linear in (x_k, u_k) with the slack σ_k (comfort_rows.h).
    if (p.comfort.enabled) {
      const ComfortRow row = ComfortRowAt(p, k);
      const double marginal = ComfortCostDerivative(p.comfort, d.sigma);
      q.H(kC, kC) = 2.0 * p.comfort.slack_quadratic;
      q.g(kC) = marginal;
      // Multiplier estimates as for the tube: the row that sets σ* > 0 takes the marginal
      // slack cost, otherwise the row σ ≥ 0 does.
      int binding = -1;
      double binding_value = 1.0 + d.sigma - 1e-12;
      auto add = [&](const StageRow& c, double value) {
        for (const double sign : {1.0, -1.0}) {
          if (d.sigma > 0.0 && sign * value >= binding_value && binding < 0) binding = q.rows;
          StageRow r = sign * c;
          r(kC) = -1.0;
          q.AddRow(r, 1.0 + d.sigma - sign * value);
        }
      };
      if (row.has_accel) {
        StageRow c = StageRow::Zero();
        c(kKappa) = row.accel;
        add(c, row.Accel(d.x(kKappa)));
      }
      if (row.has_jerk) {
        // κ_{k+1} = A_κ x_k + B_κ u_k: exact, the curvature subsystem is linear.
        StageRow c = StageRow::Zero();
        c.head<kQpStateSize>() = row.jerk_next * d.A.row(kKappa);
        c(kKappa) += row.jerk;
        c(kU) = row.jerk_next * d.B(kKappa);
        add(c, row.Jerk(d.x(kKappa), stages_[k + 1].x(kKappa)));
      }
      StageRow c = StageRow::Zero();
      c(kC) = -1.0;
      q.AddRow(c, d.sigma);
      dm.lambda_guess[binding >= 0 ? binding : q.rows - 1] = marginal;
    } else {
      q.H(kC, kC) = 1.0;  // no comfort rows: Δσ = 0
    }
    q.H.topLeftCorner<kQpStateSize, kQpStateSize>() += lateral_curvature * ge.head<kQpStateSize>().transpose() *
                                                       ge.head<kQpStateSize>();
  }
}

Solver::BackendResult SqpSolver::DoSolve(const MpcProblem& problem, const DecisionVariables& initial) {
  const int N = problem.N();
  Setup(N);
  for (int k = 0; k < N; ++k) u_[k] = initial.u(k);
  const int max_iterations = mode_ == SqpMode::kRealTimeIteration ? 1 : options_.max_iterations;
  constexpr double kArmijo = 1e-4;
  constexpr double kMinStep = 1e-10;
  // Floors of the interior-point warm start (RiccatiQp::Solve): tight between SQP iterations,
  // looser for the first QP of a warm-started call, whose multipliers are only estimates and
  // whose iterate may be far from the new optimum (measured on the bench sequences; RTI: above).
  constexpr double kQpWarmStartFloor = 1e-4;
  const bool rti = mode_ == SqpMode::kRealTimeIteration;

  BackendResult out;
  out.status = SolverStatus::kMaxIterations;
  qp_iterations_ = 0;
  double rho = 0.0;
  for (int it = 0; it < max_iterations; ++it) {
    double viol = 0.0;
    double phi = Evaluate(problem, u_.data(), true, rho, &viol);
    BuildQp(problem, u_.data());
    // From a warm start, the first QP starts from multiplier estimates of the iterate (DoSolve
    // keeps no state between calls); from a cold start, at t = max(b, 1), λ = 1. Later QPs
    // start from the previous QP's multipliers.
    const bool guessed = it == 0 && warm_started();
    if (guessed) {
      for (int k = 0; k <= N; ++k) {
        for (int r = 0; r < qp_.stage(k).rows; ++r) qp_.SetMultiplierGuess(k, r, stages_[k].lambda_guess[r]);
      }
    }
    const QpStatus qs = qp_.Solve(it > 0 ? kQpWarmStartFloor : !guessed ? 0.0 : rti ? kRtiQpFloor : kQpFirstFloor,
                                  guessed && rti ? kQpFirstFloor : 0.0);
    qp_iterations_ += qp_.iterations();
    if (qs == QpStatus::kFailed) {
      out.status = it == 0 ? SolverStatus::kFailed : SolverStatus::kMaxIterations;
      out.message = "sqp: QP factorization failed";
      break;
    }
    ++out.iterations;
    // Penalty above the curvature multipliers, so the QP step is a descent direction of φ.
    double lambda_kappa = 0.0;
    for (int k = 1; k <= N; ++k) {
      const int first = k < N ? 2 : 0;  // the κ rows follow the two input rows
      lambda_kappa = std::max({lambda_kappa, qp_.lambda(k, first), qp_.lambda(k, first + 1)});
    }
    if (viol > 0.0 && rho < 1.1 * lambda_kappa + 1.0) {
      rho = 1.1 * lambda_kappa + 1.0;
      phi = Evaluate(problem, u_.data(), false, rho, &viol);
    }
    double D = -rho * viol;
    for (int k = 0; k <= N; ++k) D += qp_.stage(k).g.dot(qp_.w(k));
    double du_max = 0.0;
    for (int k = 0; k < N; ++k) {
      du_[k] = qp_.w(k)(kU);
      du_max = std::max(du_max, std::abs(du_[k]));
    }
    if (-D <= options_.tolerance * (1.0 + std::abs(phi)) && viol <= 1e-12) {
      out.status = SolverStatus::kConverged;
      // The step is below tolerance; take it only if it does not increase φ.
      for (int k = 0; k < N; ++k) u_trial_[k] = u_[k] + du_[k];
      double v_trial = 0.0;
      if (Evaluate(problem, u_trial_.data(), false, rho, &v_trial) <= phi) u_.swap(u_trial_);
      break;
    }
    if (D >= 0.0 || du_max == 0.0) {
      // No descent left at QP accuracy: u is optimal to what the QP resolves.
      out.status = viol <= 1e-9 ? SolverStatus::kConverged : SolverStatus::kMaxIterations;
      out.message = "sqp: no descent direction";
      break;
    }
    double alpha = 1.0;
    bool accepted = false;
    while (alpha >= kMinStep) {
      for (int k = 0; k < N; ++k) {
        u_trial_[k] = std::clamp(u_[k] + alpha * du_[k], problem.vehicle.u_min, problem.vehicle.u_max);
      }
      double v_trial = 0.0;
      const double phi_trial = Evaluate(problem, u_trial_.data(), false, rho, &v_trial);
      if (phi_trial <= phi + kArmijo * alpha * D) {
        accepted = true;
        break;
      }
      alpha *= 0.5;
    }
    if (!accepted) {
      out.status = viol <= 1e-9 ? SolverStatus::kConverged : SolverStatus::kMaxIterations;
      out.message = "sqp: line search stalled";
      break;
    }
    u_.swap(u_trial_);
  }
  out.u = Eigen::Map<const Eigen::VectorXd>(u_.data(), N);
  return out;
}

}  // namespace clearance
