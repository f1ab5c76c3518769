// Builds the controller a scenario names.
#ifndef SAFETRACK_SRC_CONTROLLERS_H_
#define SAFETRACK_SRC_CONTROLLERS_H_

#include <memory>

#include "controller.h"
#include "scenario.h"

namespace safetrack {

std::unique_ptr<Controller> MakeController(const Scenario& scenario);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROLLERS_H_
