#include <catch2/catch.hpp>

#include <filesystem>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "receding_horizon_controller.h"
#include "solvers/initial_guess.h"
#include "solvers/riccati_qp.h"
#include "solvers/sqp_solver.h"
#include "test_helpers.h"

using namespace clearance;
using clearance::testing::DataPath;

namespace {

// Deterministic uniform numbers in [lo, hi) (a 64-bit LCG, so the instances do not depend on
// the standard library's distributions).
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double Uniform(double lo, double hi) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state_ >> 11) / 9007199254740992.0;
  }

 private:
  std::uint64_t state_;
};

// A small random QP in the stage form: PD stage Hessians, generic dynamics, and (optionally)
// box rows on v and a general row on x, all satisfied at w = 0.
void RandomQp(RiccatiQp* qp, int N, bool inequalities, std::uint64_t seed) {
  Lcg rng(seed);
  qp->Resize(N);
  for (int k = 0; k <= N; ++k) {
    QpStage& s = qp->stage(k);
    QpStage::StageMatrix M;
    for (int i = 0; i < kQpStageSize; ++i)
      for (int j = 0; j < kQpStageSize; ++j) M(i, j) = rng.Uniform(-1.0, 1.0);
    s.H = M * M.transpose() * 0.2 + 0.1 * QpStage::StageMatrix::Identity();
    for (int i = 0; i < kQpStageSize; ++i) s.g(i) = rng.Uniform(-3.0, 3.0);
    for (int i = 0; i < kQpStateSize; ++i) {
      for (int j = 0; j < kQpStateSize; ++j) s.A(i, j) = (i == j ? 1.0 : 0.0) + rng.Uniform(-0.2, 0.2);
      for (int j = 0; j < kQpInputSize; ++j) s.B(i, j) = rng.Uniform(-0.5, 0.5);
    }
    s.rows = 0;
    if (!inequalities) continue;
    for (int j = 0; j < kQpInputSize; ++j) {
      Eigen::Matrix<double, 1, kQpStageSize> c = Eigen::Matrix<double, 1, kQpStageSize>::Zero();
      c(kQpStateSize + j) = 1.0;
      s.AddRow(c, 0.4);
      s.AddRow(-c, 0.4);
    }
    if (k > 0) {
      Eigen::Matrix<double, 1, kQpStageSize> c = Eigen::Matrix<double, 1, kQpStageSize>::Zero();
      for (int i = 0; i < kQpStateSize; ++i) c(i) = rng.Uniform(-1.0, 1.0);
      s.AddRow(c, 0.2);
    }
  }
}

// Dense solve of the same QP with the rows in `active` as equalities: the KKT system
// [H Eᵀ; E 0] (z, ν) = (−g, d), factorized by full-pivot LU.
Eigen::VectorXd DenseSolve(const RiccatiQp& qp, const std::vector<std::pair<int, int>>& active) {
  const int N = qp.N(), nw = kQpStageSize, nz = nw * (N + 1);
  const int ne = kQpStateSize * (N + 1) + static_cast<int>(active.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nz + ne, nz + ne);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nz + ne);
  for (int k = 0; k <= N; ++k) {
    K.block(k * nw, k * nw, nw, nw) = qp.stage(k).H;
    rhs.segment(k * nw, nw) = -qp.stage(k).g;
  }
  int row = nz;
  auto equality = [&](const Eigen::MatrixXd& E, int col) {
    K.block(row, col, E.rows(), E.cols()) += E;
    K.block(col, row, E.cols(), E.rows()) += E.transpose();
  };
  equality(Eigen::MatrixXd::Identity(kQpStateSize, kQpStateSize), 0);  // x_0 = 0
  row += kQpStateSize;
  for (int k = 0; k < N; ++k) {
    equality(-qp.stage(k).A, k * nw);
    equality(-qp.stage(k).B, k * nw + kQpStateSize);
    equality(Eigen::MatrixXd::Identity(kQpStateSize, kQpStateSize), (k + 1) * nw);
    row += kQpStateSize;
  }
  for (const auto& [k, r] : active) {
    equality(qp.stage(k).C.row(r), k * nw);
    rhs(row) = qp.stage(k).b(r);
    ++row;
  }
  const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
  return sol;
}

