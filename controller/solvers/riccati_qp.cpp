#include "riccati_qp.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "errors.h"
#include "validation.h"

namespace clearance {
namespace {

using Mv = Eigen::Matrix<double, kQpInputSize, kQpInputSize>;

// Cholesky factor H = LLᵀ of a symmetric positive-definite 4 × 4 matrix, written out for the
// fixed size; false if H is not (numerically) positive definite.
bool Cholesky(const Mv& H, Mv* L) {
  L->setZero();
  for (int j = 0; j < kQpInputSize; ++j) {
    double d = H(j, j);
    for (int p = 0; p < j; ++p) d -= (*L)(j, p) * (*L)(j, p);
    if (!(d > 0.0)) return false;
    (*L)(j, j) = std::sqrt(d);
    for (int i = j + 1; i < kQpInputSize; ++i) {
      double v = H(i, j);
      for (int p = 0; p < j; ++p) v -= (*L)(i, p) * (*L)(j, p);
      (*L)(i, j) = v / (*L)(j, j);
    }
  }
  return true;
}

// X ← L⁻¹X (forward substitution), column by column.
template <typename M>
void ForwardSubstitute(const Mv& L, M* X) {
  for (int c = 0; c < X->cols(); ++c) {
    for (int i = 0; i < kQpInputSize; ++i) {
      double v = (*X)(i, c);
      for (int p = 0; p < i; ++p) v -= L(i, p) * (*X)(p, c);
      (*X)(i, c) = v / L(i, i);
    }
  }
}

// X ← L⁻ᵀX (back substitution).
template <typename M>
void BackSubstitute(const Mv& L, M* X) {
  for (int c = 0; c < X->cols(); ++c) {
    for (int i = kQpInputSize - 1; i >= 0; --i) {
      double v = (*X)(i, c);
      for (int p = i + 1; p < kQpInputSize; ++p) v -= L(p, i) * (*X)(p, c);
      (*X)(i, c) = v / L(i, i);
    }
  }
}

}  // namespace

void QpStage::AddRow(const Eigen::Matrix<double, 1, kQpStageSize>& c, double bound) {
  if (rows >= kQpMaxRows) return;
  C.row(rows) = c;
  b(rows) = bound;
  ++rows;
}

void RiccatiQpOptions::Validate() const {
  if (max_iterations < 1) {
    FailField("qp.max_iterations", "must be >= 1", max_iterations);
  }
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    FailField("qp.tolerance", "must be > 0", tolerance);
  }
  if (!(dual_tolerance > 0.0) || !std::isfinite(dual_tolerance)) {
    FailField("qp.dual_tolerance", "must be > 0", dual_tolerance);
  }
}

RiccatiQp::RiccatiQp(const RiccatiQpOptions& options) : options_(options) { options_.Validate(); }

void RiccatiQp::Resize(int N) {
  if (N == N_) return;
  N_ = N;
  stages_.assign(N + 1, QpStage{});
  work_.assign(N + 1, Work{});
  solved_once_ = false;
}

void RiccatiQp::SetMultiplierGuess(int k, int r, double lambda) {
  work_[k].lambda(r) = lambda;
  work_[k].rows = stages_[k].rows;
  solved_once_ = true;
}

double RiccatiQp::Objective() const {
  double f = 0.0;
  for (int k = 0; k <= N_; ++k) {
    const auto& w = work_[k].w;
    f += 0.5 * w.dot(stages_[k].H * w) + stages_[k].g.dot(w);
  }
  return f;
}

