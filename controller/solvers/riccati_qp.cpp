#include "riccati_qp.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "../input_error.h"

namespace clearance {

void QpStage::AddRow(const Eigen::Matrix<double, 1, kQpStageSize>& c, double bound) {
  if (rows >= kQpMaxRows) return;
  C.row(rows) = c;
  b(rows) = bound;
  ++rows;
}

void RiccatiQpOptions::Validate() const {
  if (max_iterations < 1) {
    throw InputError(fmt::format("qp.max_iterations: must be >= 1, got {}", max_iterations));
  }
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
    throw InputError(fmt::format("qp.tolerance: must be finite and > 0, got {}", tolerance));
  }
}

RiccatiQp::RiccatiQp(const RiccatiQpOptions& options) : options_(options) { options_.Validate(); }

void RiccatiQp::Resize(int N) {
  if (N == N_) return;
  N_ = N;
  stages_.assign(N + 1, QpStage{});
  work_.assign(N + 1, Work{});
}

double RiccatiQp::Objective() const {
  double f = 0.0;
  for (int k = 0; k <= N_; ++k) {
    const auto& w = work_[k].w;
    f += 0.5 * w.dot(stages_[k].H * w) + stages_[k].g.dot(w);
  }
  return f;
}

void RiccatiQp::Residuals(double* rd_norm, double* rp_norm, double* mu, int* m) {
  *rd_norm = 0.0;
  *rp_norm = 0.0;
  double tl = 0.0;
  int rows = 0;
  for (int k = 0; k <= N_; ++k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    const int r = s.rows;
    z.rd.noalias() = s.H * z.w + s.g;
    if (r > 0) z.rd.noalias() += s.C.topRows(r).transpose() * z.lambda.head(r);
    if (k < N_) {
      z.rd.head<kQpStateSize>().noalias() += s.A.transpose() * z.pi;
      z.rd.tail<kQpInputSize>().noalias() += s.B.transpose() * z.pi;
    }
    if (k > 0) {
      z.rd.head<kQpStateSize>() -= work_[k - 1].pi;
    } else {
      z.rd.head<kQpStateSize>().setZero();  // x_0 is fixed
    }
    *rd_norm = std::max(*rd_norm, z.rd.cwiseAbs().maxCoeff());
    if (r > 0) {
      z.rp.head(r).noalias() = s.C.topRows(r) * z.w + z.t.head(r) - s.b.head(r);
      *rp_norm = std::max(*rp_norm, z.rp.head(r).cwiseAbs().maxCoeff());
      tl += z.t.head(r).dot(z.lambda.head(r));
    }
    rows += r;
  }
  *m = rows;
  *mu = rows > 0 ? tl / rows : 0.0;
}

