#include "controllers.h"

#include <algorithm>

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
  if (scenario.controller == "cec") {
    std::string error;
    if (!scenario.cec.IsValid(&error)) throw InputError("cec." + error);
    CecModel model;
    model.dt_seconds = scenario.dt_seconds;
    model.limits = scenario.limits;
    model.world = scenario.world;
    // The position noise per step the margin allows for.
    model.position_sigma_m =
        scenario.noise == NoiseKind::kOff
            ? 0.0
            : std::max(scenario.sigma[0], scenario.sigma[1]);
    return std::make_unique<CecController>(scenario.cec, model);
  }
  if (scenario.controller == "gpi") return MakeGpiController(scenario);
  throw InputError("controller.kind: unknown controller \"" +
                   scenario.controller + "\"");
}

}  // namespace safetrack
