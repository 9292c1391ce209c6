#pragma once
// Stage-structured convex QP solved by a primal-dual interior-point method (Mehrotra
// predictor-corrector) whose Newton systems are solved by a Riccati recursion, in O(N) time
// and without heap allocation after Resize() (the HPIPM / FORCES pattern).
//
// Stage k = 0..N has variables w_k = (x_k, v_k), x_k ∈ R⁵ (the state deviation), v_k ∈ R⁴
// (for the MPC: Δu_k, Δs_k, Δε_k, Δσ_k). The problem is
//
//   min  Σ_k ½ w_kᵀ H_k w_k + g_kᵀ w_k
//   s.t. x_0 = 0,   x_{k+1} = A_k x_k + B_k v_k   (k < N),   C_k w_k ≤ b_k   (≤ kMaxRows rows)
//
// with H_k symmetric positive semi-definite and the v-block of H_k + C_kᵀ D C_k positive definite
// for every positive diagonal D (e.g. by a bound on each v component, or H_vv ≻ 0); a component
// of v that is not needed gets H = 1, g = 0 and no rows, so it solves to zero.
//
// Interior point: C w + t = b, t ≥ 0, λ ≥ 0, t∘λ = σμ. Eliminating t and λ from the Newton system
// leaves an equality-constrained LQ problem with Hessian H_k + C_kᵀ diag(λ/t) C_k, solved by
//   P_N = H̃_xx − H̃_xvH̃_vv⁻¹H̃_vx,   H_vv = H̃_vv + BᵀP′B,  H_vx = H̃_vx + BᵀP′A,
//   K_k = −H_vv⁻¹H_vx,   P_k = H̃_xx + AᵀP′A + H_vxᵀK_k,
// backward, then the forward rollout v_k = K_k x_k + k_k, x_{k+1} = A x_k + B v_k. The dynamics
// multipliers π_k follow from stationarity in x_{k+1}, backward from k = N − 1.

#include <vector>

#include <Eigen/Core>

namespace clearance {

constexpr int kQpStateSize = 5;
constexpr int kQpInputSize = 4;
constexpr int kQpStageSize = kQpStateSize + kQpInputSize;
// The MPC's rows per stage: input 2, curvature 2, tube 3, safety 2, comfort 5.
constexpr int kQpMaxRows = 14;

/// One stage of the QP. Row r of C (r < rows) is the constraint C.row(r)·w ≤ b(r).
struct QpStage {
  using StageMatrix = Eigen::Matrix<double, kQpStageSize, kQpStageSize>;
  using StageVector = Eigen::Matrix<double, kQpStageSize, 1>;
  Eigen::Matrix<double, kQpStateSize, kQpStateSize> A = Eigen::Matrix<double, kQpStateSize, kQpStateSize>::Zero();
  Eigen::Matrix<double, kQpStateSize, kQpInputSize> B = Eigen::Matrix<double, kQpStateSize, kQpInputSize>::Zero();
  StageMatrix H = StageMatrix::Zero();
  StageVector g = StageVector::Zero();
  int rows = 0;
  Eigen::Matrix<double, kQpMaxRows, kQpStageSize> C = Eigen::Matrix<double, kQpMaxRows, kQpStageSize>::Zero();
  Eigen::Matrix<double, kQpMaxRows, 1> b = Eigen::Matrix<double, kQpMaxRows, 1>::Zero();

  /// Appends the row c·w ≤ bound (no-op beyond kQpMaxRows: callers size their rows).
  void AddRow(const Eigen::Matrix<double, 1, kQpStageSize>& c, double bound);
};

struct RiccatiQpOptions {
  int max_iterations = 60;
  /// Stop when the complementarity μ and the primal residual are below `tolerance` and the
  /// dual residual is below dual_tolerance·max(1, ‖g‖∞).
  double tolerance = 1e-10;
  double dual_tolerance = 1e-8;
  void Validate() const;
};

enum class QpStatus { kSolved, kMaxIterations, kFailed };

class RiccatiQp {
 public:
  explicit RiccatiQp(const RiccatiQpOptions& options = {});

