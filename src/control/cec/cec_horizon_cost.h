// The CEC controller's T-step problem as one Ceres cost function. Its only
// parameter block is the control sequence u = (v_0, w_0, ..., v_{T-1},
// w_{T-1}); from the current measured pose x_0 it rolls the noise-free Euler
// model out,
//
//   x_{s+1} = x_s + dt (cos(theta_s) v_s, sin(theta_s) v_s, w_s),
//
// and returns, for each predicted state s = 1 ... T, the residual rows
//
//   c_s S_Q (p_s - r_s)                     tracking, S_Q = Q^{1/2} (2 rows)
//   c_s sqrt(q) (1 - cos(theta_s - alpha_s))  heading                (1 row)
//   sqrt(sum_i w_i h(d_i)^2)                  free space             (1 row)
//
// where d_i = r_i + m_s - ||p_s - c_i|| for each obstacle i (w_i = w_obs),
// the same at the look-ahead point a_s = p_s + l (cos theta_s, sin theta_s)
// (so the robot does not face an obstacle it is close to: with v >= 0 it
// could only escape by first turning on the spot while the noise pushes it)
// and d_i = m_s - (distance to the wall) for each of the four arena walls
// (w_i = w_wall): one row carries all the penalties, whose squares add up
// to sum_i w_i h(d_i)^2, so the dense problem stays small (most rows would
// be zero), at the price of a coarser Gauss-Newton model when two
// constraints are active at once.
// with c_s = gamma^{s/2} for s < T and c_T = sqrt(terminal_weight), followed
// for s = 0 ... T-1 by
//
//   gamma^{s/2} S_R u_s                   effort, S_R = R^{1/2}      (2 rows)
//   sqrt(w_lim sum_i max(0, d_i)^2)       inner limits               (1 row)
//
// with d_i the amount by which v_s or w_s passes the limits pulled in by
// delta = limit_margin times their range, so that the squared norm (Ceres
// minimizes half of it) is the discounted receding-horizon cost plus the
// penalties. The limits themselves are hard Ceres bounds; Ceres enforces
// them by projecting its steps, which crawls when the unconstrained optimum
// lies outside, and the inner-limit penalty keeps that optimum inside. The
// penalty shape is a hinge rounded over a width eps:
//
//   h(d) = 0 for d <= 0,  d^2 / (2 eps) for 0 < d < eps,  d - eps/2 beyond,
//
// zero in free space beyond the margin m_s and growing linearly with the
// violation (quadratically in the cost). The Jacobian is analytic: with the
// rollout in hand, for j < s
//
//   dp_s/dv_j = dt (cos theta_j, sin theta_j)
//   dp_s/dw_j = dt (-(y_s - y_{j+1}), x_s - x_{j+1}),   dtheta_s/dw_j = dt
//
// and every derivative with j >= s is zero.
//
// The normal equations J'J and J'f (2T x 2T and 2T) also come straight from
// this structure, without forming J (EvaluateNormal). Each residual row at
// state s is g' S_s with g its gradient with respect to x_s and S_s = dx_s/du
// the 3 x 2T sensitivity, whose columns for j < s are
//
//   dx_s/dv_j = dt c_j,          c_j = (cos theta_j, sin theta_j, 0)
//   dx_s/dw_j = dt (k_s + b_j),  k_s = (-(y_s - y_0), x_s - x_0, 1),
//                                b_j = (y_{j+1} - y_0, -(x_{j+1} - x_0), 0)
//
// (positions taken relative to x_0 to keep the sums below well scaled). With
// H_s = sum of g g' and h_s = sum of f g over the rows at s (a penalty row at
// rest contributes nothing), the suffix sums over s > m
//
//   A_m = sum H_s,  B_m = sum H_s k_s,  C_m = sum k_s' H_s k_s,
//   a_m = sum h_s,  beta_m = sum h_s' k_s
//
// give, for a >= b, every entry in O(1):
//
//   J'J(v_a, v_b) = dt^2 c_a' A_a c_b
//   J'J(v_a, w_b) = dt^2 c_a' (B_a + A_a b_b)
//   J'J(w_a, v_b) = dt^2 (B_a + A_a b_a)' c_b
//   J'J(w_a, w_b) = dt^2 (C_a + b_a' B_a + B_a' b_b + b_a' A_a b_b)
//   J'f(v_a) = dt c_a' a_a,   J'f(w_a) = dt (beta_a + b_a' a_a),
//
// so the whole product costs O(T^2) rather than the dense 7T (2T)^2; the
// effort and inner-limit rows add 2 x 2 blocks on the diagonal.
#ifndef SAFETRACK_SRC_CONTROL_CEC_CEC_HORIZON_COST_H_
#define SAFETRACK_SRC_CONTROL_CEC_CEC_HORIZON_COST_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <chrono>
#include <vector>

