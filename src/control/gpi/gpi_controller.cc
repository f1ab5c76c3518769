#include "src/control/gpi/gpi_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/base/angles.h"

namespace safetrack {
namespace {

// The cells of the look-ahead's next errors: x and y per v value, heading
// per w value.
class GpiWorkspace final : public ControllerWorkspace {
 public:
  std::vector<GridBracket> x;
  std::vector<GridBracket> y;
  std::vector<GridBracket> heading;
  // The fallback's own state, made afresh each time a run switches to it
  // so that it never warm-starts from a stale plan.
  std::unique_ptr<ControllerWorkspace> fallback;
  bool on_fallback = false;
};

}  // namespace

GpiController::GpiController(GpiProblem problem, const GpiSolution& solution,
                             const ControlLimits& limits,
                             std::unique_ptr<Controller> fallback)
    : problem_(std::move(problem)),
      smoothed_(SmoothValue(problem_, solution.value)),
      policy_(solution.policy),
      reference_headings_(
          MakeHeadingAxis(problem_.options.heading_layers, 1.0)),
      lookahead_v_(
          UniformPoints(limits.v, problem_.options.lookahead_v_points)),
      lookahead_w_(
          UniformPoints(limits.w, problem_.options.lookahead_w_points)),
      limits_(limits),
      fallback_(std::move(fallback)) {}

GpiController::~GpiController() = default;

std::unique_ptr<ControllerWorkspace> GpiController::MakeWorkspace() const {
  auto workspace = std::make_unique<GpiWorkspace>();
  workspace->x.resize(lookahead_v_.size());
  workspace->y.resize(lookahead_v_.size());
  workspace->heading.resize(lookahead_w_.size());
  return workspace;
}

int GpiController::LayerFor(int step, double alpha_radians) const {
  if (problem_.kind == GpiLayerKind::kPhase) {
    const int count = problem_.layer_count();
    return ((step % count) + count) % count;
  }
  return reference_headings_.Nearest(alpha_radians);
}

void GpiController::Compute(const ControlRequest& request,
                            ControllerWorkspace* workspace,
                            ControlDecision* decision) const {
  const Pose& x = request.pose;
  const Pose& r = request.reference_pose;
  decision->iterations = 0;
  if (!std::isfinite(x.x) || !std::isfinite(x.y) ||
      !std::isfinite(x.theta_radians) || !std::isfinite(r.x) ||
      !std::isfinite(r.y) || !std::isfinite(r.theta_radians)) {
    decision->control = {limits_.v.Clamp(0.0), limits_.w.Clamp(0.0)};
    decision->status = SolverStatus::kNonFiniteInput;
    return;
  }
  const double ex = x.x - r.x;
  const double ey = x.y - r.y;
  auto* w = static_cast<GpiWorkspace*>(workspace);
  if (fallback_ != nullptr && w != nullptr) {
    // How far out the error is, as a fraction of the extent (1 at its edge).
    const double out =
        std::max(std::abs(ex) / problem_.options.error_extent_m[0],
                 std::abs(ey) / problem_.options.error_extent_m[1]);
    if (!w->on_fallback && out > 1.0) {
      w->on_fallback = true;
      w->fallback = fallback_->MakeWorkspace();
    } else if (w->on_fallback && out <= kFallbackReturn) {
      w->on_fallback = false;
    }
    if (w->on_fallback) {
      fallback_->Compute(request, w->fallback.get(), decision);
      return;
    }
  }
  const int layer = LayerFor(request.step, r.theta_radians);
  const double eh = WrapToPi(x.theta_radians - r.theta_radians);
  if (problem_.options.lookup == GpiLookup::kNearest) {
    const std::size_t state = problem_.StateIndex(
        layer, problem_.x_axis.Nearest(ex), problem_.y_axis.Nearest(ey),
        problem_.heading_axis.Nearest(eh));
    decision->control = problem_.ControlAt(policy_[state]);
  } else {
    decision->control = Lookahead(layer, x, ex, ey, eh, workspace);
  }
  decision->status = SolverStatus::kOk;
}

// Over the look-ahead grid (v_a, w_b), minimizes
//   u' R u + gamma W_I(l', ex + dt v cos(theta) + shift_x,
//                          ey + dt v sin(theta) + shift_y,
//                          eh + dt w + heading_shift),
// the first minimum in (a, b) order on ties.
Control GpiController::Lookahead(int layer, const Pose& pose, double ex,
                                 double ey, double eh,
                                 ControllerWorkspace* workspace) const {
  auto* w = static_cast<GpiWorkspace*>(workspace);
  const GpiLayer& l = problem_.layers[layer];
  const double c = std::cos(pose.theta_radians);
  const double s = std::sin(pose.theta_radians);
  const double dt = problem_.dt_seconds;
  const int nv = static_cast<int>(lookahead_v_.size());
  const int nw = static_cast<int>(lookahead_w_.size());
  for (int a = 0; a < nv; ++a) {
    const double step = dt * lookahead_v_[a];
    w->x[a] = problem_.x_axis.Locate(ex + step * c + l.shift_x_m);
    w->y[a] = problem_.y_axis.Locate(ey + step * s + l.shift_y_m);
  }
  for (int b = 0; b < nw; ++b) {
    w->heading[b] = problem_.heading_axis.Locate(eh + dt * lookahead_w_[b] +
                                                 l.heading_shift_radians);
  }
  const int ny = problem_.y_axis.size();
  const int nh = problem_.heading_axis.size();
  const double* value = smoothed_.data() + problem_.layer_size() * l.next;
  double best = std::numeric_limits<double>::infinity();
  Control chosen{lookahead_v_[0], lookahead_w_[0]};
  for (int a = 0; a < nv; ++a) {
    const GridBracket& xb = w->x[a];
    const GridBracket& yb = w->y[a];
    for (int b = 0; b < nw; ++b) {
      const GridBracket& hb = w->heading[b];
      auto corner = [&](int cx, int cy) {
        const double* node =
            value + (static_cast<std::size_t>(cx) * ny + cy) * nh;
        return Lerp(node[hb.lower], node[hb.upper], hb.fraction);
      };
      const double v0 = Lerp(corner(xb.lower, yb.lower),
                             corner(xb.lower, yb.upper), yb.fraction);
      const double v1 = Lerp(corner(xb.upper, yb.lower),
                             corner(xb.upper, yb.upper), yb.fraction);
      const double q = problem_.ControlCost(lookahead_v_[a], lookahead_w_[b]) +
                       problem_.gamma * Lerp(v0, v1, xb.fraction);
      if (q < best) {
        best = q;
        chosen = {lookahead_v_[a], lookahead_w_[b]};
      }
    }
  }
  return chosen;
}

}  // namespace safetrack
