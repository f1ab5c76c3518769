#include "src/control/cec/cec_controller.h"

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <ceres/tiny_solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/base/angles.h"
#include "src/base/interrupt.h"
#include "src/base/number_format.h"
#include "src/control/cec/cec_horizon_cost.h"
#include "src/control/cec/cec_levenberg_marquardt.h"

namespace safetrack {

// Ctrl-C reaches a long ceres::Solve between its iterations (the other
// solvers see it in the cost's deadline check).
class InterruptCallback final : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary&) override {
    return InterruptRequested() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
};

struct CecController::SolverSettings {
  ceres::Solver::Options solver;
  ceres::Problem::Options problem;
  InterruptCallback interrupt;
};

namespace {

// The per-run state: the cost function, the solvers for it (the
// normal-equation LM or a TinySolver over the reparametrized controls, or a
// reusable ceres::Problem over one bounded parameter block), the warm start
// and the buffers the step fills.
// Levenberg-Marquardt damping keeps the normal matrix positive definite, so
// the Cholesky factorization (cheaper than TinySolver's default LDLT) fits.
using CecTinySolver =
    ceres::TinySolver<CecSineControlCost, Eigen::LLT<Eigen::MatrixXd>>;
using CecNormalLm = CecLevenbergMarquardt<CecSineControlCost>;

class CecWorkspace final : public ControllerWorkspace {
 public:
  CecWorkspace(const CecHorizonShape& shape, const ControlLimits& limits,
               CecSolver solver, const ceres::Problem::Options& problem_options)
      : cost(shape),
        sine_cost(&cost, limits),
        normal_lm(2 * shape.horizon, cost.num_residuals()),
        controls(2 * shape.horizon, 0.0),
        previous(2 * shape.horizon, 0.0),
        margins_m(shape.margins_m),
        unbounded(2 * shape.horizon),
        residuals(cost.num_residuals()),
        references(shape.horizon),
        poses(shape.horizon),
        limits(limits) {
    if (solver != CecSolver::kProblem) return;
    problem.emplace(problem_options);
    problem->AddResidualBlock(&cost, nullptr, controls.data());
    for (int s = 0; s < shape.horizon; ++s) {
      problem->SetParameterLowerBound(controls.data(), 2 * s, limits.v.lower);
      problem->SetParameterUpperBound(controls.data(), 2 * s, limits.v.upper);
      problem->SetParameterLowerBound(controls.data(), 2 * s + 1,
                                      limits.w.lower);
      problem->SetParameterUpperBound(controls.data(), 2 * s + 1,
                                      limits.w.upper);
    }
  }

