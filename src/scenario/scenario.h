// A scenario is one whole experiment: time step and length, robot and
// limits, noise, free space, reference, controller and cost. Scenario files
// are TOML (a public format); a file may give only some keys and the rest
// come from the embedded default (assets/scenarios/pr3.toml, compiled in).
// Every value is validated when read; a bad value throws InputError naming
// the file, line and key.
#ifndef SAFETRACK_SRC_SCENARIO_SCENARIO_H_
#define SAFETRACK_SRC_SCENARIO_SCENARIO_H_

#include <array>
#include <cstdint>
#include <string>

#include "src/control/cec/cec_controller.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/control/p/p_controller.h"
#include "src/model/cost.h"
#include "src/model/noise.h"
#include "src/model/reference.h"
#include "src/model/unicycle.h"
#include "src/model/world.h"
#include "src/scenario/render_settings.h"
#include "src/sim/safety_filter.h"
#include "src/sim/simulator.h"

namespace safetrack {

// The CEC keys that count steps (horizon, margin_growth_steps) or that must
// grow as the step shrinks (obstacle_lookahead: turning away takes more
// steps, each with its own noise) are set by the default scenario for its
// own step. A scenario that changes time.dt and leaves them unset gets them
// scaled by default_dt / dt, so that they cover the same time: the horizon
// rounded to the nearest step count, the margin growth to at least 1. A key
// that a scenario file or --set gives is used as given.
struct StepScaledCecDefaults {
  double dt_seconds = 0.0;  // 0: nothing to scale (not a DefaultScenario)
  int horizon = 0;
  int margin_growth_steps = 0;
  double obstacle_lookahead_m = 0.0;
  bool horizon_given = false;
  bool margin_growth_steps_given = false;
  bool obstacle_lookahead_given = false;
};

struct Scenario {
  std::string name;
  double dt_seconds = 0.0;
  double duration_seconds = 0.0;
  Pose start;
  ControlLimits limits;
  NoiseKind noise = NoiseKind::kDefault;
  std::array<double, 3> sigma{};
  std::uint64_t seed = 0;
  World world;
  ReferenceConfig reference;
  ControllerKind controller = ControllerKind::kCec;
  PControllerOptions p;  // its limits are taken from `limits`
  CecOptions cec;
  StepScaledCecDefaults cec_step_defaults;
  GpiOptions gpi;
  SafetyOptions safety;
  StageCost cost;
  RenderSettings render;

  // Steps k = 0, 1, ... with k dt < duration, as the starter's loop counts.
  int steps() const;
};

// The embedded default scenario.
Scenario DefaultScenario();
// The text of the embedded default (equal to assets/scenarios/pr3.toml).
const std::string& DefaultScenarioText();

// Applies the keys of a TOML document to `scenario`; `source` names the
// document in errors. Paths in it are resolved against `base_folder`.
void ApplyScenarioToml(const std::string& text, const std::string& source,
                       const std::string& base_folder, Scenario* scenario);
// The default scenario with a file's keys applied.
Scenario LoadScenario(const std::string& path);
// A world alone (`render --world FILE`): a scenario file's [arena] and
// [[obstacle]] tables and nothing else. Without [arena] the world has no
// walls (World::None()'s), only its obstacles.
World LoadWorld(const std::string& path);
// Applies `section.key=value` assignments (`--set`); each value is TOML, or
// a bare word taken as a string (`--set reference.kind=circle`). They are
// read together, as one document: in any order (`reference.path` before
// `reference.kind`), a later assignment of a key replacing an earlier, and
// relative paths taken from the working directory.
void ApplyOverrides(const std::vector<std::string>& assignments,
                    Scenario* scenario);
void ApplyOverride(const std::string& assignment, Scenario* scenario);
// The most steps a scenario may run (its duration / dt).
inline constexpr int kMaxSteps = 1'000'000;
// Sets the number of steps (changes the duration to steps * dt).
void SetSteps(int steps, Scenario* scenario);

// The fully resolved scenario as TOML; reading it back gives the same
// scenario.
std::string FormatScenarioToml(const Scenario& scenario);

// The waypoints of a CSV reference as a waypoint file (x,y,theta, every
// number exact): what a run folder keeps as its own reference.csv.
std::string FormatWaypointsCsv(const std::vector<Pose>& waypoints);

// A file a run folder holds, by its name in the folder.
struct ScenarioFile {
  std::string name;
  std::string bytes;
};

// The files that let a run folder reproduce its scenario on its own: the
// resolved scenario.toml, and for a CSV reference its waypoints as
// reference.csv, which that scenario.toml's reference.path then names (so
// the folder runs, renders and replays wherever it is moved).
std::vector<ScenarioFile> RunScenarioFiles(const Scenario& scenario);

// The problem of the scenario's [gpi] section, reference, free space,
// limits, dt and noise (sigma is zero with the noise off). Throws
// InputError for invalid options.
GpiProblem MakeScenarioGpiProblem(const Scenario& scenario);

// The simulation the scenario describes, with its safety filter when
// SafetyFilterOn.
SimulationOptions MakeSimulationOptions(const Scenario& scenario);

// Whether the scenario's run filters controls ([safety] mode, with "auto"
// on for cec and gpi).
bool SafetyFilterOn(const Scenario& scenario);
// The per-step position noise the controllers' and the filter's margins
// allow for: the larger of sigma_x and sigma_y, 0 with the noise off.
double PositionSigma(const Scenario& scenario);

// The clearance the scenario's controller keeps round obstacles, for
// drawing (animation frames and figures): what is drawn is what is used,
// the CEC's margin at the next step, cec.margin + margin_sigma_multiple
// sigma_p (PositionSigma; later steps of its plan keep more); 0 for the
// controllers that keep none.
double DrawnMargin(const Scenario& scenario);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_SCENARIO_H_