// Unused rows (r ≥ rows) carry C = 0, b = 1, t = 1, λ = 0 and mask 0, so every fixed-size
// expression below leaves them untouched. The dynamics multipliers follow from stationarity in
// x_k, π_{k−1} = (Hw + g + Cᵀλ)_x,k + A_kᵀπ_k, backward from k = N (computed from the
// unreduced quantities, which stay well scaled as t → 0); the dual residual is then the
// stationarity in v_k, (Hw + g + Cᵀλ)_v,k + B_kᵀπ_k.
void RiccatiQp::Residuals(double* rd_norm, double* rp_norm, double* mu) {
  *rd_norm = 0.0;
  *rp_norm = 0.0;
  double tl = 0.0;
  for (int k = N_; k >= 0; --k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    z.hwg.noalias() = s.H.lazyProduct(z.w);
    z.hwg += s.g;
    z.rd = z.hwg;
    z.rd.noalias() += s.C.transpose().lazyProduct(z.lambda);
    if (k < N_) {
      z.rd.head<kQpStateSize>().noalias() += s.A.transpose() * z.pi;
      z.rd.tail<kQpInputSize>().noalias() += s.B.transpose() * z.pi;
    }
    if (k > 0) work_[k - 1].pi = z.rd.head<kQpStateSize>();
    z.rd.head<kQpStateSize>().setZero();
    *rd_norm = std::max(*rd_norm, z.rd.cwiseAbs().maxCoeff());
    z.rp.noalias() = s.C.lazyProduct(z.w);
    z.rp += z.t - s.b;
    *rp_norm = std::max(*rp_norm, z.rp.cwiseAbs().maxCoeff());
    tl += z.t.dot(z.lambda);
  }
  *mu = tl;
}

bool RiccatiQp::Factor() {
  using Mx = Eigen::Matrix<double, kQpStateSize, kQpStateSize>;
  using Mvx = Eigen::Matrix<double, kQpInputSize, kQpStateSize>;
  QpStage::StageMatrix Ht;
  for (int k = N_; k >= 0; --k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    Ht = s.H;
    for (int r = 0; r < s.rows; ++r) {
      const double d = z.lambda(r) / z.t(r);
      for (int a = 0; a < z.nnz[r]; ++a) {
        const int i = z.nz[r][a];
        const double dci = d * s.C(r, i);
        for (int b = 0; b < z.nnz[r]; ++b) Ht(i, z.nz[r][b]) += dci * s.C(r, z.nz[r][b]);
      }
    }
    Mv Hvv = Ht.bottomRightCorner<kQpInputSize, kQpInputSize>();
    Mvx Hvx = Ht.bottomLeftCorner<kQpInputSize, kQpStateSize>();
    Mx Hxx = Ht.topLeftCorner<kQpStateSize, kQpStateSize>();
    if (k < N_) {
      const Mx& Pn = work_[k + 1].P;
      const Mx PA = Pn * s.A;
      if (z.single_input) {  // B = [b 0 0]: only the first input enters the dynamics
        const Eigen::Matrix<double, kQpStateSize, 1> Pb = Pn * s.B.col(0);
        Hvv(0, 0) += s.B.col(0).dot(Pb);
        Hvx.row(0).noalias() += Pb.transpose() * s.A;
      } else {
        const Eigen::Matrix<double, kQpStateSize, kQpInputSize> PB = Pn * s.B;
        Hvv.noalias() += s.B.transpose() * PB;
        Hvx.noalias() += s.B.transpose() * PA;
      }
      Hxx.noalias() += s.A.transpose() * PA;
    }
    // Rounding (barrier curvatures λ/t ≫ 1 late in the iteration) can leave H_vv slightly
    // indefinite: regularize by a growing multiple of its largest diagonal entry.
    const double scale = 1.0 + Hvv.diagonal().cwiseAbs().maxCoeff();
    for (double delta = 1e-12; !Cholesky(Hvv, &z.L); delta *= 100.0) {
      if (delta > 1e-2 || !std::isfinite(scale)) return false;
      Hvv.diagonal().array() += delta * scale;
    }
    // M = L⁻¹H_vx, K = −L⁻ᵀM, P = H_xx − MᵀM: the Schur complement as a difference with a Gram
    // matrix, which keeps P symmetric and accurate when H_vv is badly conditioned.
    Mvx M = Hvx;
    ForwardSubstitute(z.L, &M);
    z.K = -M;
    BackSubstitute(z.L, &z.K);
    z.P = Hxx;
    z.P.noalias() -= M.transpose() * M;
    z.P = 0.5 * (z.P + z.P.transpose()).eval();
  }
  return true;
}