  CecHorizonCost cost;  // not owned by `problem`
  CecSineControlCost sine_cost;
  CecTinySolver tiny;
  CecNormalLm normal_lm;
  std::optional<ceres::Problem> problem;  // for CecSolver::kProblem
  ceres::Solver::Summary summary;
  std::vector<double> controls;  // the plan being solved for
  std::vector<double> previous;  // the last accepted plan
  std::vector<double> best;      // the cheapest plan among the candidates
  bool has_previous = false;
  double penalty_scale = 1.0;     // the exact-penalty rounds' factor
  std::vector<double> margins_m;  // this step's m_s, recovery margin included
  Eigen::VectorXd unbounded;      // z, for the TinySolver
  std::vector<double> residuals;  // scratch for cost evaluations
  std::vector<Pose> references;   // (r_s, alpha_s), s = 1 ... T
  std::vector<Pose> poses;        // the plan x_1 ... x_T
  ControlLimits limits;
};

// A first guess without a previous plan: the reference's own speed and turn
// rate between consecutive steps,
//   v_s = |r_{s+1} - r_s| / dt,  w_s = wrap(alpha_{s+1} - alpha_s) / dt,
// from the current pose for s = 0.
void FeedForwardGuess(const Pose& start, const std::vector<Pose>& references,
                      double dt_seconds, std::vector<double>* controls) {
  Pose from = start;
  for (std::size_t s = 0; s < references.size(); ++s) {
    const Pose& to = references[s];
    (*controls)[2 * s] = std::hypot(to.x - from.x, to.y - from.y) / dt_seconds;
    (*controls)[2 * s + 1] =
        WrapToPi(to.theta_radians - from.theta_radians) / dt_seconds;
    from = to;
  }
}

void ClampControls(const ControlLimits& limits, std::vector<double>* controls) {
  for (std::size_t s = 0; 2 * s < controls->size(); ++s) {
    double& v = (*controls)[2 * s];
    double& w = (*controls)[2 * s + 1];
    v = std::isfinite(v) ? limits.v.Clamp(v) : limits.v.Clamp(0.0);
    w = std::isfinite(w) ? limits.w.Clamp(w) : limits.w.Clamp(0.0);
  }
}

// The limits pulled in by `fraction` of each range: a guess for the solve
// starts there, not on a bound, where the sine reparametrization's
// gradient vanishes and a step may carry the control round to the far side.
ControlLimits Inside(const ControlLimits& limits, double fraction) {
  const double v = fraction * (limits.v.upper - limits.v.lower);
  const double w = fraction * (limits.w.upper - limits.w.lower);
  return {{limits.v.lower + v, limits.v.upper - v},
          {limits.w.lower + w, limits.w.upper - w}};
}

// Half the squared residual norm of w->controls (Ceres' cost); NaN if
// the cost function fails there.
double Cost(CecWorkspace* w) {
  if (!w->cost.EvaluateControls(w->controls.data(), w->residuals.data(),
                                nullptr,
                                CecHorizonCost::JacobianLayout::kRowMajor)) {
    return std::nan("");
  }
  double sum = 0.0;
  for (double r : w->residuals) sum += r * r;
  return 0.5 * sum;
}

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(),
                     [](double value) { return std::isfinite(value); });
}

SolverStatus StatusOf(const ceres::Solver::Summary& summary,
                      int max_iterations) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return SolverStatus::kConverged;
    case ceres::NO_CONVERGENCE:
      return summary.num_successful_steps + summary.num_unsuccessful_steps >=
                     max_iterations
                 ? SolverStatus::kMaxIterations
                 : SolverStatus::kTimeBudget;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      break;
  }
  return SolverStatus::kFailed;
}

// Solves from w->controls with the TinySolver and leaves the result there.
// When a solve must stop: never unless a time budget is set.
CecSineControlCost::Clock::time_point SolveDeadline(
    const CecOptions& options, std::chrono::steady_clock::time_point start) {
  if (options.time_budget_us <= 0) {
    return CecSineControlCost::Clock::time_point::max();
  }
  return start + std::chrono::microseconds(
                     static_cast<std::int64_t>(options.time_budget_us));
}

// The relative function tolerance becomes TinySolver's absolute one on the
// cost change, 2 (cost_old - cost_new) < 2 tol cost_0, with cost_0 the warm
// start's cost.
SolverStatus SolveWithTinySolver(const CecOptions& options, double cost_0,
                                 std::chrono::steady_clock::time_point start,
                                 CecWorkspace* w, int* iterations) {
  CecTinySolver& tiny = w->tiny;
  // TinySolver's cap counts the evaluation before the first step.
  tiny.options.max_num_iterations = options.max_iterations + 1;
  tiny.options.function_tolerance = 2 * options.function_tolerance * cost_0;
  tiny.options.gradient_tolerance = 1e-10;
  tiny.options.parameter_tolerance = 1e-8;
  w->sine_cost.SetDeadline(SolveDeadline(options, start),
                           &tiny.options.max_num_iterations);
  w->sine_cost.ToUnbounded(w->controls.data(), w->unbounded.data());
  const auto& summary = tiny.Solve(w->sine_cost, &w->unbounded);
  const bool capped = summary.status == CecTinySolver::HIT_MAX_ITERATIONS;
  *iterations = capped ? summary.iterations - 1 : summary.iterations;
  if (!w->unbounded.allFinite()) return SolverStatus::kFailed;
  w->sine_cost.ToControls(w->unbounded.data(), w->controls.data());
  if (w->sine_cost.budget_spent()) return SolverStatus::kTimeBudget;
  return capped ? SolverStatus::kMaxIterations : SolverStatus::kConverged;
}

