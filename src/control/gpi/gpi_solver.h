// Value iteration and generalized policy iteration for a GpiProblem. With
// the smoothed value W = S(V) (the noise expectation at every node, see
// gpi_grid.h) and the noise-free mean f(s, u) of the next error, one backup
// of state s = (l, e) under control u is
//
//   (T_u V)(s) = c(s, u) + gamma W_I(l', f(s, u)),
//
// W_I the trilinear interpolation of W on layer l'. An iteration is a greedy
// backup V <- min_u T_u V, which also fixes the policy pi(s) = argmin_u
// (the first minimizing control in index order), followed by
// evaluation_sweeps - 1 sweeps V <- T_pi V. One sweep per iteration is value
// iteration; many approach policy iteration. The solve stops when a greedy
// sweep changes V by less than the threshold everywhere (max |V_k -
// V_{k-1}|), or after max_iterations.
//
// A sweep visits the layers in the order L - 1, ..., 0 and smooths each one
// as soon as it is updated (Gauss-Seidel over layers, Jacobi within one):
// phase tau reads W of phase tau + 1 from the same sweep, so one sweep
// carries costs back round the whole period as backward induction does, and
// value iteration needs a handful of sweeps where a synchronous one needs
// hundreds (about 230 on the report grid with gamma = 0.95, measured during
// development). Both have the same fixed point. A layer that is its own
// successor (the heading variant) reads W from before the sweep updated it.
//
// Each thread takes a fixed share of every layer's slabs (a layer and a
// heading node) and smoothing blocks, and every state's new value is
// computed by exactly one thread, in a fixed order, from inputs complete
// before the layer starts, so the result is bit-identical whatever the
// thread count. Memory: V and W as doubles and a 16-bit control per state,
// the next-state cells of every (slab, v) and (slab, w) when that table is
// no larger than the state count (else they are recomputed per slab), and
// small per-thread scratch; there is no table of states x controls.
#ifndef SAFETRACK_SRC_CONTROL_GPI_GPI_SOLVER_H_
#define SAFETRACK_SRC_CONTROL_GPI_GPI_SOLVER_H_

#include <cstdint>
#include <ostream>
#include <vector>

#include "src/control/gpi/gpi_problem.h"

namespace safetrack {

struct GpiSolveOptions {
  int threads = 0;  // 0: every core
  // If set, a progress line every progress_interval_seconds once the solve
  // has taken that long.
  std::ostream* progress = nullptr;
  double progress_interval_seconds = 1.0;
  // Overrides the problem's max_iterations when positive (benchmarks).
  int max_iterations = 0;
};

struct GpiSolution {
  std::vector<double> value;          // V, in GpiProblem::StateIndex order
  std::vector<std::uint16_t> policy;  // control index per state
  int iterations = 0;                 // greedy backups
  int sweeps = 0;                     // all backups, greedy and evaluation
  double residual = 0.0;  // max |V_k - V_{k-1}| of the last greedy backup
  bool converged = false;
  double seconds = 0.0;  // wall time of the solve
};

GpiSolution SolveGpi(const GpiProblem& problem,
                     const GpiSolveOptions& options = {});

// The smoothed value W = S(V) on every layer.
std::vector<double> SmoothValue(const GpiProblem& problem,
                                const std::vector<double>& value,
                                int threads = 0);

// V_I(l, e): the piecewise-linear interpolant of `value` (one per state,
// StateIndex order) on layer `layer` at the error e = (ex, ey, eh), clamped
// to the ends of the position axes and wrapped on the heading axis.
double InterpolatedValue(const GpiProblem& problem,
                         const std::vector<double>& value, int layer, double ex,
                         double ey, double eh);

// The number of threads `threads` stands for (0: every core).
int ResolveThreadCount(int threads);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_GPI_GPI_SOLVER_H_