// A problem family like tests/data/make_problems.py: reference by integrating a curvature
// profile, an initial offset, a tube (optionally narrowing), objects on both sides.
MpcProblem RandomProblem(std::uint64_t seed) {
  Lcg rng(seed);
  MpcProblem p;
  const int shape = static_cast<int>(seed % 3);  // straight, curve, S
  p.horizon.N = 40 + 10 * static_cast<int>(rng.Uniform(0.0, 4.99));
  p.biasing.enabled = seed % 2 == 0;
  const double v = rng.Uniform(5.0, 12.0);
  const double kappa0 = rng.Uniform(-0.06, 0.06);
  const bool narrowing = rng.Uniform(0.0, 1.0) < 0.4;
  double x = 0.0, y = 0.0, theta = rng.Uniform(-3.0, 3.0), s = 0.0;
  for (int k = 0; k <= p.N(); ++k) {
    const double kap = shape == 0 ? 0.0 : shape == 1 ? kappa0 : 0.04 * std::sin(2.0 * M_PI * s / 30.0);
    Stage st;
    st.v = v;
    st.ref = {x, y, theta, kap};
    st.e_lat_min = -0.9;
    st.e_lat_max = narrowing ? std::max(0.05, 1.0 - 0.04 * k) : 1.1;
    p.stages.push_back(st);
    const double ds = v * p.horizon.Ts, th_mid = theta + 0.5 * kap * ds;
    x += ds * std::cos(th_mid);
    y += ds * std::sin(th_mid);
    theta += kap * ds;
    s += ds;
  }
  const double offset = rng.Uniform(-0.7, 0.7);
  const ReferencePose& r0 = p.stages[0].ref;
  p.x0 << r0.x - offset * std::sin(r0.theta), r0.y + offset * std::cos(r0.theta), r0.theta + rng.Uniform(-0.05, 0.05),
      r0.kappa, r0.kappa;
  const int objects = 1 + static_cast<int>(rng.Uniform(0.0, 2.99));
  for (int i = 0; i < objects; ++i) {
    const bool left = rng.Uniform(0.0, 1.0) < 0.6;
    const int first = static_cast<int>(rng.Uniform(0.0, 0.6) * p.N());
    const int last = std::min(p.N(), first + static_cast<int>(rng.Uniform(0.2, 0.5) * p.N()));
    const SideObject o{rng.Uniform(0.3, 1.5), rng.Uniform(0.0, 0.2), LateralSafety{rng.Uniform(2.0, 4.0), rng.Uniform(0.7, 1.3)}};
    for (int k = first; k <= last; ++k) (left ? p.stages[k].left : p.stages[k].right) = o;
  }
  return p;
}

// The agreement criterion of the real-time backend: cost within 1e-4 relative of the best of
// the reference backends (or 1e-9 absolute near zero), violation ≤ 1e-6.
void CheckAgainstBest(const SolverResult& sqp, const std::vector<SolverResult>& references) {
  double best = INFINITY;
  for (const SolverResult& r : references) {
    INFO(r.Report());
    if (r.Usable(1e-6)) best = std::min(best, r.cost);
  }
  INFO(sqp.Report());
  REQUIRE(std::isfinite(best));
  CHECK(sqp.status == SolverStatus::kConverged);
  CHECK(sqp.constraint_violation <= 1e-6);
  CHECK(sqp.cost <= best + 1e-4 * std::abs(best) + 1e-9);
  // Not far below either: all backends solve the same problem to the same local optimum.
  CHECK(sqp.cost >= best - 1e-3 * std::abs(best) - 1e-9);
}

}  // namespace