// The same with CecLevenbergMarquardt, whose cap counts LM steps only.
SolverStatus SolveWithNormalLm(const CecOptions& options, double cost_0,
                               std::chrono::steady_clock::time_point start,
                               CecWorkspace* w, int* iterations) {
  CecNormalLm& lm = w->normal_lm;
  lm.options.max_iterations = options.max_iterations;
  lm.options.function_tolerance = 2 * options.function_tolerance * cost_0;
  lm.options.gradient_tolerance = 1e-10;
  lm.options.parameter_tolerance = 1e-8;
  w->sine_cost.SetDeadline(SolveDeadline(options, start),
                           &lm.options.max_iterations);
  w->sine_cost.ToUnbounded(w->controls.data(), w->unbounded.data());
  const auto& summary = lm.Solve(w->sine_cost, &w->unbounded);
  *iterations = summary.iterations;
  if (!w->unbounded.allFinite()) return SolverStatus::kFailed;
  w->sine_cost.ToControls(w->unbounded.data(), w->controls.data());
  if (w->sine_cost.budget_spent()) return SolverStatus::kTimeBudget;
  return summary.status == CecNormalLm::Status::kMaxIterations
             ? SolverStatus::kMaxIterations
             : SolverStatus::kConverged;
}

// Where a plan comes closest to the free space's boundary: the smallest
// clearance of its poses, the deepest violation of the margins m_s, and the
// obstacle of the first pose inside its margin (-1 if none).
struct PlanCheck {
  double min_clearance_m = 0.0;
  double max_violation_m = 0.0;
  int obstacle = -1;
};
PlanCheck CheckPlan(const World& world, const std::vector<double>& margins_m,
                    const std::vector<Pose>& poses) {
  PlanCheck check;
  check.min_clearance_m = std::numeric_limits<double>::infinity();
  check.max_violation_m = -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < poses.size(); ++s) {
    const Pose& p = poses[s];
    const double clearance = world.Clearance(p.x, p.y);
    check.min_clearance_m = std::min(check.min_clearance_m, clearance);
    check.max_violation_m =
        std::max(check.max_violation_m, margins_m[s] - clearance);
    if (check.obstacle >= 0) continue;
    for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
      const CircleObstacle& o = world.obstacles[i];
      if (std::hypot(p.x - o.center_x, p.y - o.center_y) - o.radius <
          margins_m[s]) {
        check.obstacle = static_cast<int>(i);
        break;
      }
    }
  }
  return check;
}

