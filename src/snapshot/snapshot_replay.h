// Step-wise replay of a recorded closed loop (`safetrack snapshot replay`).
// A whole-run comparison of two closed loops amplifies a last-bit
// difference in one step (another compiler, another CPU's libm) through
// every later step of feedback: a 240-step CEC run moves by centimetres.
// The replay instead drives the controller and the model along the golden
// run's own states: at each step k the controller is asked for u_k at the
// golden state x_k, its workspace (warm starts, penalty factors) having
// seen the golden states x_0 ... x_{k-1} and nothing else (and its warm
// start set to the golden's recorded plan of step k - 1 when the record has
// plans: a planner that stops its solve early is otherwise sensitive, through
// its warm starts, to last-bit differences of earlier steps), and its request
// and applied control (clipped and filtered as the simulator does) are
// compared with the golden's; and the model's next state
// f(x_k, u_k) + w_k, with the golden's applied control and the same noise
// draw, is compared with the golden x_{k+1}. A change in the controller or
// the model shows at the first step where it matters, and nothing is
// amplified.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPLAY_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPLAY_H_

#include <string>
#include <vector>

#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"

namespace safetrack {

struct ReplayTolerances {
  // |golden - replayed| allowed for v (m/s) and w (rad/s), requested and
  // applied. The CEC ends its solve at a tolerance, so a last-bit change in
  // its arithmetic moves a control by far less than this; a 1 % change of
  // a cost weight moves it by more.
  double control = 1e-5;
  // For x, y (m) and theta (rad) of the model's next state: the model is
  // closed form, so only rounding separates two builds.
  double state = 1e-9;
};

// One quantity at one step: what the golden holds and what the replay made.
struct ReplayDeviation {
  int step = -1;  // -1: never compared
  std::string quantity;
  double golden = 0.0;
  double replayed = 0.0;
  double difference = 0.0;
};

struct ReplayResult {
  int steps = 0;  // steps replayed
  // Whether the controller's warm start at each step came from the golden's
  // recorded plan of the step before (plan.csv) rather than from the
  // replay's own previous step.
  bool restored_plans = false;
  // The first step where a quantity moved beyond its tolerance, in the
  // order controller (v_cmd, w_cmd, v, w) then model (x, y, theta).
  bool matched = true;
  ReplayDeviation first;
  // The largest difference of each quantity over the run (v_cmd, w_cmd, v,
  // w, x, y, theta), with its step.
  std::vector<ReplayDeviation> largest;
};

// Replays `golden` (a record of `scenario`: its rows from step 0, with
// their controls) under `scenario`'s controller and model, over the
// golden's steps. Throws InputError when the record cannot be replayed
// (fewer than two rows, rows that do not count up from 0).
ReplayResult ReplayRecord(const Scenario& scenario,
                          const TrajectoryRecord& golden,
                          const ReplayTolerances& tolerances);

// A short report: the verdict, the first mismatch, the largest deviations.
std::string FormatReplayReport(const ReplayResult& result,
                               const ReplayTolerances& tolerances,
                               const std::string& golden_name);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_REPLAY_H_