#include "src/model/unicycle.h"
#include "src/model/world.h"

namespace safetrack {

// Everything about the horizon problem that stays fixed during a run.
struct CecHorizonShape {
  int horizon = 10;  // T
  double dt_seconds = 0.5;
  double gamma = 1.0;
  Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();
  double q = 0.0;
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  double terminal_weight = 1.0;
  double obstacle_weight = 0.0;
  double wall_weight = 0.0;
  double penalty_smoothing_m = 0.0;  // eps
  // l: the obstacle penalty also applies at a = p + l (cos theta, sin theta).
  double lookahead_m = 0.0;
  ControlLimits limits;
  double limit_weight = 0.0;  // w_lim
  double limit_margin = 0.0;  // delta as a fraction of each control's range
  World world;
  // m_s for s = 1 ... T; must have `horizon` entries.
  std::vector<double> margins_m;
};

class CecHorizonCost final : public ceres::CostFunction {
 public:
  explicit CecHorizonCost(const CecHorizonShape& shape);

  int horizon() const { return horizon_; }
  int rows_per_state() const { return rows_per_state_; }

  // The current pose x_0 and the references (r_s, alpha_s), s = 1 ... T
  // (`references` has T entries), for the following evaluations.
  void SetStage(const Pose& start, const Pose* references);

  // The predicted poses x_1 ... x_T of `controls` (2T values).
  void Rollout(const double* controls, Pose* poses) const;