TEST_CASE("Riccati QP without inequalities equals the dense KKT solve") {
  const int N = GENERATE(1, 4, 9);
  CAPTURE(N);
  RiccatiQp qp;
  RandomQp(&qp, N, false, 11 + N);
  REQUIRE(qp.Solve() == QpStatus::kSolved);
  const Eigen::VectorXd dense = DenseSolve(qp, {});
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < kQpStageSize; ++i) CHECK(qp.w(k)(i) == Approx(dense(k * kQpStageSize + i)).margin(1e-9));
  }
  // Dynamics multipliers: the dense ν of x_{k+1} − A x_k − B v_k = 0 is −π_k (π multiplies A x + B v − x⁺).
  const int nz = kQpStageSize * (N + 1);
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < kQpStateSize; ++i) {
      CHECK(qp.pi(k)(i) == Approx(-dense(nz + kQpStateSize * (k + 1) + i)).margin(1e-8));
    }
  }
}

TEST_CASE("Riccati QP with inequalities matches the dense solve on its active set and satisfies KKT") {
  const int N = GENERATE(2, 5, 12);
  CAPTURE(N);
  RiccatiQp qp;
  RandomQp(&qp, N, true, 101 + N);
  REQUIRE(qp.Solve() == QpStatus::kSolved);
  std::vector<std::pair<int, int>> active;
  for (int k = 0; k <= N; ++k) {
    const QpStage& s = qp.stage(k);
    for (int r = 0; r < s.rows; ++r) {
      const double slack = s.b(r) - s.C.row(r).dot(qp.w(k));
      CHECK(slack >= -1e-9);                                // primal feasible
      CHECK(qp.lambda(k, r) >= 0.0);                        // dual feasible
      CHECK(qp.lambda(k, r) * slack == Approx(0.0).margin(1e-8));  // complementary
      if (qp.lambda(k, r) > 1e-6) active.emplace_back(k, r);
    }
  }
  REQUIRE(!active.empty());  // the instance exercises the inequalities
  const Eigen::VectorXd dense = DenseSolve(qp, active);
  const int nz = kQpStageSize * (N + 1);
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < kQpStageSize; ++i) CHECK(qp.w(k)(i) == Approx(dense(k * kQpStageSize + i)).margin(1e-7));
  }
  // The dense multipliers of the active rows are the interior-point λ (and so non-negative).
  for (size_t a = 0; a < active.size(); ++a) {
    CHECK(dense(nz + kQpStateSize * (N + 1) + a) == Approx(qp.lambda(active[a].first, active[a].second)).margin(1e-6));
  }
}

TEST_CASE("Riccati QP warm start: a right guess from a tight floor is kept, a wrong one is distrusted") {
  // A QP whose optimum is w = 0 with known multipliers λ*: the first row of every stage
  // (v_0 ≤ b) is made active (b = 0, λ* = 0.5) and g = −Cᵀλ* makes w = 0 stationary (π = 0).
  const int N = 12;
  RiccatiQp qp;
  RandomQp(&qp, N, true, 7);
  for (int k = 0; k <= N; ++k) {
    QpStage& s = qp.stage(k);
    s.b(0) = 0.0;
    s.g = -0.5 * s.C.row(0).transpose();
  }
  REQUIRE(qp.Solve() == QpStatus::kSolved);
  const int cold = qp.iterations();
  auto guess = [&](double active, double inactive) {
    for (int k = 0; k <= N; ++k) {
      for (int r = 0; r < qp.stage(k).rows; ++r) qp.SetMultiplierGuess(k, r, r == 0 ? active : inactive);
    }
  };
  auto at_optimum = [&] {
    for (int k = 0; k <= N; ++k) {
      CHECK(qp.w(k).cwiseAbs().maxCoeff() == Approx(0.0).margin(1e-6));
      CHECK(qp.lambda(k, 0) == Approx(0.5).epsilon(1e-5));
    }
  };
  // The right multipliers: started next to them, the interior point needs fewer iterations than
  // cold, and the distrust floor is not used (its start is stationary).
  guess(0.5, 0.0);
  REQUIRE(qp.Solve(3e-5, 1e-2) == QpStatus::kSolved);
  const int right = qp.iterations();
  at_optimum();
  guess(0.5, 0.0);
  REQUIRE(qp.Solve(3e-5) == QpStatus::kSolved);
  CHECK(qp.iterations() == right);
  CHECK(right < cold);
  // Wrong multipliers (large on the inactive rows, none on the active ones): their dual residual
  // exceeds ‖g‖∞, and re-floored at 1e-2 the solve takes fewer iterations than from 3e-5
  // (6 against 10 here).
  guess(0.0, 500.0);
  const QpStatus trusted = qp.Solve(3e-5);
  const int trusted_iterations = qp.iterations();
  guess(0.0, 500.0);
  REQUIRE(qp.Solve(3e-5, 1e-2) == QpStatus::kSolved);
  at_optimum();
  CAPTURE(cold, right, trusted_iterations, qp.iterations());
  CHECK((trusted != QpStatus::kSolved || qp.iterations() < trusted_iterations));
}

