#include "controllers.h"

#include "cec_controller.h"
#include "gpi_job.h"
#include "input_error.h"
#include "p_controller.h"

namespace safetrack {

std::unique_ptr<Controller> MakeController(const Scenario& scenario) {
  if (scenario.controller == "p") {
    PControllerOptions options = scenario.p;
    options.limits = scenario.limits;
    return std::make_unique<PController>(options);
  }
  if (scenario.controller == "cec") return MakeCecController(scenario);
  if (scenario.controller == "gpi") {
    return MakeGpiController(scenario, MakeCecController(scenario));
  }
  throw InputError("controller.kind: unknown controller \"" +
                   scenario.controller + "\"");
}

std::unique_ptr<Controller> MakeCecController(const Scenario& scenario) {
  std::string error;
  if (!scenario.cec.IsValid(&error)) throw InputError("cec." + error);
  CecModel model;
  model.dt_seconds = scenario.dt_seconds;
  model.limits = scenario.limits;
  model.world = scenario.world;
  // The position noise per step the margin allows for.
  model.position_sigma_m = PositionSigma(scenario);
  return std::make_unique<CecController>(scenario.cec, model);
}

}  // namespace safetrack