// Whether the step from `pose` at speed v (one Euler step) enters an
// obstacle the robot is outside of or on the edge of: with e = p - c and d
// the heading, the segment s in [0, dt v] meets |e + s d| < r when the
// nearer root s_1 = gamma / (sqrt(beta^2 - gamma) - beta) of
// s^2 + 2 beta s + gamma, beta = d'e, gamma = |e|^2 - r^2, is shorter.
int FirstStepCuts(const World& world, const Pose& pose, double v,
                  double dt_seconds) {
  const double length = dt_seconds * v;
  if (!(length > 0)) return -1;
  const double dx = std::cos(pose.theta_radians);
  const double dy = std::sin(pose.theta_radians);
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const CircleObstacle& o = world.obstacles[i];
    const double ex = pose.x - o.center_x;
    const double ey = pose.y - o.center_y;
    const double gamma = ex * ex + ey * ey - o.radius * o.radius;
    const double beta = dx * ex + dy * ey;
    if (gamma < 0 || beta >= 0) continue;  // inside, or moving away
    const double discriminant = beta * beta - gamma;
    if (discriminant <= 0) continue;  // passes by
    if (gamma / (std::sqrt(discriminant) - beta) < length) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

// The turn rate towards the tangent of `obstacle` at the robot on the side
// of the goal, the shorter way round it: with n the outward normal and g
// the direction to the goal, the tangent n rotated by +90 degrees if
// n x g > 0, else by -90 degrees.
double TurnTowardsGoalSide(const Pose& pose, const Pose& goal,
                           const CircleObstacle& obstacle, double dt_seconds,
                           const ControlLimits& limits) {
  const double normal =
      std::atan2(pose.y - obstacle.center_y, pose.x - obstacle.center_x);
  const double nx = std::cos(normal), ny = std::sin(normal);
  const double cross = nx * (goal.y - pose.y) - ny * (goal.x - pose.x);
  const double tangent = normal + (cross > 0 ? M_PI / 2 : -M_PI / 2);
  return limits.w.Clamp(WrapToPi(tangent - pose.theta_radians) / dt_seconds);
}

// A pursuit: the controls that steer the robot to `waypoint` until it is
// level with it (along `waypoint.along`), then along the references, with
//   w = clamp(2 e),  v = clamp(min(|d| / dt, v_max) max(0, cos e)),
// e the heading error to the target and d the distance to it. Without a
// waypoint it pursues the references from the start: it turns in place
// until it faces them, then drives.
struct Waypoint {
  double x = 0.0, y = 0.0;
  double along_x = 1.0, along_y = 0.0;  // unit; passed once level with it
};
void PursuitGuess(const Pose& start, const std::vector<Pose>& references,
                  const std::optional<Waypoint>& waypoint, double dt_seconds,
                  const ControlLimits& limits, std::vector<double>* controls) {
  Pose pose = start;
  bool passed = !waypoint;
  for (std::size_t s = 0; s < references.size(); ++s) {
    passed = passed || (pose.x - waypoint->x) * waypoint->along_x +
                               (pose.y - waypoint->y) * waypoint->along_y >=
                           0;
    const double tx = passed ? references[s].x : waypoint->x;
    const double ty = passed ? references[s].y : waypoint->y;
    const double distance = std::hypot(tx - pose.x, ty - pose.y);
    const double error =
        WrapToPi(std::atan2(ty - pose.y, tx - pose.x) - pose.theta_radians);
    const Control u =
        limits.Clamp({std::min(distance / dt_seconds, limits.v.upper) *
                          std::max(0.0, std::cos(error)),
                      2.0 * error});
    (*controls)[2 * s] = u.v;
    (*controls)[2 * s + 1] = u.w_radians;
    pose = EulerStep(pose, u, dt_seconds);
  }
}

// A guess that passes `obstacle` on one side (side +1: to the left of the
// line from the robot to the horizon's last reference, -1: to the right):
// a pursuit of the waypoint
//   c + side (r + m + kDetourClearance) n,  n the left normal of that line.
constexpr double kDetourClearance = 0.15;  // m beyond the margin
void DetourGuess(const Pose& start, const std::vector<Pose>& references,
                 const CircleObstacle& obstacle, double side, double margin_m,
                 double dt_seconds, const ControlLimits& limits,
                 std::vector<double>* controls) {
  const Pose& goal = references.back();
  double lx = goal.x - start.x, ly = goal.y - start.y;
  const double length = std::hypot(lx, ly);
  if (length > 0) {
    lx /= length;
    ly /= length;
  } else {
    lx = std::cos(start.theta_radians);
    ly = std::sin(start.theta_radians);
  }
  const double reach = obstacle.radius + margin_m + kDetourClearance;
  PursuitGuess(start, references,
               Waypoint{obstacle.center_x - side * reach * ly,
                        obstacle.center_y + side * reach * lx, lx, ly},
               dt_seconds, limits, controls);
}

// The length of the planned path, sum_s v_s dt.
double PathLength(const std::vector<double>& controls, double dt_seconds) {
  double length = 0.0;
  for (std::size_t s = 0; s < controls.size(); s += 2) {
    length += controls[s] * dt_seconds;
  }
  return length;
}

// Holds the plan's first v at `value` for the following solves (the sine
// reparametrization's range, or Ceres bounds a hair apart: Ceres refuses
// equal bounds), and frees it again.
void SetFirstSpeed(double value, CecWorkspace* w) {
  w->sine_cost.PinControl(0, value);
  if (w->problem) {
    w->problem->SetParameterLowerBound(w->controls.data(), 0, value);
    w->problem->SetParameterUpperBound(w->controls.data(), 0, value + 1e-9);
  }
}
void ReleaseFirstSpeed(CecWorkspace* w) {
  w->sine_cost.ReleaseControl(0);
  if (w->problem) {
    w->problem->SetParameterLowerBound(w->controls.data(), 0,
                                       w->limits.v.lower);
    w->problem->SetParameterUpperBound(w->controls.data(), 0,
                                       w->limits.v.upper);
  }
}

}  // namespace