TEST_CASE("Riccati QP options are validated") {
  RiccatiQpOptions o;
  o.max_iterations = 0;
  CHECK_THROWS_WITH(o.Validate(), Catch::Contains("qp.max_iterations"));
  o = {};
  o.tolerance = -1.0;
  CHECK_THROWS_WITH(o.Validate(), Catch::Contains("qp.tolerance"));
}

TEST_CASE("SQP agrees with IPOPT and NLopt on the example problems") {
  const std::string file =
      GENERATE(as<std::string>{}, "straight_on_reference.json", "straight_offset.json", "curve_offset.json",
               "left_pedestrian_nominal.json", "left_pedestrian_biasing.json", "narrowing_tube.json",
               "unreachable_tube.json", "s_curve_biasing.json");
  CAPTURE(file);
  const MpcProblem p = LoadProblemFile(DataPath(file));
  const SolverResult sqp = MakeSolver("sqp")->Solve(p);
  CheckAgainstBest(sqp, {MakeSolver("ipopt")->Solve(p), MakeSolver("nlopt")->Solve(p)});
}

TEST_CASE("SQP agrees with IPOPT on the golden problems of the scipy oracle") {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(DataPath("golden"))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".json" && name.find(".expected.") == std::string::npos) {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 10);
  for (const std::string& file : files) {
    CAPTURE(file);
    const MpcProblem p = LoadProblemFile(file);
    CheckAgainstBest(MakeSolver("sqp")->Solve(p), {MakeSolver("ipopt")->Solve(p)});
  }
}

TEST_CASE("SQP agrees with IPOPT on random straight, curved and S-shaped instances") {
  const std::uint64_t seed = GENERATE(range(1, 13));
  CAPTURE(seed);
  const MpcProblem p = RandomProblem(seed);
  p.Validate();
  CAPTURE(p.N(), p.biasing.enabled);
  const SolverResult sqp = MakeSolver("sqp")->Solve(p);
  CheckAgainstBest(sqp, {MakeSolver("ipopt")->Solve(p)});
}

TEST_CASE("SQP-RTI: one iteration per warm-started call, converging over repeated calls") {
  const std::string file = GENERATE(as<std::string>{}, "s_curve_biasing.json", "narrowing_tube.json",
                                    "left_pedestrian_biasing.json");
  CAPTURE(file);
  const MpcProblem p = LoadProblemFile(DataPath(file));
  const SolverResult converged = MakeSolver("sqp")->Solve(p);
  REQUIRE(converged.status == SolverStatus::kConverged);

  auto rti = MakeSolver("sqp-rti");
  // Warm start far from the optimum: zero input.
  DecisionVariables z = CompleteDecisionVariables(p, Eigen::VectorXd::Zero(p.N()));
  double previous = EvaluateCost(p, z);
  SolverResult r;
  for (int call = 0; call < 20; ++call) {
    r = rti->Solve(p, &z);
    INFO(call << ": " << r.Report());
    CHECK(r.iterations == 1);
    CHECK(r.constraint_violation <= 1e-6);
    CHECK(r.cost <= previous * (1.0 + 1e-12) + 1e-12);  // the merit (here: the cost) never increases
    previous = r.cost;
    z = r.z;
  }
  CHECK(r.cost == Approx(converged.cost).epsilon(1e-6).margin(1e-9));
  CHECK(r.status == SolverStatus::kConverged);
}

