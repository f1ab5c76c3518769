#include "src/control/cec/cec_horizon_cost.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "src/base/interrupt.h"

namespace safetrack {
namespace {

// The symmetric square root S of a symmetric positive semidefinite W, with
// S S = W, so that |S e|^2 = e' W e.
Eigen::Matrix2d SymmetricSqrt(const Eigen::Matrix2d& weight) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(weight);
  const Eigen::Vector2d roots = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return solver.eigenvectors() * roots.asDiagonal() *
         solver.eigenvectors().transpose();
}

// The rounded hinge h(d) and its derivative h'(d) over the width eps:
//   h = 0 (d <= 0), d^2 / (2 eps) (0 < d < eps), d - eps / 2 (d >= eps).
struct Hinge {
  double value;
  double slope;
};
Hinge RoundedHinge(double violation, double eps) {
  if (violation <= 0) return {0.0, 0.0};
  if (violation < eps)
    return {violation * violation / (2 * eps), violation / eps};
  return {violation - 0.5 * eps, 1.0};
}

}  // namespace

CecHorizonCost::CecHorizonCost(const CecHorizonShape& shape)
    : horizon_(shape.horizon),
      rows_per_state_(4),
      dt_seconds_(shape.dt_seconds),
      sqrt_q_matrix_(SymmetricSqrt(shape.Q)),
      sqrt_q_(std::sqrt(shape.q)),
      sqrt_r_(SymmetricSqrt(shape.R)),
      obstacle_weight_(shape.obstacle_weight),
      wall_weight_(shape.wall_weight),
      smoothing_m_(shape.penalty_smoothing_m),
      lookahead_m_(shape.lookahead_m),
      limit_weight_(shape.limit_weight),
      world_(shape.world),
      margins_m_(shape.margins_m),
      state_scale_(horizon_),
      control_scale_(horizon_),
      references_(horizon_),
      reference_cos_(horizon_),
      reference_sin_(horizon_),
      poses_(horizon_ + 1),
      cos_(horizon_ + 1),
      sin_(horizon_ + 1) {
  margins_m_.resize(horizon_, 0.0);
  for (int s = 0; s < horizon_; ++s) {
    control_scale_[s] = std::sqrt(std::pow(shape.gamma, s));
    state_scale_[s] = std::sqrt(std::pow(shape.gamma, s + 1));
  }
  state_scale_[horizon_ - 1] = std::sqrt(shape.terminal_weight);
  // The inner limits, delta_i = limit_margin (upper_i - lower_i), kept
  // ordered.
  const Interval limits[2] = {shape.limits.v, shape.limits.w};
  for (int i = 0; i < 2; ++i) {
    const double delta =
        std::min(shape.limit_margin, 0.5) * (limits[i].upper - limits[i].lower);
    inner_limits_[i] = {limits[i].lower + delta, limits[i].upper - delta};
  }
  set_num_residuals(horizon_ * (rows_per_state_ + 3));
  mutable_parameter_block_sizes()->push_back(2 * horizon_);
}

void CecHorizonCost::SetStage(const Pose& start, const Pose* references) {
  start_ = start;
  std::copy(references, references + horizon_, references_.begin());
  for (int s = 0; s < horizon_; ++s) {
    reference_cos_[s] = std::cos(references[s].theta_radians);
    reference_sin_[s] = std::sin(references[s].theta_radians);
  }
}

void CecHorizonCost::Rollout(const double* controls, Pose* poses) const {
  Pose pose = start_;
  for (int s = 0; s < horizon_; ++s) {
    pose = EulerStep(pose, {controls[2 * s], controls[2 * s + 1]}, dt_seconds_);
    poses[s] = pose;
  }
}

bool CecHorizonCost::Evaluate(double const* const* parameters,
                              double* residuals, double** jacobians) const {
  return EvaluateControls(parameters[0], residuals,
                          jacobians != nullptr ? jacobians[0] : nullptr,
                          JacobianLayout::kRowMajor);
}

void CecHorizonCost::Prepare(const double* u) const {
  // The Euler steps of Rollout (EulerStep, to the bit), keeping each
  // heading's cosine and sine for the Jacobian and the look-ahead point.
  poses_[0] = start_;
  for (int s = 0; s <= horizon_; ++s) {
    const Pose& x = poses_[s];
    cos_[s] = std::cos(x.theta_radians);
    sin_[s] = std::sin(x.theta_radians);
    if (s == horizon_) break;
    const double v = u[2 * s];
    poses_[s + 1] = {x.x + dt_seconds_ * (cos_[s] * v),
                     x.y + dt_seconds_ * (sin_[s] * v),
                     x.theta_radians + dt_seconds_ * u[2 * s + 1]};
  }
}