bool CecOptions::IsValid(std::string* error) const {
  // Each message is "key: expected ...", the scenario key first: the
  // scenario reader reports it at that key's line (scenario.cc).
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  auto positive_definite = [](const Eigen::Matrix2d& m) {
    const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    return m.allFinite() && m(0, 1) == m(1, 0) && m(0, 0) > 0 && det > 0;
  };
  if (horizon < 1 || horizon > 500) {
    return fail("horizon: expected an integer from 1 to 500");
  }
  if (!(gamma > 0 && gamma <= 1)) {
    return fail("gamma: expected a discount in (0, 1]");
  }
  if (!positive_definite(Q)) {
    return fail("Q: expected a symmetric positive definite weight");
  }
  if (!positive_definite(R)) {
    return fail("R: expected a symmetric positive definite weight");
  }
  const std::pair<const char*, double> non_negative[] = {
      {"q", q},
      {"terminal_weight", terminal_weight},
      {"obstacle_weight", obstacle_weight},
      {"wall_weight", wall_weight},
      {"margin", margin_m},
      {"margin_sigma_multiple", margin_sigma_multiple},
      {"penalty_smoothing", penalty_smoothing_m},
      {"obstacle_lookahead", obstacle_lookahead_m},
      {"limit_weight", limit_weight},
      {"time_budget_us", time_budget_us},
      {"detour_trigger", detour_trigger},
      {"recovery_margin", recovery_margin_m},
      {"max_step_seconds", max_step_seconds}};
  for (const auto& [key, value] : non_negative) {
    if (!(value >= 0 && std::isfinite(value))) {
      return fail(std::string(key) + ": expected a number >= 0");
    }
  }
  if (margin_growth_steps < 1 || margin_growth_steps > 500) {
    return fail("margin_growth_steps: expected an integer from 1 to 500");
  }
  if (!(limit_margin >= 0 && limit_margin < 0.5)) {
    return fail(
        "limit_margin: expected a fraction of the control range in [0, 0.5)");
  }
  if (max_iterations < 1 || max_iterations > 1000) {
    return fail("max_iterations: expected an integer from 1 to 1000");
  }
  if (!(function_tolerance > 0 && function_tolerance < 1)) {
    return fail("function_tolerance: expected a fraction in (0, 1)");
  }
  if (!(penalty_distance_m > 0 && std::isfinite(penalty_distance_m))) {
    return fail("penalty_distance: expected a distance > 0");
  }
  return true;
}

double CecIterationSeconds(CecSolver solver, int horizon) {
  const double t = horizon;
  const double normal_lm = 2.6e-10 * t * t * t + 4.5e-8 * t * t;
  switch (solver) {
    case CecSolver::kNormalLm:
      return normal_lm;
    case CecSolver::kTinySolver:
      return 9 * normal_lm;
    case CecSolver::kProblem:
      return 13 * normal_lm;
  }
  return 13 * normal_lm;
}

double WorstCaseStepSeconds(const CecOptions& options) {
  return kMaxCecSolvesPerStep * static_cast<double>(options.max_iterations) *
         CecIterationSeconds(options.solver, options.horizon);
}

bool CecOptions::CheckStepCost(std::string* error) const {
  if (time_budget_us > 0) return true;
  const double worst = WorstCaseStepSeconds(*this);
  if (worst <= max_step_seconds) return true;
  if (error != nullptr) {
    *error = "max_step_seconds: horizon " + std::to_string(horizon) +
             " with max_iterations " + std::to_string(max_iterations) +
             " (solver " + std::string(ToString(solver)) +
             ") could take up to " + FormatDuration(worst) + " a step (" +
             std::to_string(kMaxCecSolvesPerStep) + " solves of " +
             std::to_string(max_iterations) + " iterations at about " +
             FormatDuration(CecIterationSeconds(solver, horizon)) +
             " each on a two-core machine), more than max_step_seconds = " +
             FormatSignificant(max_step_seconds, 3) +
             "; lower horizon or max_iterations, set time_budget_us to hold "
             "each step to a wall-clock budget (results then depend on the "
             "machine's speed), or raise max_step_seconds";
  }
  return false;
}

