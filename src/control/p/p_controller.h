// The proportional controller of the course's Python starter
// (simple_controller), the baseline every other controller is compared with:
//
//   v = k_v * ||p - r||          clipped to the v limits
//   w = k_w * wrap(alpha - theta) clipped to the w limits
//
// with wrap(x) = ((x + pi) mod 2 pi) - pi using floor modulo, as numpy's `%`.
#ifndef SAFETRACK_SRC_CONTROL_P_P_CONTROLLER_H_
#define SAFETRACK_SRC_CONTROL_P_P_CONTROLLER_H_

#include "src/sim/controller.h"

namespace safetrack {

struct PControllerOptions {
  double k_v = 0.55;  // 1/s
  double k_w = 1.0;   // 1/s
  ControlLimits limits;
};

class PController final : public Controller {
 public:
  explicit PController(const PControllerOptions& options) : options_(options) {}
  std::string_view name() const override {
    return ToString(ControllerKind::kP);
  }
  void Compute(const ControlRequest& request, ControllerWorkspace* workspace,
               ControlDecision* decision) const override;

 private:
  PControllerOptions options_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_P_P_CONTROLLER_H_
