#include "src/scenario/controllers.h"

#include "src/base/input_error.h"
#include "src/control/cec/cec_controller.h"
#include "src/control/p/p_controller.h"
#include "src/scenario/gpi_job.h"

namespace safetrack {

std::unique_ptr<Controller> MakeController(const Scenario& scenario,
                                           GpiSolutions* solutions) {
  switch (scenario.controller) {
    case ControllerKind::kP: {
      PControllerOptions options = scenario.p;
      options.limits = scenario.limits;
      return std::make_unique<PController>(options);
    }
    case ControllerKind::kCec:
      return MakeCecController(scenario);
    case ControllerKind::kGpi:
      return MakeGpiController(scenario, MakeCecController(scenario),
                               solutions);
  }
  throw InputError("controller.kind: unknown controller");
}

std::unique_ptr<Controller> MakeCecController(const Scenario& scenario) {
  if (!scenario.world.polygons.empty()) {
    throw InputError(
        "obstacle: the cec controller (and the gpi controller, which falls "
        "back on it) keeps clear of circles only, and the world has " +
        std::to_string(scenario.world.polygons.size()) +
        " polygon obstacle(s); use circles, or the p controller");
  }
  std::string error;
  if (!scenario.cec.IsValid(&error) || !scenario.cec.CheckStepCost(&error)) {
    throw InputError("cec." + error);
  }
  CecModel model;
  model.dt_seconds = scenario.dt_seconds;
  model.limits = scenario.limits;
  model.world = scenario.world;
  // The position noise per step the margin allows for.
  model.position_sigma_m = PositionSigma(scenario);
  return std::make_unique<CecController>(scenario.cec, model);
}

}  // namespace safetrack