void CecHorizonCost::StateRows(int s, double* residuals,
                               Eigen::Vector3d* gradients) const {
  const Pose& x = poses_[s];
  const Pose& r = references_[s - 1];
  const double c = state_scale_[s - 1];
  const double margin = margins_m_[s - 1] + margin_offset_m_;

  // Tracking: c S_Q (p - r).
  const Eigen::Vector2d error(x.x - r.x, x.y - r.y);
  const Eigen::Vector2d tracking = c * (sqrt_q_matrix_ * error);
  residuals[0] = tracking.x();
  residuals[1] = tracking.y();
  gradients[0] = {c * sqrt_q_matrix_(0, 0), c * sqrt_q_matrix_(0, 1), 0.0};
  gradients[1] = {c * sqrt_q_matrix_(1, 0), c * sqrt_q_matrix_(1, 1), 0.0};

  // Heading: c sqrt(q) (1 - cos(theta - alpha)), with
  //   cos(theta - alpha) = cos theta cos alpha + sin theta sin alpha,
  //   sin(theta - alpha) = sin theta cos alpha - cos theta sin alpha.
  const double cos_alpha = reference_cos_[s - 1];
  const double sin_alpha = reference_sin_[s - 1];
  const double cos_heading = cos_[s] * cos_alpha + sin_[s] * sin_alpha;
  const double sin_heading = sin_[s] * cos_alpha - cos_[s] * sin_alpha;
  residuals[2] = c * sqrt_q_ * (1.0 - cos_heading);
  gradients[2] = {0.0, 0.0, c * sqrt_q_ * sin_heading};

  // Free space: sqrt(sum_i w_i h(d_i)^2) over the violations d_i of the
  // obstacles, d_i = r_i + m - |p - c_i|, and of the four walls; its
  // gradient is sum_i w_i h(d_i) h'(d_i) grad d_i over the residual.
  double squared = 0.0;
  double gx = 0.0;
  double gy = 0.0;
  double gtheta = 0.0;
  auto add = [&](double weight, double violation, double dx, double dy,
                 double dtheta) {
    const Hinge hinge = RoundedHinge(violation, smoothing_m_);
    if (hinge.value == 0.0) return;
    squared += weight * hinge.value * hinge.value;
    gx += weight * hinge.value * hinge.slope * dx;
    gy += weight * hinge.value * hinge.slope * dy;
    gtheta += weight * hinge.value * hinge.slope * dtheta;
  };
  // The look-ahead point a = p + l (cos theta, sin theta), with
  // da/dtheta = l (-sin theta, cos theta).
  const double obstacle_weight = penalty_scale_ * obstacle_weight_;
  const double ahead_dx = lookahead_m_ * cos_[s];
  const double ahead_dy = lookahead_m_ * sin_[s];
  for (const CircleObstacle& obstacle : world_.obstacles) {
    const double dx = x.x - obstacle.center_x;
    const double dy = x.y - obstacle.center_y;
    const double distance = std::sqrt(dx * dx + dy * dy);
    // grad |p - c| = (p - c) / |p - c|; at the center any unit vector.
    const double nx = distance > 0 ? dx / distance : 1.0;
    const double ny = distance > 0 ? dy / distance : 0.0;
    add(obstacle_weight, obstacle.radius + margin - distance, -nx, -ny, 0.0);
    if (lookahead_m_ <= 0) continue;
    const double ax = dx + ahead_dx;
    const double ay = dy + ahead_dy;
    const double ahead = std::sqrt(ax * ax + ay * ay);
    const double mx = ahead > 0 ? ax / ahead : 1.0;
    const double my = ahead > 0 ? ay / ahead : 0.0;
    add(obstacle_weight, obstacle.radius + margin - ahead, -mx, -my,
        mx * ahead_dy - my * ahead_dx);
  }
  const double wall_weight = penalty_scale_ * wall_weight_;
  add(wall_weight, world_.x_limits.lower + margin - x.x, -1.0, 0.0, 0.0);
  add(wall_weight, x.x - (world_.x_limits.upper - margin), 1.0, 0.0, 0.0);
  add(wall_weight, world_.y_limits.lower + margin - x.y, 0.0, -1.0, 0.0);
  add(wall_weight, x.y - (world_.y_limits.upper - margin), 0.0, 1.0, 0.0);
  const double penalty = std::sqrt(squared);
  residuals[3] = penalty;
  gradients[3] = penalty > 0.0 ? Eigen::Vector3d(gx / penalty, gy / penalty,
                                                 gtheta / penalty)
                               : Eigen::Vector3d::Zero();
}