  // Multiplies the obstacle and wall weights for the following evaluations
  // (1 restores them): the controller's exact-penalty rounds.
  void SetPenaltyScale(double scale) { penalty_scale_ = scale; }
  // Widens every margin m_s by `offset_m` for the following evaluations.
  void SetMarginOffset(double offset_m) { margin_offset_m_ = offset_m; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  // Evaluate for the controls `u` (2T values) with the Jacobian (null to
  // skip it) stored row- or column-major.
  enum class JacobianLayout { kRowMajor, kColumnMajor };
  bool EvaluateControls(const double* u, double* residuals, double* jacobian,
                        JacobianLayout layout) const;

  // The residuals at `u` and the normal equations J'J (`normal`, resized to
  // 2T x 2T) and J'f (`gradient`), assembled by the suffix sums above.
  // Returns false if a residual is not finite.
  bool EvaluateNormal(const double* u, double* residuals,
                      Eigen::MatrixXd* normal, Eigen::VectorXd* gradient) const;

 private:
  // Rolls `u` out into poses_ and fills cos_, sin_.
  void Prepare(const double* u) const;
  // The 4 rows of state s (1 ... T) of the last Prepare and their
  // gradients with respect to x_s (zero for a penalty at rest).
  void StateRows(int s, double* residuals, Eigen::Vector3d* gradients) const;
  // The 3 rows of control s (0 ... T-1) and the inner-limit row's gradient
  // with respect to u_s (zero at rest); the effort rows' is c_s S_R.
  void ControlRows(int s, const double* u, double* residuals,
                   Eigen::Vector2d* limit_gradient) const;
  bool AllFinite(const double* residuals) const;

  int horizon_;
  int rows_per_state_;
  double dt_seconds_;
  Eigen::Matrix2d sqrt_q_matrix_;  // S_Q
  double sqrt_q_;
  Eigen::Matrix2d sqrt_r_;  // S_R
  double obstacle_weight_;
  double wall_weight_;
  double penalty_scale_ = 1.0;
  double margin_offset_m_ = 0.0;
  double smoothing_m_;
  double lookahead_m_;
  double limit_weight_;
  Interval inner_limits_[2];  // v, w
  World world_;
  std::vector<double> margins_m_;
  std::vector<double> state_scale_;    // c_s, s = 1 ... T
  std::vector<double> control_scale_;  // gamma^{s/2}, s = 0 ... T-1
  Pose start_;
  std::vector<Pose> references_;
  std::vector<double> reference_cos_;  // cos alpha_s
  std::vector<double> reference_sin_;  // sin alpha_s
  // x_0 ... x_T of the last evaluation and cos / sin of their headings.
  mutable std::vector<Pose> poses_;
  mutable std::vector<double> cos_;
  mutable std::vector<double> sin_;
};

// The horizon cost over unbounded variables z, one per control, with
//
//   u_i = mid_i + half_i sin(z_i),  mid = (lower + upper) / 2,
//                                   half = (upper - lower) / 2,
//
// so that every z maps to controls inside the limits: the bounds stay hard
// without a constrained solver. By the chain rule the Jacobian's column i is
// the controls' column i times du_i/dz_i = half_i cos(z_i). This is the
// function ceres::TinySolver minimizes (it wants a column-major Jacobian).
// A deadline can end a solve early: an evaluation after it sets the
// solver's iteration cap, which the solver reads before each step, to zero.
class CecSineControlCost {
 public:
  using Scalar = double;
  enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = Eigen::Dynamic };
  using Clock = std::chrono::steady_clock;

  // `cost` must outlive this object.
  CecSineControlCost(const CecHorizonCost* cost, const ControlLimits& limits);

  int NumResiduals() const { return cost_->num_residuals(); }
  int NumParameters() const { return 2 * cost_->horizon(); }

  // z for the controls `u`, each first pulled inside its limits by
  // kInset of the half range so that cos(z) stays away from zero.
  static constexpr double kInset = 1e-3;
  void ToUnbounded(const double* u, double* z) const;
  void ToControls(const double* z, double* u) const;

  // Holds control i at `value` (within its limits) for the following
  // solves, or frees it again: its range becomes the single point.
  void PinControl(int i, double value);
  void ReleaseControl(int i);

  // From now on an evaluation later than `deadline` sets *iteration_cap to
  // zero and marks the budget spent.
  void SetDeadline(Clock::time_point deadline, int* iteration_cap);
  bool budget_spent() const { return budget_spent_; }

  bool operator()(const double* z, double* residuals, double* jacobian) const;

  // The residuals at z and the normal equations in z: with D = diag(half_i
  // cos z_i) and J'J, J'f those in u (CecHorizonCost::EvaluateNormal),
  //   Jz'Jz = D J'J D,  Jz'f = D J'f.
  // Checks the deadline as operator() does.
  bool EvaluateNormal(const double* z, double* residuals,
                      Eigen::MatrixXd* normal, Eigen::VectorXd* gradient) const;

 private:
  void CheckDeadline() const;

  const CecHorizonCost* cost_;
  std::vector<double> mid_;
  std::vector<double> half_;
  std::vector<double> limit_mid_;  // mid_ and half_ of the limits
  std::vector<double> limit_half_;
  mutable std::vector<double> controls_;
  mutable std::vector<double> slope_;  // du_i/dz_i
  Clock::time_point deadline_ = Clock::time_point::max();
  int* iteration_cap_ = nullptr;
  mutable bool budget_spent_ = false;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_CEC_CEC_HORIZON_COST_H_