CecController::CecController(const CecOptions& options, const CecModel& model)
    : options_(options),
      model_(model),
      settings_(std::make_unique<SolverSettings>()) {
  ceres::Solver::Options& solver = settings_->solver;
  // The normal equations of the small dense problem (2T unknowns) are
  // cheaper than its QR and accurate enough with Levenberg-Marquardt damping.
  solver.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver.dense_linear_algebra_library_type = ceres::EIGEN;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  solver.max_num_iterations = options.max_iterations;
  if (options.time_budget_us > 0) {
    solver.max_solver_time_in_seconds = options.time_budget_us * 1e-6;
  }
  solver.function_tolerance = options.function_tolerance;
  solver.callbacks.push_back(&settings_->interrupt);
  solver.gradient_tolerance = 1e-8;
  solver.parameter_tolerance = 1e-6;
  // m_s = margin + k sigma_p sqrt(min(s, S)).
  for (int s = 1; s <= options.horizon; ++s) {
    const int steps = std::min(s, options.margin_growth_steps);
    margins_m_.push_back(options.margin_m + options.margin_sigma_multiple *
                                                model.position_sigma_m *
                                                std::sqrt(steps));
  }
  ceres::Problem::Options& problem = settings_->problem;
  problem.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
}

CecController::~CecController() = default;

std::unique_ptr<ControllerWorkspace> CecController::MakeWorkspace() const {
  CecHorizonShape shape;
  shape.horizon = options_.horizon;
  shape.dt_seconds = model_.dt_seconds;
  shape.gamma = options_.gamma;
  shape.Q = options_.Q;
  shape.q = options_.q;
  shape.R = options_.R;
  shape.terminal_weight = options_.terminal_weight;
  shape.obstacle_weight = options_.obstacle_weight;
  shape.wall_weight = options_.wall_weight;
  shape.penalty_smoothing_m = options_.penalty_smoothing_m;
  shape.lookahead_m = options_.obstacle_lookahead_m;
  shape.limits = model_.limits;
  shape.limit_weight = options_.limit_weight;
  shape.limit_margin = options_.limit_margin;
  shape.world = model_.world;
  shape.margins_m = margins_m_;
  return std::make_unique<CecWorkspace>(shape, model_.limits, options_.solver,
                                        settings_->problem);
}

SolverStatus CecController::Solve(std::chrono::steady_clock::time_point start,
                                  ControllerWorkspace* workspace,
                                  int* iterations) const {
  auto* w = static_cast<CecWorkspace*>(workspace);
  // Interrupted: no more solves this step (the simulator stops after it).
  if (InterruptRequested()) return SolverStatus::kTimeBudget;
  const double cost_0 = Cost(w);
  int used = 0;
  SolverStatus status = SolverStatus::kFailed;
  if (!std::isfinite(cost_0)) {
    std::fill(w->controls.begin(), w->controls.end(), std::nan(""));
  } else if (options_.solver == CecSolver::kTinySolver) {
    status = SolveWithTinySolver(options_, cost_0, start, w, &used);
  } else if (options_.solver == CecSolver::kNormalLm) {
    status = SolveWithNormalLm(options_, cost_0, start, w, &used);
  } else {
    ceres::Solve(settings_->solver, &*w->problem, &w->summary);
    status = StatusOf(w->summary, options_.max_iterations);
    used = w->summary.num_successful_steps + w->summary.num_unsuccessful_steps;
  }
  *iterations += used;
  if (AllFinite(w->controls)) ClampControls(model_.limits, &w->controls);
  return status;
}

