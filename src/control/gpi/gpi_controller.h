// The GPI controller in closed loop: it maps the measured error
// e = (p - r_k, wrap(theta - alpha_k)) on layer l (the phase k mod T, or the
// nearest reference heading node in the heading variant) to a control with
// a solved policy (gpi_solver.h), in one of two ways:
//
//   nearest    u = pi(l, nearest node to e): the table lookup baseline;
//   lookahead  u = argmin over a control grid of
//                  u' R u + gamma W_I(l', f(e, u)),
//              the one-step look-ahead with the interpolated smoothed value
//              W = S(V) and the continuous mean f(e, u) of the next error,
//              so neither the error nor the control is rounded to the grid.
//
// The state part of the stage cost does not depend on u and is left out of
// the argmin. The look-ahead uses the solve's model of the next layer, the
// exact reference for the phase variant and a still reference for the
// heading variant.
//
// Beyond the grid (an error component past error_extent) the table says
// nothing, so the controller hands the step to a fallback controller when it
// has one (the scenario's CEC, which plans round obstacles from anywhere):
// it switches when the error leaves the grid and back when it is again
// within kFallbackReturn of the extent on both axes.
#ifndef SAFETRACK_SRC_CONTROL_GPI_GPI_CONTROLLER_H_
#define SAFETRACK_SRC_CONTROL_GPI_GPI_CONTROLLER_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "src/control/gpi/gpi_grid.h"
#include "src/control/gpi/gpi_problem.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/sim/controller.h"

namespace safetrack {

class GpiController final : public Controller {
 public:
  // `solution` must be a solution of `problem` (SolveGpi, ReadGpiPolicy);
  // the look-ahead and lookup settings come from problem.options.
  // `fallback` (may be null) takes the steps whose error is off the grid.
  GpiController(GpiProblem problem, const GpiSolution& solution,
                const ControlLimits& limits,
                std::unique_ptr<Controller> fallback = nullptr);
  ~GpiController() override;

  // The fraction of the error extent within which a run on the fallback
  // returns to the table.
  static constexpr double kFallbackReturn = 0.75;

  std::string_view name() const override {
    return ToString(ControllerKind::kGpi);
  }
  std::unique_ptr<ControllerWorkspace> MakeWorkspace() const override;
  void Compute(const ControlRequest& request, ControllerWorkspace* workspace,
               ControlDecision* decision) const override;

  const GpiProblem& problem() const { return problem_; }
  // The layer used at `step` for a reference heading alpha.
  int LayerFor(int step, double alpha_radians) const;

 private:
  Control Lookahead(int layer, const Pose& pose, double ex, double ey,
                    double eh, ControllerWorkspace* workspace) const;

  GpiProblem problem_;
  std::vector<double> smoothed_;       // W = S(V)
  std::vector<std::uint16_t> policy_;  // pi
  GridAxis reference_headings_;        // the heading variant's layers
  std::vector<double> lookahead_v_;
  std::vector<double> lookahead_w_;
  ControlLimits limits_;
  std::unique_ptr<Controller> fallback_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_GPI_GPI_CONTROLLER_H_