void RiccatiQp::SolveLq() {
  Eigen::Matrix<double, kQpInputSize, 1> hv;
  Eigen::Matrix<double, kQpStateSize, 1> hx;
  for (int k = N_; k >= 0; --k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    hv = z.gt.tail<kQpInputSize>();
    hx = z.gt.head<kQpStateSize>();
    if (k < N_) {
      if (z.single_input) {
        hv(0) += s.B.col(0).dot(work_[k + 1].p);
      } else {
        hv.noalias() += s.B.transpose() * work_[k + 1].p;
      }
      hx.noalias() += s.A.transpose() * work_[k + 1].p;
    }
    z.kff = -hv;
    ForwardSubstitute(z.L, &z.kff);
    BackSubstitute(z.L, &z.kff);
    z.p = hx;
    z.p.noalias() += z.K.transpose() * hv;
  }
  Eigen::Matrix<double, kQpStateSize, 1> x = Eigen::Matrix<double, kQpStateSize, 1>::Zero();
  for (int k = 0; k <= N_; ++k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    z.dw.head<kQpStateSize>() = x;
    z.dw.tail<kQpInputSize>().noalias() = z.K * x;
    z.dw.tail<kQpInputSize>() += z.kff;
    if (k < N_) {
      Eigen::Matrix<double, kQpStateSize, 1> next = s.A * x;
      if (z.single_input) {
        next += s.B.col(0) * z.dw(kQpStateSize);
      } else {
        next.noalias() += s.B * z.dw.tail<kQpInputSize>();
      }
      x = next;
    }
  }
}

void RiccatiQp::Direction(double smu, bool affine) {
  // LQ gradient Hw + g + Cᵀ[(σμ − Δt_aff∘Δλ_aff)/t + (λ/t)∘r_p]; then Δt = −r_p − CΔw and
  // Δλ = (λ/t)∘(r_p + CΔw) − λ + (σμ − Δt_aff∘Δλ_aff)/t on the used rows.
  for (int k = 0; k <= N_; ++k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    RowVector target = z.mask * smu;
    if (!affine) target.array() -= z.dt_aff.array() * z.dlambda_aff.array();
    const RowVector corr = (target.array() / z.t.array() + z.lambda.array() / z.t.array() * z.rp.array()).matrix();
    z.gt = z.hwg;
    z.gt.noalias() += s.C.transpose().lazyProduct(corr);
  }
  SolveLq();
  for (int k = 0; k <= N_; ++k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    RowVector target = z.mask * smu;
    if (!affine) target.array() -= z.dt_aff.array() * z.dlambda_aff.array();
    RowVector cdw;
    cdw.noalias() = s.C.lazyProduct(z.dw);
    RowVector& dt = affine ? z.dt_aff : z.dt;
    RowVector& dl = affine ? z.dlambda_aff : z.dlambda;
    dt = -z.rp - cdw;
    dl = (z.lambda.array() / z.t.array() * (z.rp + cdw).array() - z.lambda.array() + target.array() / z.t.array())
             .matrix();
  }
}

double RiccatiQp::StepLength(bool affine, double tau) const {
  double alpha = 1.0;
  for (int k = 0; k <= N_; ++k) {
    const Work& z = work_[k];
    const auto& dt = affine ? z.dt_aff : z.dt;
    const auto& dl = affine ? z.dlambda_aff : z.dlambda;
    for (int r = 0; r < stages_[k].rows; ++r) {
      if (dt(r) < 0.0) alpha = std::min(alpha, -tau * z.t(r) / dt(r));
      if (dl(r) < 0.0) alpha = std::min(alpha, -tau * z.lambda(r) / dl(r));
    }
  }
  return alpha;
}