void CecController::ImprovePlan(const Pose& pose,
                                std::chrono::steady_clock::time_point start,
                                ControllerWorkspace* workspace,
                                SolverStatus* status, int* iterations) const {
  auto* w = static_cast<CecWorkspace*>(workspace);
  const std::vector<double>& margins_m = w->margins_m;
  const double trigger_m = options_.detour_trigger * margins_m.front();
  w->cost.Rollout(w->controls.data(), w->poses.data());
  PlanCheck check = CheckPlan(model_.world, margins_m, w->poses);
  double scale = w->penalty_scale;
  if (check.max_violation_m > trigger_m) {
    std::vector<double>& best = w->best;
    best = w->controls;
    // Detours: the plan runs deep into the margin, perhaps because the warm
    // start went the wrong way round an obstacle, or because the tracking
    // cost of a far reference outweighs the penalties. Solve from guesses
    // that pass the obstacle on either side too and keep the cheapest plan;
    // while the best still reaches that deep, make the penalties ten times
    // heavier and choose again (an exact penalty: heavy enough, the
    // penalized optimum is the constrained one).
    for (int round = 0; round <= kPenaltyRounds; ++round) {
      double best_cost = Cost(w);
      if (check.obstacle >= 0) {
        for (double side : {1.0, -1.0}) {
          DetourGuess(pose, w->references,
                      model_.world.obstacles[check.obstacle], side,
                      margins_m.front(), model_.dt_seconds, model_.limits,
                      &w->controls);
          ClampControls(Inside(model_.limits, options_.limit_margin),
                        &w->controls);
          const SolverStatus detour = Solve(start, w, iterations);
          const double cost = AllFinite(w->controls) ? Cost(w) : std::nan("");
          if (cost < best_cost) {
            best_cost = cost;
            best = w->controls;
            *status = detour;
          }
        }
        w->controls = best;
        w->cost.Rollout(w->controls.data(), w->poses.data());
        check = CheckPlan(model_.world, margins_m, w->poses);
      }
      if (check.max_violation_m <= trigger_m || scale >= kMaxPenaltyScale)
        break;
      scale *= 10.0;
      w->cost.SetPenaltyScale(scale);
      const SolverStatus heavier = Solve(start, w, iterations);
      if (!AllFinite(w->controls)) {
        w->controls = best;
        break;
      }
      best = w->controls;
      *status = heavier;
      w->cost.Rollout(w->controls.data(), w->poses.data());
      check = CheckPlan(model_.world, margins_m, w->poses);
    }
  }
  // The heavier penalty stays for the next step (its plan starts from this
  // one) and relaxes tenfold per step once plans keep to the margin again.
  w->penalty_scale =
      check.max_violation_m > trigger_m ? scale : std::max(1.0, scale / 10.0);
}

SolverStatus CecController::SolvePlan(
    const ControlRequest& request, std::chrono::steady_clock::time_point start,
    ControllerWorkspace* workspace, int* iterations) const {
  auto* w = static_cast<CecWorkspace*>(workspace);
  // Far from the reference the tracking cost grows as d^2, so the
  // penalties do too: they keep holding the plan out of the margin.
  const double distance_m =
      std::hypot(request.pose.x - request.reference_pose.x,
                 request.pose.y - request.reference_pose.y);
  const double far = std::max(1.0, distance_m / options_.penalty_distance_m);
  w->penalty_scale = std::max(w->penalty_scale, far * far);
  w->cost.SetPenaltyScale(w->penalty_scale);
  // Far from the reference the robot is making its way back, often past an
  // obstacle or along a wall; a wider margin there keeps it from standing
  // at the filter's edge, where one step of noise reaches the boundary.
  const double recovery_m =
      options_.recovery_margin_m * std::min(1.0, far - 1.0);
  for (std::size_t s = 0; s < margins_m_.size(); ++s) {
    w->margins_m[s] = margins_m_[s] + recovery_m;
  }
  w->cost.SetMarginOffset(recovery_m);
  SolverStatus status = Solve(start, w, iterations);
  // The penalties see only the ends of steps: a first step that cuts
  // through an obstacle the robot stands at is replaced by turning in place
  // and the rest planned from there.
  const int cut = AllFinite(w->controls)
                      ? FirstStepCuts(model_.world, request.pose,
                                      w->controls[0], model_.dt_seconds)
                      : -1;
  const bool pin = cut >= 0;
  if (pin) {
    const double stand = model_.limits.v.Clamp(0.0);
    SetFirstSpeed(stand, w);
    w->controls[0] = stand;
    w->controls[1] = TurnTowardsGoalSide(
        request.pose, w->references.back(), model_.world.obstacles[cut],
        model_.dt_seconds, Inside(model_.limits, options_.limit_margin));
    status = Solve(start, w, iterations);
  }
  if (AllFinite(w->controls)) {
    ImprovePlan(request.pose, start, w, &status, iterations);
  }
  if (pin) ReleaseFirstSpeed(w);
  // A plan that stays put while the reference is far is a local minimum
  // (facing a wall, every way forward costs penalty before it gains
  // tracking): solve from turning to the references and driving too.
  if (far > 2.0 && AllFinite(w->controls) &&
      PathLength(w->controls, model_.dt_seconds) <
          model_.limits.v.upper * model_.dt_seconds) {
    w->best = w->controls;
    const double stay_cost = Cost(w);
    PursuitGuess(request.pose, w->references, std::nullopt, model_.dt_seconds,
                 Inside(model_.limits, options_.limit_margin), &w->controls);
    const SolverStatus pursued = Solve(start, w, iterations);
    if (AllFinite(w->controls) && Cost(w) < stay_cost) {
      status = pursued;
    } else {
      w->controls = w->best;
    }
  }
  return status;
}

