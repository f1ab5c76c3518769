// The controller interface. A controller is configuration plus precomputed
// data and is const while it runs; whatever it must remember between steps
// (warm starts, scratch buffers) lives in a workspace it creates and the
// simulator owns, so one controller can drive many runs at once.
#ifndef SAFETRACK_SRC_SIM_CONTROLLER_H_
#define SAFETRACK_SRC_SIM_CONTROLLER_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/name_table.h"
#include "src/model/reference.h"
#include "src/model/unicycle.h"

namespace safetrack {

// What the controller's solver reported for one step. kOk is for controllers
// that do not iterate; the others come from iterative solvers.
enum class SolverStatus {
  kOk,
  kConverged,
  kMaxIterations,
  kTimeBudget,
  kFailed,
  kNonFiniteInput,
};
inline constexpr int kSolverStatusCount = 6;

std::string_view ToString(SolverStatus status);
// Parses a name written by ToString; returns false if it is not one.
bool ParseSolverStatus(std::string_view name, SolverStatus* status);

struct ControlRequest {
  int step = 0;
  double t_seconds = 0.0;
  Pose pose;                             // measured state x_k
  Pose reference_pose;                   // (r_k, alpha_k)
  const Reference* reference = nullptr;  // for look-ahead; never null
};

struct ControlDecision {
  Control control;  // requested; the simulator clips it to the limits
  SolverStatus status = SolverStatus::kOk;
  int iterations = 0;
  // The predicted plan, for controllers that have one: poses x_{k+1..k+T}
  // and controls u_{k..k+T-1}. Cleared by the simulator before each call.
  std::vector<Pose> plan_poses;
  std::vector<Control> plan_controls;
};

class ControllerWorkspace {
 public:
  virtual ~ControllerWorkspace() = default;
};

// The controllers safetrack builds ([controller] kind, --controller).
enum class ControllerKind { kP, kCec, kGpi };
inline constexpr NameTable<ControllerKind, 3> kControllerKindNames{{
    {ControllerKind::kP, "p"},
    {ControllerKind::kCec, "cec"},
    {ControllerKind::kGpi, "gpi"},
}};
inline std::string_view ToString(ControllerKind kind) {
  return NameOf(kControllerKindNames, kind);
}

class Controller {
 public:
  virtual ~Controller() = default;
  // The name used on the command line and in metrics (kControllerKindNames).
  virtual std::string_view name() const = 0;
  // Mutable per-run state; nullptr if the controller needs none.
  virtual std::unique_ptr<ControllerWorkspace> MakeWorkspace() const {
    return nullptr;
  }
  // Maps (step, state, reference) to a control. Must not throw and must
  // return finite values; `workspace` is what MakeWorkspace() returned.
  virtual void Compute(const ControlRequest& request,
                       ControllerWorkspace* workspace,
                       ControlDecision* decision) const = 0;
  // For a replay along a recorded run: makes the plan the workspace starts
  // the next step from (a planner's warm start) the one the record holds
  // for the step before, so that the replayed step does not depend on how
  // earlier replayed steps were computed. Controllers without a plan keep
  // their workspace as it is (the default).
  virtual void RestorePlan(const std::vector<Control>& plan_controls,
                           ControllerWorkspace* workspace) const {
    (void)plan_controls;
    (void)workspace;
  }
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SIM_CONTROLLER_H_