bool RiccatiQp::Factor() {
  using Mx = Eigen::Matrix<double, kQpStateSize, kQpStateSize>;
  using Mvx = Eigen::Matrix<double, kQpInputSize, kQpStateSize>;
  using Mv = Eigen::Matrix<double, kQpInputSize, kQpInputSize>;
  QpStage::StageMatrix Ht;
  for (int k = N_; k >= 0; --k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    Ht = s.H;
    for (int r = 0; r < s.rows; ++r) {
      Ht.noalias() += (z.lambda(r) / z.t(r)) * s.C.row(r).transpose() * s.C.row(r);
    }
    Mv Hvv = Ht.bottomRightCorner<kQpInputSize, kQpInputSize>();
    Mvx Hvx = Ht.bottomLeftCorner<kQpInputSize, kQpStateSize>();
    Mx Hxx = Ht.topLeftCorner<kQpStateSize, kQpStateSize>();
    if (k < N_) {
      const Mx& Pn = work_[k + 1].P;
      const Mx PA = Pn * s.A;
      const Eigen::Matrix<double, kQpStateSize, kQpInputSize> PB = Pn * s.B;
      Hvv.noalias() += s.B.transpose() * PB;
      Hvx.noalias() += s.B.transpose() * PA;
      Hxx.noalias() += s.A.transpose() * PA;
    }
    z.Hvv.compute(Hvv);
    if (z.Hvv.info() != Eigen::Success) {
      Hvv.diagonal().array() += 1e-9 * (1.0 + Hvv.diagonal().cwiseAbs().maxCoeff());
      z.Hvv.compute(Hvv);
      if (z.Hvv.info() != Eigen::Success) return false;
    }
    z.K.noalias() = -z.Hvv.solve(Hvx);
    z.P = Hxx;
    z.P.noalias() += Hvx.transpose() * z.K;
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
      hv.noalias() += s.B.transpose() * work_[k + 1].p;
      hx.noalias() += s.A.transpose() * work_[k + 1].p;
    }
    z.kff = -z.Hvv.solve(hv);
    z.p = hx;
    z.p.noalias() += z.K.transpose() * hv;
  }
  Eigen::Matrix<double, kQpStateSize, 1> x = Eigen::Matrix<double, kQpStateSize, 1>::Zero();
  for (int k = 0; k <= N_; ++k) {
    const QpStage& s = stages_[k];
    Work& z = work_[k];
    z.dw.head<kQpStateSize>() = x;
    z.dw.tail<kQpInputSize>().noalias() = z.K * x + z.kff;
    if (k < N_) {
      const Eigen::Matrix<double, kQpStateSize, 1> next = s.A * x + s.B * z.dw.tail<kQpInputSize>();
      z.pi_new.noalias() = work_[k + 1].P * next + work_[k + 1].p;
      x = next;
    }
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

QpStatus RiccatiQp::Solve() {
  double g_scale = 1.0;
  for (int k = 0; k <= N_; ++k) {
    Work& z = work_[k];
    const QpStage& s = stages_[k];
    g_scale = std::max(g_scale, s.g.cwiseAbs().maxCoeff());
    z.w.setZero();
    z.pi.setZero();
    for (int r = 0; r < s.rows; ++r) {
      z.t(r) = std::max(s.b(r), 1.0);
      z.lambda(r) = 1.0;
    }
  }
  const double tol = options_.tolerance;
  iterations_ = 0;
  for (int it = 0;; ++it) {
    double rd = 0.0, rp = 0.0, mu = 0.0;
    int m = 0;
    Residuals(&rd, &rp, &mu, &m);
    if (rd <= tol * g_scale && rp <= tol && mu <= tol) return QpStatus::kSolved;
    if (it >= options_.max_iterations) return QpStatus::kMaxIterations;
    ++iterations_;
    if (!Factor()) return QpStatus::kFailed;

    // Predictor (affine scaling, σ = 0).
    for (int k = 0; k <= N_; ++k) {
      const QpStage& s = stages_[k];
      Work& z = work_[k];
      const int r = s.rows;
      z.gt.noalias() = s.H * z.w + s.g;
      if (r > 0) {
        RowVector scaled;
        scaled.head(r) = (z.lambda.head(r).array() / z.t.head(r).array() * z.rp.head(r).array()).matrix();
        z.gt.noalias() += s.C.topRows(r).transpose() * scaled.head(r);
      }
    }
    SolveLq();
    for (int k = 0; k <= N_; ++k) {
      const QpStage& s = stages_[k];
      Work& z = work_[k];
      const int r = s.rows;
      if (r == 0) continue;
      RowVector cdw;
      cdw.head(r).noalias() = s.C.topRows(r) * z.dw;
      z.dt_aff.head(r) = -z.rp.head(r) - cdw.head(r);
      z.dlambda_aff.head(r) =
          (z.lambda.head(r).array() / z.t.head(r).array() * (z.rp.head(r) + cdw.head(r)).array()).matrix() -
          z.lambda.head(r);
    }
    const double alpha_aff = StepLength(true, 1.0);
    double mu_aff = 0.0;
    for (int k = 0; k <= N_; ++k) {
      const Work& z = work_[k];
      const int r = stages_[k].rows;
      if (r == 0) continue;
      mu_aff += ((z.t.head(r) + alpha_aff * z.dt_aff.head(r)).array() *
                 (z.lambda.head(r) + alpha_aff * z.dlambda_aff.head(r)).array())
                    .sum();
    }
    mu_aff = m > 0 ? mu_aff / m : 0.0;
    const double sigma = mu > 0.0 ? std::pow(std::min(1.0, mu_aff / mu), 3) : 0.0;
    const double smu = sigma * mu;

    // Corrector: centring σμ and the second-order term Δt_aff ∘ Δλ_aff.
    for (int k = 0; k <= N_; ++k) {
      const QpStage& s = stages_[k];
      Work& z = work_[k];
      const int r = s.rows;
      z.gt.noalias() = s.H * z.w + s.g;
      if (r > 0) {
        RowVector corr;
        corr.head(r) = ((smu - z.dt_aff.head(r).array() * z.dlambda_aff.head(r).array()) / z.t.head(r).array() +
                        z.lambda.head(r).array() / z.t.head(r).array() * z.rp.head(r).array())
                           .matrix();
        z.gt.noalias() += s.C.topRows(r).transpose() * corr.head(r);
      }
    }
    SolveLq();
    for (int k = 0; k <= N_; ++k) {
      const QpStage& s = stages_[k];
      Work& z = work_[k];
      const int r = s.rows;
      if (r == 0) continue;
      RowVector cdw;
      cdw.head(r).noalias() = s.C.topRows(r) * z.dw;
      z.dt.head(r) = -z.rp.head(r) - cdw.head(r);
      z.dlambda.head(r) =
          (z.lambda.head(r).array() / z.t.head(r).array() * (z.rp.head(r) + cdw.head(r)).array() -
           z.lambda.head(r).array() +
           (smu - z.dt_aff.head(r).array() * z.dlambda_aff.head(r).array()) / z.t.head(r).array())
              .matrix();
    }
    const double alpha = StepLength(false, std::max(0.95, 1.0 - mu));
    for (int k = 0; k <= N_; ++k) {
      Work& z = work_[k];
      const int r = stages_[k].rows;
      z.w += alpha * z.dw;
      if (k < N_) z.pi += alpha * (z.pi_new - z.pi);
      if (r > 0) {
        z.t.head(r) += alpha * z.dt.head(r);
        z.lambda.head(r) += alpha * z.dlambda.head(r);
      }
    }
  }
}

}  // namespace clearance