  /// Allocates for N + 1 stages. The only allocating call; Solve() reuses the buffers.
  void Resize(int N);
  int N() const { return N_; }

  QpStage& stage(int k) { return stages_[k]; }
  const QpStage& stage(int k) const { return stages_[k]; }

  /// Solves the QP in the stages; the solution is in w(), lambda(), pi().
  /// kMaxIterations (iteration budget, or the Newton system lost definiteness near the end)
  /// leaves the last interior iterate, which is strictly feasible for the inequalities.
  ///
  /// `warm_start_floor` > 0 starts from the previous solve's multipliers and, as slacks, the new
  /// right-hand sides b, both floored at it (for a sequence of nearby QPs, e.g. SQP iterations:
  /// the previous t ≈ the new b after a full step); stages whose row count changed start cold.
  /// 0 (the default) starts cold from t = max(b, 1), λ = 1.
  ///
  /// `distrust_floor` > warm_start_floor: if that warm start's dual residual exceeds
  /// max(1, ‖g‖∞), the multipliers are far from stationary (a wrong active-set guess), and from
  /// a small floor the iteration would crawl along the boundary; t and λ are then floored at
  /// distrust_floor instead.
  QpStatus Solve(double warm_start_floor = 0.0, double distrust_floor = 0.0);

  /// Sets the starting multiplier of row r of stage k for the next Solve(floor > 0) (rows of
  /// the stage as they are when Solve() is called).
  void SetMultiplierGuess(int k, int r, double lambda);

  const QpStage::StageVector& w(int k) const { return work_[k].w; }
  /// Multiplier of row r of stage k (≥ 0).
  double lambda(int k, int r) const { return work_[k].lambda(r); }
  /// Multiplier of x_{k+1} = A_k x_k + B_k v_k, k < N.
  const Eigen::Matrix<double, kQpStateSize, 1>& pi(int k) const { return work_[k].pi; }
  int iterations() const { return iterations_; }
  /// Objective Σ ½ wᵀHw + gᵀw at the current solution.
  double Objective() const;

 private:
  using RowVector = Eigen::Matrix<double, kQpMaxRows, 1>;
  struct Work {
    QpStage::StageVector w, dw, rd, gt, hwg;  // iterate, step, dual residual, LQ gradient, Hw + g
    RowVector t, lambda, dt, dlambda, rp, dt_aff, dlambda_aff, mask;  // mask: 1 on used rows
    Eigen::Matrix<double, kQpStateSize, 1> pi, p;
    Eigen::Matrix<double, kQpStateSize, kQpStateSize> P;
    Eigen::Matrix<double, kQpInputSize, kQpStateSize> K;
    Eigen::Matrix<double, kQpInputSize, 1> kff;
    bool single_input = false;              // B has only its first column non-zero
    int rows = -1;                          // row count of the last solve
    int nnz[kQpMaxRows];                    // non-zeros of each row of C ...
    int nz[kQpMaxRows][kQpStageSize];       // ... and their columns
    Eigen::Matrix<double, kQpInputSize, kQpInputSize> L;  // Cholesky factor of H̃_vv + BᵀP′B
  };

  void Residuals(double* rd_norm, double* rp_norm, double* mu);
  // Newton direction for the complementarity target t∘λ = σμ − Δt_aff∘Δλ_aff (affine: none).
  void Direction(double smu, bool affine);
  bool Factor();
  void SolveLq();
  // Largest step in (0, 1] keeping t and λ non-negative (fraction `tau` of the boundary).
  double StepLength(bool affine, double tau) const;

  RiccatiQpOptions options_;
  int N_ = -1;
  std::vector<QpStage> stages_;
  std::vector<Work> work_;
  int iterations_ = 0;
  bool solved_once_ = false;
};

}  // namespace clearance