QpStatus RiccatiQp::Solve(double warm_start_floor, double distrust_floor) {
  const bool warm = warm_start_floor > 0.0 && solved_once_;
  double g_scale = 1.0;
  int m = 0;
  for (int k = 0; k <= N_; ++k) {
    Work& z = work_[k];
    QpStage& s = stages_[k];
    g_scale = std::max(g_scale, s.g.cwiseAbs().maxCoeff());
    z.w.setZero();
    z.dt_aff.setZero();
    z.dlambda_aff.setZero();
    z.single_input = s.B.rightCols<kQpInputSize - 1>().isZero(0.0);
    for (int r = 0; r < kQpMaxRows; ++r) {
      const bool used = r < s.rows;
      if (!used) {
        s.C.row(r).setZero();
        s.b(r) = 1.0;
      }
      z.mask(r) = used ? 1.0 : 0.0;
      z.nnz[r] = 0;
      for (int j = 0; j < kQpStageSize; ++j) {
        if (used && s.C(r, j) != 0.0) z.nz[r][z.nnz[r]++] = j;
      }
      if (!used) {
        z.t(r) = 1.0;
        z.lambda(r) = 0.0;
      } else if (warm && z.rows == s.rows) {
        z.t(r) = std::max(s.b(r), warm_start_floor);
        z.lambda(r) = std::max(z.lambda(r), warm_start_floor);
      } else {
        z.t(r) = std::max(s.b(r), 1.0);
        z.lambda(r) = 1.0;
      }
    }
    z.rows = s.rows;
    m += s.rows;
  }
  const double tol = options_.tolerance;
  iterations_ = 0;
  solved_once_ = true;
  for (int it = 0;; ++it) {
    double rd = 0.0, rp = 0.0, tl = 0.0;
    Residuals(&rd, &rp, &tl);
    if (it == 0 && warm && distrust_floor > warm_start_floor && rd > g_scale) {
      for (int k = 0; k <= N_; ++k) {
        Work& z = work_[k];
        for (int r = 0; r < stages_[k].rows; ++r) {
          z.t(r) = std::max(z.t(r), distrust_floor);
          z.lambda(r) = std::max(z.lambda(r), distrust_floor);
        }
      }
      Residuals(&rd, &rp, &tl);
    }
    const double mu = m > 0 ? tl / m : 0.0;
    if (rd <= options_.dual_tolerance * g_scale && rp <= tol && mu <= tol) return QpStatus::kSolved;
    if (it >= options_.max_iterations) return QpStatus::kMaxIterations;
    ++iterations_;
    if (!Factor()) return it == 0 ? QpStatus::kFailed : QpStatus::kMaxIterations;

    // Predictor (affine scaling, σ = 0), then Mehrotra's centring σ = (μ_aff/μ)³.
    Direction(0.0, true);
    const double alpha_aff = StepLength(true, 1.0);
    double mu_aff = 0.0;
    for (int k = 0; k <= N_; ++k) {
      const Work& z = work_[k];
      mu_aff += ((z.t + alpha_aff * z.dt_aff).array() * (z.lambda + alpha_aff * z.dlambda_aff).array()).sum();
    }
    mu_aff = m > 0 ? mu_aff / m : 0.0;
    const double sigma = mu > 0.0 ? std::pow(std::min(1.0, mu_aff / mu), 3) : 0.0;

    // Corrector with the centring term and the second-order term Δt_aff ∘ Δλ_aff.
    Direction(sigma * mu, false);
    const double alpha = StepLength(false, std::clamp(1.0 - mu, 0.95, 0.9999));
    for (int k = 0; k <= N_; ++k) {
      Work& z = work_[k];
      z.w += alpha * z.dw;
      z.t += alpha * z.dt;
      z.lambda += alpha * z.dlambda;
    }
  }
}

}  // namespace clearance