void CecHorizonCost::ControlRows(int s, const double* u, double* residuals,
                                 Eigen::Vector2d* limit_gradient) const {
  const Eigen::Vector2d control(u[2 * s], u[2 * s + 1]);
  const Eigen::Vector2d effort = control_scale_[s] * (sqrt_r_ * control);
  residuals[0] = effort.x();
  residuals[1] = effort.y();
  double squared = 0.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  for (int i = 0; i < 2; ++i) {
    const double value = u[2 * s + i];
    const double above = value - inner_limits_[i].upper;
    const double below = inner_limits_[i].lower - value;
    if (above > 0) {
      squared += limit_weight_ * above * above;
      gradient[i] += limit_weight_ * above;
    } else if (below > 0) {
      squared += limit_weight_ * below * below;
      gradient[i] -= limit_weight_ * below;
    }
  }
  const double limit = std::sqrt(squared);
  residuals[2] = limit;
  *limit_gradient =
      limit > 0.0 ? Eigen::Vector2d(gradient / limit) : Eigen::Vector2d::Zero();
}

bool CecHorizonCost::AllFinite(const double* residuals) const {
  for (int i = 0; i < num_residuals(); ++i) {
    if (!std::isfinite(residuals[i])) return false;
  }
  return true;
}

bool CecHorizonCost::EvaluateControls(const double* u, double* residuals,
                                      double* jacobian,
                                      JacobianLayout layout) const {
  const int columns = 2 * horizon_;
  const int rows = num_residuals();
  // Element (row, column) of the Jacobian in either layout.
  const int row_stride = layout == JacobianLayout::kRowMajor ? columns : 1;
  const int column_stride = layout == JacobianLayout::kRowMajor ? 1 : rows;
  auto at = [&](int row, int column) -> double& {
    return jacobian[row * row_stride + column * column_stride];
  };
  Prepare(u);
  if (jacobian != nullptr) std::fill(jacobian, jacobian + rows * columns, 0.0);

  // Writes row `row` of the Jacobian from the residual's gradient g with
  // respect to the state x_s, through the rollout sensitivities above.
  auto chain = [&](int row, int s, const Eigen::Vector3d& g) {
    const Pose& x_s = poses_[s];
    for (int j = 0; j < s; ++j) {
      const Pose& x_next = poses_[j + 1];
      at(row, 2 * j) = dt_seconds_ * (g.x() * cos_[j] + g.y() * sin_[j]);
      at(row, 2 * j + 1) = dt_seconds_ * (-g.x() * (x_s.y - x_next.y) +
                                          g.y() * (x_s.x - x_next.x) + g.z());
    }
  };

  Eigen::Vector3d gradients[4];
  for (int s = 1; s <= horizon_; ++s) {
    const int row = (s - 1) * rows_per_state_;
    StateRows(s, residuals + row, gradients);
    if (jacobian == nullptr) continue;
    for (int i = 0; i < rows_per_state_; ++i) {
      // A penalty row at rest has a zero gradient; its row stays zero.
      if (i < 3 || residuals[row + i] > 0.0) chain(row + i, s, gradients[i]);
    }
  }

  // Effort gamma^{s/2} S_R u_s (a constant Jacobian block), then the
  // inner limits sqrt(w_lim sum_i h(d_i)^2) over d_i = u_i - (upper_i -
  // delta_i) and (lower_i + delta_i) - u_i.
  const int effort_row = horizon_ * rows_per_state_;
  for (int s = 0; s < horizon_; ++s) {
    const int row = effort_row + 3 * s;
    Eigen::Vector2d limit_gradient;
    ControlRows(s, u, residuals + row, &limit_gradient);
    if (jacobian == nullptr) continue;
    for (int i = 0; i < 2; ++i) {
      for (int k = 0; k < 2; ++k) {
        at(row + i, 2 * s + k) = control_scale_[s] * sqrt_r_(i, k);
      }
      at(row + 2, 2 * s + i) = limit_gradient[i];
    }
  }
  return AllFinite(residuals);
}

