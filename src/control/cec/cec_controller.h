// The receding-horizon certainty-equivalent controller (CEC). At every step
// it sets the noise to zero and solves, from the measured pose x_tau,
//
//   min over u_tau ... u_{tau+T-1} of  Q_T(e_{tau+T})
//       + sum_{t=tau}^{tau+T-1} gamma^{t-tau} (p~_t' Q p~_t
//                                  + q (1 - cos theta~_t)^2 + u_t' R u_t)
//
// with Q_T(e) = terminal_weight (p~' Q p~ + q (1 - cos theta~)^2), the
// control limits as hard bounds and the obstacles and arena walls as soft
// penalties (CecHorizonCost), as a nonlinear least-squares problem (by
// default with CecLevenbergMarquardt on the normal equations; TinySolver and
// ceres::Solve remain selectable, see CecSolver); it applies the first
// control and repeats. The penalties start at a margin
// that grows with the look-ahead s as the position noise does,
//
//   m_s = margin + margin_sigma_multiple * sigma_p * sqrt(min(s, S)),
//
// S = margin_growth_steps,
//
// so the noisy robot, not only its plan, keeps clear. Far from the
// reference the penalty weights grow as (d / penalty_distance)^2 with the
// tracking cost; a plan that still runs deep into the margin is solved
// again from detours round the obstacle in its way and, while it stays that
// deep, with heavier penalties (CecOptions::detour_trigger), so that plans
// respect the free space wherever a plan that does exists; the simulator's
// safety filter (safety_filter.h) guards the applied control on top of it.
// The solve is warm
// started from the previous plan shifted by one step and bounded by an
// iteration and time budget; whatever the solver returns, the control is finite
// and inside the limits and the outcome is reported as a SolverStatus.
#ifndef SAFETRACK_SRC_CONTROL_CEC_CEC_CONTROLLER_H_
#define SAFETRACK_SRC_CONTROL_CEC_CEC_CONTROLLER_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "src/base/name_table.h"
#include "src/model/unicycle.h"
#include "src/model/world.h"
#include "src/sim/controller.h"

namespace safetrack {

// How the horizon problem is solved. kTinySolver: ceres::TinySolver
// (Levenberg-Marquardt over a fixed-size dense problem, no ceres::Problem)
// on the sine reparametrization of the controls (CecSineControlCost), which
// keeps the bounds hard. kNormalLm: the same algorithm on the same
// reparametrization (CecLevenbergMarquardt), fed the normal equations built
// from the Jacobian's structure instead of the dense Jacobian: the same
// iterates up to rounding, several times faster at long horizons.
// kProblem: ceres::Solve on a reused ceres::Problem with the bounds as Ceres
// parameter bounds.
enum class CecSolver { kTinySolver, kNormalLm, kProblem };
inline constexpr NameTable<CecSolver, 3> kCecSolverNames{{
    {CecSolver::kNormalLm, "normal_lm"},
    {CecSolver::kTinySolver, "tiny_solver"},
    {CecSolver::kProblem, "problem"},
}};
inline std::string_view ToString(CecSolver solver) {
  return NameOf(kCecSolverNames, solver);
}

// The [cec] scenario keys; the defaults equal assets/scenarios/pr3.toml.
struct CecOptions {
  CecSolver solver = CecSolver::kNormalLm;
  int horizon = 10;  // T, steps
  double gamma = 0.95;
  Eigen::Matrix2d Q = 100.0 * Eigen::Matrix2d::Identity();
  double q = 5.0;
  Eigen::Matrix2d R = 0.1 * Eigen::Matrix2d::Identity();
  double terminal_weight = 3.0;      // times the stage tracking weights
  double obstacle_weight = 10000.0;  // per m^2 of violation
  double wall_weight = 10000.0;      // per m^2 of violation
  double margin_m = 0.04;
  double margin_sigma_multiple = 3.0;
  // The margin stops growing after this many steps: the plan is re-solved
  // every step, so far states need less room than the noise would add up
  // to; 1 keeps it constant at margin + k sigma_p.
  int margin_growth_steps = 1;
  double penalty_smoothing_m = 0.02;  // rounding width of the hinge
  // The obstacle penalty also keeps the point this far ahead of the robot
  // (along its heading) out, so the robot never faces a close obstacle.
  double obstacle_lookahead_m = 0.05;
  // A penalty on controls within limit_margin (a fraction of the range) of
  // their limits, so the optimum rarely rests on the hard bounds.
  double limit_weight = 1000.0;
  double limit_margin = 0.02;
  int max_iterations = 10;
  // Converged when an iteration lowers the cost by less than this fraction;
  // the next step refines the plan anyway.
  double function_tolerance = 1e-3;
  // A wall-clock limit per solve, off (0) by default: a budget that binds
  // makes the result depend on the machine's load, so the default bounds
  // each solve by max_iterations alone and runs are deterministic (same
  // seed, same trajectory). Set it for hard real-time use.
  double time_budget_us = 0.0;
  // When a solved plan reaches deeper into the margin than this fraction
  // of m_1, the controller also solves from two detour guesses (passing the
  // first obstacle in the way on either side) and keeps the cheapest plan;
  // while the plan still reaches that deep it is solved again with the
  // penalties 10, 100 and 1000 times heavier (the factor
  // carries to the next step and relaxes tenfold per step once plans keep
  // to the margin). A large value (1e9) turns both off.
  double detour_trigger = 0.5;
  // Farther than this from the reference, the obstacle and wall weights
  // grow as (distance / penalty_distance)^2, as the tracking cost does, so
  // that a far reference does not pull the plan through the margin.
  double penalty_distance_m = 0.5;
  // Added to every m_s when the robot is farther than 2 penalty_distance
  // from the reference, growing linearly from 0 at penalty_distance.
  double recovery_margin_m = 0.06;
  // The longest a step may take by WorstCaseStepSeconds when no
  // time_budget_us bounds it: a horizon and iteration cap that could take
  // longer are refused before the run starts (CheckStepCost).
  double max_step_seconds = 10.0;

