// Builds the controller a scenario names.
#ifndef SAFETRACK_SRC_SCENARIO_CONTROLLERS_H_
#define SAFETRACK_SRC_SCENARIO_CONTROLLERS_H_

#include <memory>

#include "src/scenario/gpi_job.h"
#include "src/scenario/scenario.h"
#include "src/sim/controller.h"

namespace safetrack {

// The controller scenario.controller names; a gpi controller falls back on
// the scenario's CEC off its grid and takes its solution from `solutions`
// when given (else obtains it: ObtainGpiSolution).
std::unique_ptr<Controller> MakeController(const Scenario& scenario,
                                           GpiSolutions* solutions = nullptr);
// The scenario's [cec] controller, whatever controller.kind says.
std::unique_ptr<Controller> MakeCecController(const Scenario& scenario);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_CONTROLLERS_H_