void CecController::Compute(const ControlRequest& request,
                            ControllerWorkspace* workspace,
                            ControlDecision* decision) const {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<ControllerWorkspace> own_workspace;
  auto* w = dynamic_cast<CecWorkspace*>(workspace);
  if (w == nullptr) {
    own_workspace = MakeWorkspace();
    w = static_cast<CecWorkspace*>(own_workspace.get());
  }
  const ControlLimits& limits = model_.limits;
  const Control standstill{limits.v.Clamp(0.0), limits.w.Clamp(0.0)};
  const int horizon = options_.horizon;

  bool finite_input = IsFinite(request.pose) && request.reference != nullptr;
  for (int s = 0; finite_input && s < horizon; ++s) {
    w->references[s] = request.reference->At(request.step + s + 1);
    finite_input = IsFinite(w->references[s]);
  }
  if (!finite_input) {
    decision->control = standstill;
    decision->status = SolverStatus::kNonFiniteInput;
    decision->iterations = 0;
    w->has_previous = false;
    return;
  }

  // Warm start: the previous plan shifted by one step, its last control
  // repeated; without one, the reference's feed-forward.
  if (w->has_previous) {
    std::copy(w->previous.begin() + 2, w->previous.end(), w->controls.begin());
    w->controls[2 * horizon - 2] = w->previous[2 * horizon - 2];
    w->controls[2 * horizon - 1] = w->previous[2 * horizon - 1];
  } else {
    FeedForwardGuess(request.pose, w->references, model_.dt_seconds,
                     &w->controls);
  }
  ClampControls(limits, &w->controls);
  const Control warm_start_first{w->controls[0], w->controls[1]};

  w->cost.SetStage(request.pose, w->references.data());
  decision->iterations = 0;
  const SolverStatus status =
      SolvePlan(request, start, w, &decision->iterations);

  if (!AllFinite(w->controls)) {
    // Nothing usable came back: fall back on the warm start's first control
    // and plan afresh next step.
    decision->control = warm_start_first;
    decision->status = SolverStatus::kFailed;
    w->has_previous = false;
    return;
  }
  // Bounds are hard in Ceres; clamping only guards against rounding.
  ClampControls(limits, &w->controls);
  w->previous = w->controls;
  w->has_previous = true;
  decision->control = {w->controls[0], w->controls[1]};
  decision->status = status;

  w->cost.Rollout(w->controls.data(), w->poses.data());
  decision->plan_poses.assign(w->poses.begin(), w->poses.end());
  decision->plan_controls.resize(horizon);
  for (int s = 0; s < horizon; ++s) {
    decision->plan_controls[s] = {w->controls[2 * s], w->controls[2 * s + 1]};
  }
}

void CecController::RestorePlan(const std::vector<Control>& plan_controls,
                                ControllerWorkspace* workspace) const {
  auto* w = static_cast<CecWorkspace*>(workspace);
  if (static_cast<int>(plan_controls.size()) != options_.horizon) {
    w->has_previous = false;
    return;
  }
  for (int s = 0; s < options_.horizon; ++s) {
    w->previous[2 * s] = plan_controls[s].v;
    w->previous[2 * s + 1] = plan_controls[s].w_radians;
  }
  w->has_previous = true;
}

}  // namespace safetrack