bool CecHorizonCost::EvaluateNormal(const double* u, double* residuals,
                                    Eigen::MatrixXd* normal,
                                    Eigen::VectorXd* gradient) const {
  const int n = 2 * horizon_;
  normal->resize(n, n);
  gradient->resize(n);
  Prepare(u);
  const double dt2 = dt_seconds_ * dt_seconds_;
  const Pose& x_0 = poses_[0];
  // The suffix sums over s > m of H_s, H_s k_s, k_s' H_s k_s, h_s and
  // h_s' k_s (see the header), updated as m falls from T - 1 to 0.
  Eigen::Matrix3d sum_h = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum_hk = Eigen::Vector3d::Zero();
  double sum_khk = 0.0;
  Eigen::Vector3d sum_g = Eigen::Vector3d::Zero();
  double sum_gk = 0.0;
  Eigen::Vector3d gradients[4];
  for (int m = horizon_ - 1; m >= 0; --m) {
    const int s = m + 1;
    double* rows = residuals + m * rows_per_state_;
    StateRows(s, rows, gradients);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int i = 0; i < rows_per_state_; ++i) {
      // A penalty row at rest (zero, with a zero gradient) adds nothing.
      if (i == 3 && rows[i] == 0.0) continue;
      h.noalias() += gradients[i] * gradients[i].transpose();
      g += rows[i] * gradients[i];
    }
    const Eigen::Vector3d k(-(poses_[s].y - x_0.y), poses_[s].x - x_0.x, 1.0);
    const Eigen::Vector3d hk = h * k;
    sum_h += h;
    sum_hk += hk;
    sum_khk += k.dot(hk);
    sum_g += g;
    sum_gk += g.dot(k);

    // Column pairs (a, b) = (m, b), b <= m, whose rows all have s > m.
    const Eigen::Vector3d c_a(cos_[m], sin_[m], 0.0);
    const Eigen::Vector3d b_a(poses_[s].y - x_0.y, -(poses_[s].x - x_0.x), 0.0);
    (*gradient)[2 * m] = dt_seconds_ * c_a.dot(sum_g);
    (*gradient)[2 * m + 1] = dt_seconds_ * (sum_gk + b_a.dot(sum_g));
    const double b_a_hk = b_a.dot(sum_hk);
    for (int b = 0; b <= m; ++b) {
      const Eigen::Vector3d c_b(cos_[b], sin_[b], 0.0);
      const Eigen::Vector3d b_b(poses_[b + 1].y - x_0.y,
                                -(poses_[b + 1].x - x_0.x), 0.0);
      const Eigen::Vector3d hc_b = sum_h * c_b;
      const Eigen::Vector3d hb_b = sum_h * b_b;
      const double vv = dt2 * c_a.dot(hc_b);
      const double vw = dt2 * (c_a.dot(sum_hk) + c_a.dot(hb_b));
      const double wv = dt2 * (sum_hk.dot(c_b) + b_a.dot(hc_b));
      const double ww =
          dt2 * (sum_khk + b_a_hk + sum_hk.dot(b_b) + b_a.dot(hb_b));
      (*normal)(2 * m, 2 * b) = (*normal)(2 * b, 2 * m) = vv;
      (*normal)(2 * m, 2 * b + 1) = (*normal)(2 * b + 1, 2 * m) = vw;
      (*normal)(2 * m + 1, 2 * b) = (*normal)(2 * b, 2 * m + 1) = wv;
      (*normal)(2 * m + 1, 2 * b + 1) = (*normal)(2 * b + 1, 2 * m + 1) = ww;
    }
  }

  // The effort rows add gamma^s R on the diagonal blocks (S_R S_R = R),
  // the inner-limit rows, when active, their rank-one block.
  const int effort_row = horizon_ * rows_per_state_;
  for (int s = 0; s < horizon_; ++s) {
    double* rows = residuals + effort_row + 3 * s;
    Eigen::Vector2d limit_gradient;
    ControlRows(s, u, rows, &limit_gradient);
    const double scale = control_scale_[s];
    const Eigen::Matrix2d effort_jacobian = scale * sqrt_r_;
    const Eigen::Vector2d effort(rows[0], rows[1]);
    Eigen::Matrix2d block = effort_jacobian.transpose() * effort_jacobian;
    Eigen::Vector2d g = effort_jacobian.transpose() * effort;
    if (rows[2] > 0.0) {
      block += limit_gradient * limit_gradient.transpose();
      g += rows[2] * limit_gradient;
    }
    normal->block<2, 2>(2 * s, 2 * s) += block;
    gradient->segment<2>(2 * s) += g;
  }
  return AllFinite(residuals);
}