  // Checks ranges the TOML reader does not (for options built in code).
  bool IsValid(std::string* error) const;
  // Whether a step stays within max_step_seconds (always, with a time
  // budget). Checked once all keys are set, as it depends on several.
  bool CheckStepCost(std::string* error) const;
};

// The most solves one step makes: the plan, a first step turned in place,
// two detours in each of kPenaltyRounds + 1 rounds, a solve with heavier
// penalties in each round but the last, and the pursuit guess.
inline constexpr int kMaxCecSolvesPerStep = 14;

// The measured cost of one solver iteration at `horizon` steps on the
// two-core machine of docs/performance.md: dense normal equations of 2T
// unknowns, so a T^3 and a T^2 term (normal_lm 44 ms at T = 500;
// tiny_solver and problem about 9 and 13 times that).
double CecIterationSeconds(CecSolver solver, int horizon);
// The longest one step can take without a time budget: every solve a step
// may make running max_iterations iterations.
double WorstCaseStepSeconds(const CecOptions& options);

// What the controller plans with besides its options.
struct CecModel {
  double dt_seconds = 0.5;
  ControlLimits limits;
  World world;
  // Per-step standard deviation of the position noise (0 without noise).
  double position_sigma_m = 0.04;
};

class CecController final : public Controller {
 public:
  // `options` must be valid (IsValid).
  CecController(const CecOptions& options, const CecModel& model);
  ~CecController() override;

  std::string_view name() const override {
    return ToString(ControllerKind::kCec);
  }
  std::unique_ptr<ControllerWorkspace> MakeWorkspace() const override;
  // The recorded plan becomes the warm start (a plan of another horizon is
  // ignored: the next step starts afresh).
  void RestorePlan(const std::vector<Control>& plan_controls,
                   ControllerWorkspace* workspace) const override;
  void Compute(const ControlRequest& request, ControllerWorkspace* workspace,
               ControlDecision* decision) const override;

 private:
  struct SolverSettings;
  static constexpr int kPenaltyRounds = 3;
  static constexpr double kMaxPenaltyScale = 1000.0;

  // The whole solve of one step from the warm start in the workspace: the
  // penalty scale, the solve, the first-step rule and ImprovePlan.
  SolverStatus SolvePlan(const ControlRequest& request,
                         std::chrono::steady_clock::time_point start,
                         ControllerWorkspace* workspace, int* iterations) const;
  // Solves from the workspace's controls and leaves the result there,
  // clamped to the limits if finite; adds the iterations it took.
  SolverStatus Solve(std::chrono::steady_clock::time_point start,
                     ControllerWorkspace* workspace, int* iterations) const;
  // The detour and exact-penalty rounds (CecOptions::detour_trigger) on the
  // solved plan in the workspace.
  void ImprovePlan(const Pose& pose,
                   std::chrono::steady_clock::time_point start,
                   ControllerWorkspace* workspace, SolverStatus* status,
                   int* iterations) const;

  CecOptions options_;
  CecModel model_;
  std::vector<double> margins_m_;  // m_s, s = 1 ... T
  std::unique_ptr<SolverSettings> settings_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_CEC_CEC_CONTROLLER_H_
