#include "cec_horizon_cost.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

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
      poses_(horizon_ + 1),
      cos_(horizon_),
      sin_(horizon_) {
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
  poses_[0] = start_;
  Rollout(u, &poses_[1]);
  if (jacobian != nullptr) {
    std::fill(jacobian, jacobian + rows * columns, 0.0);
    for (int j = 0; j < horizon_; ++j) {
      cos_[j] = std::cos(poses_[j].theta_radians);
      sin_[j] = std::sin(poses_[j].theta_radians);
    }
  }

  // Writes row `row` of the Jacobian from the residual's gradient g with
  // respect to the state x_s, through the rollout sensitivities above.
  auto chain = [&](int row, int s, double gx, double gy, double gtheta) {
    const Pose& x_s = poses_[s];
    for (int j = 0; j < s; ++j) {
      const Pose& x_next = poses_[j + 1];
      at(row, 2 * j) = dt_seconds_ * (gx * cos_[j] + gy * sin_[j]);
      at(row, 2 * j + 1) = dt_seconds_ * (-gx * (x_s.y - x_next.y) +
                                          gy * (x_s.x - x_next.x) + gtheta);
    }
  };

  for (int s = 1; s <= horizon_; ++s) {
    const Pose& x = poses_[s];
    const Pose& r = references_[s - 1];
    const double c = state_scale_[s - 1];
    const double margin = margins_m_[s - 1];
    int row = (s - 1) * rows_per_state_;

    // Tracking: c S_Q (p - r).
    const Eigen::Vector2d error(x.x - r.x, x.y - r.y);
    const Eigen::Vector2d tracking = c * (sqrt_q_matrix_ * error);
    residuals[row] = tracking.x();
    residuals[row + 1] = tracking.y();
    if (jacobian != nullptr) {
      chain(row, s, c * sqrt_q_matrix_(0, 0), c * sqrt_q_matrix_(0, 1), 0.0);
      chain(row + 1, s, c * sqrt_q_matrix_(1, 0), c * sqrt_q_matrix_(1, 1),
            0.0);
    }
    row += 2;

    // Heading: c sqrt(q) (1 - cos(theta - alpha)).
    const double heading = x.theta_radians - r.theta_radians;
    residuals[row] = c * sqrt_q_ * (1.0 - std::cos(heading));
    if (jacobian != nullptr) {
      chain(row, s, 0.0, 0.0, c * sqrt_q_ * std::sin(heading));
    }
    ++row;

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
    const double ahead_dx = lookahead_m_ * std::cos(x.theta_radians);
    const double ahead_dy = lookahead_m_ * std::sin(x.theta_radians);
    for (const CircleObstacle& obstacle : world_.obstacles) {
      const double dx = x.x - obstacle.center_x;
      const double dy = x.y - obstacle.center_y;
      const double distance = std::sqrt(dx * dx + dy * dy);
      // grad |p - c| = (p - c) / |p - c|; at the center any unit vector.
      const double nx = distance > 0 ? dx / distance : 1.0;
      const double ny = distance > 0 ? dy / distance : 0.0;
      add(obstacle_weight_, obstacle.radius + margin - distance, -nx, -ny, 0.0);
      if (lookahead_m_ <= 0) continue;
      const double ax = dx + ahead_dx;
      const double ay = dy + ahead_dy;
      const double ahead = std::sqrt(ax * ax + ay * ay);
      const double mx = ahead > 0 ? ax / ahead : 1.0;
      const double my = ahead > 0 ? ay / ahead : 0.0;
      add(obstacle_weight_, obstacle.radius + margin - ahead, -mx, -my,
          mx * ahead_dy - my * ahead_dx);
    }
    add(wall_weight_, world_.x_limits.lower + margin - x.x, -1.0, 0.0, 0.0);
    add(wall_weight_, x.x - (world_.x_limits.upper - margin), 1.0, 0.0, 0.0);
    add(wall_weight_, world_.y_limits.lower + margin - x.y, 0.0, -1.0, 0.0);
    add(wall_weight_, x.y - (world_.y_limits.upper - margin), 0.0, 1.0, 0.0);
    const double penalty = std::sqrt(squared);
    residuals[row] = penalty;
    if (jacobian != nullptr && penalty > 0.0) {
      chain(row, s, gx / penalty, gy / penalty, gtheta / penalty);
    }
  }

  // Effort gamma^{s/2} S_R u_s (a constant Jacobian block), then the
  // inner limits sqrt(w_lim sum_i h(d_i)^2) over d_i = u_i - (upper_i -
  // delta_i) and (lower_i + delta_i) - u_i.
  const int effort_row = horizon_ * rows_per_state_;
  for (int s = 0; s < horizon_; ++s) {
    const Eigen::Vector2d control(u[2 * s], u[2 * s + 1]);
    const Eigen::Vector2d effort = control_scale_[s] * (sqrt_r_ * control);
    const int row = effort_row + 3 * s;
    residuals[row] = effort.x();
    residuals[row + 1] = effort.y();
    if (jacobian != nullptr) {
      for (int i = 0; i < 2; ++i) {
        for (int k = 0; k < 2; ++k) {
          at(row + i, 2 * s + k) = control_scale_[s] * sqrt_r_(i, k);
        }
      }
    }
    double squared = 0.0;
    double gradient[2] = {0.0, 0.0};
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
    residuals[row + 2] = limit;
    if (jacobian != nullptr && limit > 0.0) {
      at(row + 2, 2 * s) = gradient[0] / limit;
      at(row + 2, 2 * s + 1) = gradient[1] / limit;
    }
  }
  for (int i = 0; i < rows; ++i) {
    if (!std::isfinite(residuals[i])) return false;
  }
  return true;
}

CecSineControlCost::CecSineControlCost(const CecHorizonCost* cost,
                                       const ControlLimits& limits)
    : cost_(cost),
      mid_(2 * cost->horizon()),
      half_(2 * cost->horizon()),
      controls_(2 * cost->horizon()) {
  for (int s = 0; s < cost->horizon(); ++s) {
    mid_[2 * s] = 0.5 * (limits.v.lower + limits.v.upper);
    half_[2 * s] = 0.5 * (limits.v.upper - limits.v.lower);
    mid_[2 * s + 1] = 0.5 * (limits.w.lower + limits.w.upper);
    half_[2 * s + 1] = 0.5 * (limits.w.upper - limits.w.lower);
  }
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

bool CecSineControlCost::operator()(const double* z, double* residuals,
                                    double* jacobian) const {
  if (iteration_cap_ != nullptr && !budget_spent_ && Clock::now() > deadline_) {
    *iteration_cap_ = 0;
    budget_spent_ = true;
  }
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