CecSineControlCost::CecSineControlCost(const CecHorizonCost* cost,
                                       const ControlLimits& limits)
    : cost_(cost),
      mid_(2 * cost->horizon()),
      half_(2 * cost->horizon()),
      controls_(2 * cost->horizon()),
      slope_(2 * cost->horizon()) {
  for (int s = 0; s < cost->horizon(); ++s) {
    mid_[2 * s] = 0.5 * (limits.v.lower + limits.v.upper);
    half_[2 * s] = 0.5 * (limits.v.upper - limits.v.lower);
    mid_[2 * s + 1] = 0.5 * (limits.w.lower + limits.w.upper);
    half_[2 * s + 1] = 0.5 * (limits.w.upper - limits.w.lower);
  }
  limit_mid_ = mid_;
  limit_half_ = half_;
}

void CecSineControlCost::PinControl(int i, double value) {
  mid_[i] = value;
  half_[i] = 0.0;
}

void CecSineControlCost::ReleaseControl(int i) {
  mid_[i] = limit_mid_[i];
  half_[i] = limit_half_[i];
}

void CecSineControlCost::ToUnbounded(const double* u, double* z) const {
  for (std::size_t i = 0; i < mid_.size(); ++i) {
    const double ratio = half_[i] > 0 ? (u[i] - mid_[i]) / half_[i] : 0.0;
    z[i] = std::asin(std::clamp(ratio, -1.0 + kInset, 1.0 - kInset));
  }
}

void CecSineControlCost::ToControls(const double* z, double* u) const {
  for (std::size_t i = 0; i < mid_.size(); ++i) {
    // Clamped as sin may round a hair past +-1 times half.
    u[i] = std::clamp(mid_[i] + half_[i] * std::sin(z[i]), mid_[i] - half_[i],
                      mid_[i] + half_[i]);
  }
}

void CecSineControlCost::SetDeadline(Clock::time_point deadline,
                                     int* iteration_cap) {
  deadline_ = deadline;
  iteration_cap_ = iteration_cap;
  budget_spent_ = false;
}

void CecSineControlCost::CheckDeadline() const {
  // Ctrl-C ends the solve as a spent budget does; the simulator then stops
  // at the end of the step.
  if (iteration_cap_ != nullptr && !budget_spent_ &&
      (Clock::now() > deadline_ || InterruptRequested())) {
    *iteration_cap_ = 0;
    budget_spent_ = true;
  }
}

bool CecSineControlCost::EvaluateNormal(const double* z, double* residuals,
                                        Eigen::MatrixXd* normal,
                                        Eigen::VectorXd* gradient) const {
  CheckDeadline();
  const int n = NumParameters();
  for (int i = 0; i < n; ++i) {
    // As ToControls, with the slope half_i cos(z_i) from the same angle.
    controls_[i] = std::clamp(mid_[i] + half_[i] * std::sin(z[i]),
                              mid_[i] - half_[i], mid_[i] + half_[i]);
    slope_[i] = half_[i] * std::cos(z[i]);
  }
  if (!cost_->EvaluateNormal(controls_.data(), residuals, normal, gradient)) {
    return false;
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) (*normal)(i, j) *= slope_[i] * slope_[j];
    (*gradient)[j] *= slope_[j];
  }
  return true;
}

bool CecSineControlCost::operator()(const double* z, double* residuals,
                                    double* jacobian) const {
  CheckDeadline();
  ToControls(z, controls_.data());
  if (!cost_->EvaluateControls(controls_.data(), residuals, jacobian,
                               CecHorizonCost::JacobianLayout::kColumnMajor)) {
    return false;
  }
  if (jacobian != nullptr) {
    const int rows = NumResiduals();
    for (std::size_t i = 0; i < mid_.size(); ++i) {
      const double slope = half_[i] * std::cos(z[i]);
      double* column = jacobian + i * rows;
      for (int r = 0; r < rows; ++r) column[r] *= slope;
    }
  }
  return true;
}

}  // namespace safetrack