TEST_CASE("SQP-RTI: safety rows that tie start from a split multiplier") {
  // Between two equal objects, one on each side, both safety rows bind at the optimum and
  // share its multiplier. RTI restarted from that optimum solves its QP in one iteration
  // (3 allowed) because its estimates split the multiplier too; with all of it on one side
  // (the estimate converged SQP uses) the QP takes 6 (8 at the general dual tolerance).
  MpcProblem p = LoadProblemFile(DataPath("left_pedestrian_biasing.json"));
  int both = 0;
  for (Stage& st : p.stages) {
    st.e_lat_min = -st.e_lat_max;
    if (st.left) st.right = st.left;
    both += st.left.has_value();
  }
  REQUIRE(both > 10);
  const SolverResult converged = MakeSolver("sqp")->Solve(p);
  REQUIRE(converged.status == SolverStatus::kConverged);
  SqpSolver rti(SolverOptions{}, SqpMode::kRealTimeIteration);
  const SolverResult r = rti.Solve(p, &converged.z);
  INFO(r.Report());
  CHECK(r.Usable(1e-6));
  CHECK(r.cost == Approx(converged.cost).epsilon(1e-6));
  CHECK(rti.qp_iterations() <= 3);
}

TEST_CASE("SQP-RTI makes one iteration from a cold start too - and improves on the guess") {
  const MpcProblem p = LoadProblemFile(DataPath("left_pedestrian_biasing.json"));
  const SolverResult a = MakeSolver("sqp-rti")->Solve(p);
  INFO(a.Report());
  CHECK(a.iterations == 1);
  CHECK(a.status == SolverStatus::kMaxIterations);
  CHECK(a.Usable(1e-6));
  const DecisionVariables guess = CompleteDecisionVariables(p, FeedbackInitialGuess(p));
  CHECK(a.cost < EvaluateCost(p, guess));
}

TEST_CASE("SQP is deterministic and reuses its buffers across problem sizes") {
  const MpcProblem big = LoadProblemFile(DataPath("s_curve_biasing.json"));   // N = 80
  const MpcProblem small = LoadProblemFile(DataPath("narrowing_tube.json"));  // N = 40
  SqpSolver solver;
  const SolverResult a = solver.Solve(big);
  const SolverResult b = solver.Solve(small);
  const SolverResult c = solver.Solve(big);
  CHECK(a.z.u == c.z.u);
  CHECK(a.cost == c.cost);
  CHECK(b.z.u == SqpSolver().Solve(small).z.u);
  CHECK(solver.qp_iterations() > 0);
}

TEST_CASE("Closed loop: SQP-RTI tracks the converged SQP") {
  // Receding horizon on the S-curve problem: the plant is the model itself, the reference and
  // objects advance one stage per step. RTI's applied inputs stay close to the converged ones.
  const MpcProblem base = LoadProblemFile(DataPath("s_curve_biasing.json"));
  RecedingHorizonController converged(MakeSolver("sqp")), rti(MakeSolver("sqp-rti"));
  MpcProblem pc = base, pr = base;
  const int steps = 20;
  double worst = 0.0;
  for (int t = 0; t < steps; ++t) {
    const ControlOutput oc = converged.Step(pc), orr = rti.Step(pr);
    REQUIRE_FALSE(oc.fallback);
    REQUIRE_FALSE(orr.fallback);
    worst = std::max(worst, std::abs(oc.u - orr.u));
    auto advance = [&](MpcProblem* p, double u) {
      p->x0 = Rk4Step(p->x0, u, p->stages[0].v, p->vehicle.tau, p->horizon.Ts);
      std::rotate(p->stages.begin(), p->stages.begin() + 1, p->stages.end());
      p->stages.back() = p->stages[p->N() - 1];
    };
    advance(&pc, oc.u);
    advance(&pr, orr.u);
  }
  INFO("largest input difference " << worst);
  CHECK(worst < 5e-3);
  CHECK((pc.x0 - pr.x0).norm() < 1e-2);
}
