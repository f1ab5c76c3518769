#include "controllers.h"

#include "input_error.h"
#include "p_controller.h"

namespace safetrack {

std::unique_ptr<Controller> MakeController(const Scenario& scenario) {
  if (scenario.controller == "p") {
    PControllerOptions options = scenario.p;
    options.limits = scenario.limits;
    return std::make_unique<PController>(options);
  }
  throw InputError("controller.kind: unknown controller \"" +
                   scenario.controller + "\"");
}

}  // namespace safetrack
