#include "src/control/gpi/gpi_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "src/base/interrupt.h"
#include "src/control/gpi/gpi_threads.h"

namespace safetrack {
namespace {

using Clock = std::chrono::steady_clock;

// Thread t of `threads` takes the items [begin, end) of a fixed split.
struct Range {
  std::size_t begin;
  std::size_t end;
};
Range Split(std::size_t items, int t, int threads) {
  return {items * t / threads, items * (t + 1) / threads};
}

// S(V) of one layer stored as [x][y][heading], in two parts that threads
// split: the heading and y passes block by block of x, then the x pass
// column by column of the (y, heading) plane.
class Smoother {
 public:
  explicit Smoother(const GpiProblem& problem)
      : nx_(problem.x_axis.size()),
        ny_(problem.y_axis.size()),
        nh_(problem.heading_axis.size()),
        x_(problem.x_axis, problem.sigma[0]),
        y_(problem.y_axis, problem.sigma[1]),
        heading_(problem.heading_axis, problem.sigma[2]) {}

  std::size_t plane() const { return static_cast<std::size_t>(ny_) * nh_; }

  // partial[ix] = S_y S_heading in[ix] for ix in [begin, end); `scratch`
  // holds one plane.
  void HeadingAndY(const double* in, double* partial, std::size_t begin,
                   std::size_t end, std::vector<double>* scratch) const {
    scratch->resize(plane());
    for (std::size_t ix = begin; ix < end; ++ix) {
      const double* block = in + ix * plane();
      double* out = partial + ix * plane();
      const double* source = block;
      if (!heading_.identity()) {
        double* target = y_.identity() ? out : scratch->data();
        for (int iy = 0; iy < ny_; ++iy) {
          const double* row = block + static_cast<std::size_t>(iy) * nh_;
          double* result = target + static_cast<std::size_t>(iy) * nh_;
          for (int ih = 0; ih < nh_; ++ih) {
            double sum = 0.0;
            for (int k = heading_.row_begin(ih); k < heading_.row_end(ih);
                 ++k) {
              sum += heading_.weight(k) * row[heading_.column(k)];
            }
            result[ih] = sum;
          }
        }
        source = target;
      }
      if (y_.identity()) {
        if (source != out) std::copy(source, source + plane(), out);
        continue;
      }
      for (int iy = 0; iy < ny_; ++iy) {
        double* result = out + static_cast<std::size_t>(iy) * nh_;
        std::fill(result, result + nh_, 0.0);
        for (int k = y_.row_begin(iy); k < y_.row_end(iy); ++k) {
          const double weight = y_.weight(k);
          const double* row =
              source + static_cast<std::size_t>(y_.column(k)) * nh_;
          for (int ih = 0; ih < nh_; ++ih) result[ih] += weight * row[ih];
        }
      }
    }
  }

  // out[ix][n] = sum_j K_x(ix, j) partial[j][n] for n in [begin, end).
  void X(const double* partial, double* out, std::size_t begin,
         std::size_t end) const {
    for (int ix = 0; ix < nx_; ++ix) {
      double* result = out + static_cast<std::size_t>(ix) * plane();
      if (x_.identity()) {
        const double* row = partial + static_cast<std::size_t>(ix) * plane();
        std::copy(row + begin, row + end, result + begin);
        continue;
      }
      std::fill(result + begin, result + end, 0.0);
      for (int k = x_.row_begin(ix); k < x_.row_end(ix); ++k) {
        const double weight = x_.weight(k);
        const double* row =
            partial + static_cast<std::size_t>(x_.column(k)) * plane();
        for (std::size_t n = begin; n < end; ++n) result[n] += weight * row[n];
      }
    }
  }

 private:
  int nx_, ny_, nh_;
  SmoothingStencil x_;
  SmoothingStencil y_;
  SmoothingStencil heading_;
};

// Per-thread scratch for the backups of one slab (a layer and a heading
// node: all x, y nodes).
struct SlabScratch {
  std::vector<GridBracket> x;        // [v index][ix], if not tabulated
  std::vector<GridBracket> y;        // [v index][iy]
  std::vector<GridBracket> heading;  // [w index]
  std::vector<double> z;             // [w index][ix][iy]
  std::vector<double> t;             // [ix][iy]
  std::vector<double> best;          // [ix][iy]
  std::vector<std::uint16_t> arg;    // [ix][iy]
  std::vector<double> smoothing;     // one plane
  double residual = 0.0;
};

// The cells of a slab's noise-free next errors for every control.
struct SlabBrackets {
  const GridBracket* x;        // [v index][ix]
  const GridBracket* y;        // [v index][iy]
  const GridBracket* heading;  // [w index]
};

class Backup {
 public:
  explicit Backup(const GpiProblem& problem)
      : p_(problem),
        nx_(problem.x_axis.size()),
        ny_(problem.y_axis.size()),
        nh_(problem.heading_axis.size()),
        nv_(static_cast<int>(problem.v_values.size())),
        nw_(static_cast<int>(problem.w_values.size())) {
    position_cost_.resize(static_cast<std::size_t>(problem.layer_count()) *
                          nx_ * ny_);
    for (int l = 0; l < problem.layer_count(); ++l) {
      for (int ix = 0; ix < nx_; ++ix) {
        for (int iy = 0; iy < ny_; ++iy) {
          position_cost_[(static_cast<std::size_t>(l) * nx_ + ix) * ny_ + iy] =
              problem.PositionCost(l, problem.x_axis.node(ix),
                                   problem.y_axis.node(iy));
        }
      }
    }
    for (int ih = 0; ih < nh_; ++ih) {
      heading_cost_.push_back(
          problem.HeadingCost(problem.heading_axis.node(ih)));
    }
    for (int u = 0; u < problem.control_count(); ++u) {
      const Control c = problem.ControlAt(u);
      control_cost_.push_back(problem.ControlCost(c.v, c.w_radians));
      v_index_.push_back(u / nw_);
      w_index_.push_back(u % nw_);
    }
    // The cells depend on the slab and control only: tabulate them once if
    // the table is no larger than the state count.
    const std::size_t slabs = slab_count();
    const std::size_t per_slab =
        static_cast<std::size_t>(nv_) * (nx_ + ny_) + nw_;
    if (slabs * per_slab <= problem.state_count()) {
      SlabScratch scratch;
      Prepare(&scratch);
      table_.resize(slabs * per_slab);
      for (std::size_t slab = 0; slab < slabs; ++slab) {
        Fill(slab, &scratch);
        GridBracket* out = table_.data() + slab * per_slab;
        out = std::copy(scratch.x.begin(), scratch.x.end(), out);
        out = std::copy(scratch.y.begin(), scratch.y.end(), out);
        std::copy(scratch.heading.begin(), scratch.heading.end(), out);
      }
    }
  }

  std::size_t slab_count() const {
    return static_cast<std::size_t>(p_.layer_count()) * nh_;
  }

  void Prepare(SlabScratch* s) const {
    s->x.resize(static_cast<std::size_t>(nv_) * nx_);
    s->y.resize(static_cast<std::size_t>(nv_) * ny_);
    s->heading.resize(nw_);
    s->z.resize(static_cast<std::size_t>(nw_) * nx_ * ny_);
    s->t.resize(static_cast<std::size_t>(nx_) * ny_);
    s->best.resize(static_cast<std::size_t>(nx_) * ny_);
    s->arg.resize(static_cast<std::size_t>(nx_) * ny_);
  }

  // The greedy backup of one slab, in place: new values and policy from W
  // of the next layer.
  void Greedy(std::size_t slab, const double* smoothed, double* value,
              std::uint16_t* policy, SlabScratch* s) const {
    const int layer = static_cast<int>(slab / nh_);
    const int ih = static_cast<int>(slab % nh_);
    const SlabBrackets br = Brackets(slab, s);
    const double* w = smoothed + p_.layer_size() * p_.layers[layer].next;
    const std::size_t nxy = static_cast<std::size_t>(nx_) * ny_;
    // Heading first: z_b[ix][iy] = W_I(ix, iy, eh'_b).
    for (int b = 0; b < nw_; ++b) {
      const GridBracket& hb = br.heading[b];
      double* z = s->z.data() + b * nxy;
      for (std::size_t k = 0; k < nxy; ++k) {
        z[k] = Lerp(w[k * nh_ + hb.lower], w[k * nh_ + hb.upper], hb.fraction);
      }
    }
    std::fill(s->best.begin(), s->best.end(),
              std::numeric_limits<double>::infinity());
    for (int a = 0; a < nv_; ++a) {
      const GridBracket* xb = br.x + static_cast<std::size_t>(a) * nx_;
      const GridBracket* yb = br.y + static_cast<std::size_t>(a) * ny_;
      for (int b = 0; b < nw_; ++b) {
        const int u = a * nw_ + b;
        const double cu = control_cost_[u];
        const double* z = s->z.data() + b * nxy;
        // Then y: t[x][iy] = lerp over y of z_b[x] at ey'_a(iy), every x.
        for (int x = 0; x < nx_; ++x) {
          const double* row = z + static_cast<std::size_t>(x) * ny_;
          double* t = s->t.data() + static_cast<std::size_t>(x) * ny_;
          for (int iy = 0; iy < ny_; ++iy) {
            const GridBracket& y = yb[iy];
            t[iy] = Lerp(row[y.lower], row[y.upper], y.fraction);
          }
        }
        // Then x, and the minimum over controls.
        for (int ix = 0; ix < nx_; ++ix) {
          const double* t0 =
              s->t.data() + static_cast<std::size_t>(xb[ix].lower) * ny_;
          const double* t1 =
              s->t.data() + static_cast<std::size_t>(xb[ix].upper) * ny_;
          const double fx = xb[ix].fraction;
          double* best = s->best.data() + static_cast<std::size_t>(ix) * ny_;
          std::uint16_t* arg =
              s->arg.data() + static_cast<std::size_t>(ix) * ny_;
          for (int iy = 0; iy < ny_; ++iy) {
            const double q = cu + p_.gamma * Lerp(t0[iy], t1[iy], fx);
            if (q < best[iy]) {
              best[iy] = q;
              arg[iy] = static_cast<std::uint16_t>(u);
            }
          }
        }
      }
    }
    for (int ix = 0; ix < nx_; ++ix) {
      for (int iy = 0; iy < ny_; ++iy) {
        const std::size_t k = static_cast<std::size_t>(ix) * ny_ + iy;
        const std::size_t state = p_.StateIndex(layer, ix, iy, ih);
        const double updated = StateCost(layer, ix, iy, ih) + s->best[k];
        s->residual = std::max(s->residual, std::abs(updated - value[state]));
        value[state] = updated;
        policy[state] = s->arg[k];
      }
    }
  }

  // A backup of one slab under the fixed policy, in place.
  void Evaluate(std::size_t slab, const double* smoothed,
                const std::uint16_t* policy, double* value,
                SlabScratch* s) const {
    const int layer = static_cast<int>(slab / nh_);
    const int ih = static_cast<int>(slab % nh_);
    const SlabBrackets br = Brackets(slab, s);
    const double* w = smoothed + p_.layer_size() * p_.layers[layer].next;
    for (int ix = 0; ix < nx_; ++ix) {
      for (int iy = 0; iy < ny_; ++iy) {
        const std::size_t state = p_.StateIndex(layer, ix, iy, ih);
        const int u = policy[state];
        const int a = v_index_[u];
        const GridBracket& xb = br.x[static_cast<std::size_t>(a) * nx_ + ix];
        const GridBracket& yb = br.y[static_cast<std::size_t>(a) * ny_ + iy];
        const GridBracket& hb = br.heading[w_index_[u]];
        auto corner = [&](int cx, int cy) {
          const double* node =
              w + (static_cast<std::size_t>(cx) * ny_ + cy) * nh_;
          return Lerp(node[hb.lower], node[hb.upper], hb.fraction);
        };
        const double v0 = Lerp(corner(xb.lower, yb.lower),
                               corner(xb.lower, yb.upper), yb.fraction);
        const double v1 = Lerp(corner(xb.upper, yb.lower),
                               corner(xb.upper, yb.upper), yb.fraction);
        const double q =
            control_cost_[u] + p_.gamma * Lerp(v0, v1, xb.fraction);
        value[state] = StateCost(layer, ix, iy, ih) + q;
      }
    }
  }

 private:
  double StateCost(int layer, int ix, int iy, int ih) const {
    return position_cost_[(static_cast<std::size_t>(layer) * nx_ + ix) * ny_ +
                          iy] +
           heading_cost_[ih];
  }

  SlabBrackets Brackets(std::size_t slab, SlabScratch* s) const {
    if (table_.empty()) {
      Fill(slab, s);
      return {s->x.data(), s->y.data(), s->heading.data()};
    }
    const GridBracket* base =
        table_.data() +
        slab * (static_cast<std::size_t>(nv_) * (nx_ + ny_) + nw_);
    const GridBracket* y = base + static_cast<std::size_t>(nv_) * nx_;
    return {base, y, y + static_cast<std::size_t>(nv_) * ny_};
  }

  // The next error's cells: x, y per v and heading per w,
  //   ex' = ex + dt v cos(alpha_l + eh) + shift_x, ...
  void Fill(std::size_t slab, SlabScratch* s) const {
    const int layer = static_cast<int>(slab / nh_);
    const int ih = static_cast<int>(slab % nh_);
    const GpiLayer& l = p_.layers[layer];
    const double eh = p_.heading_axis.node(ih);
    const double theta = l.reference.theta_radians + eh;
    const double c = std::cos(theta);
    const double sn = std::sin(theta);
    for (int a = 0; a < nv_; ++a) {
      const double step = p_.dt_seconds * p_.v_values[a];
      const double dx = step * c + l.shift_x_m;
      const double dy = step * sn + l.shift_y_m;
      for (int ix = 0; ix < nx_; ++ix) {
        s->x[static_cast<std::size_t>(a) * nx_ + ix] =
            p_.x_axis.Locate(p_.x_axis.node(ix) + dx);
      }
      for (int iy = 0; iy < ny_; ++iy) {
        s->y[static_cast<std::size_t>(a) * ny_ + iy] =
            p_.y_axis.Locate(p_.y_axis.node(iy) + dy);
      }
    }
    for (int b = 0; b < nw_; ++b) {
      s->heading[b] = p_.heading_axis.Locate(
          eh + p_.dt_seconds * p_.w_values[b] + l.heading_shift_radians);
    }
  }

  const GpiProblem& p_;
  int nx_, ny_, nh_, nv_, nw_;
  std::vector<double> position_cost_;  // [layer][ix][iy]
  std::vector<double> heading_cost_;
  std::vector<double> control_cost_;
  std::vector<int> v_index_;  // per control
  std::vector<int> w_index_;
  std::vector<GridBracket> table_;  // per slab: x, y, heading cells
};

}  // namespace

int ResolveThreadCount(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<double> SmoothValue(const GpiProblem& problem,
                                const std::vector<double>& value, int threads) {
  WorkerPool pool(ResolveThreadCount(threads));
  const Smoother smoother(problem);
  std::vector<double> smoothed(value.size());
  const std::size_t size = problem.layer_size();
  const int nx = problem.x_axis.size();
  pool.Run([&](int t) {
    std::vector<double> scratch;
    std::vector<double> partial(size);
    const Range r = Split(problem.layers.size(), t, pool.count());
    for (std::size_t layer = r.begin; layer < r.end; ++layer) {
      smoother.HeadingAndY(value.data() + layer * size, partial.data(), 0, nx,
                           &scratch);
      smoother.X(partial.data(), smoothed.data() + layer * size, 0,
                 smoother.plane());
    }
  });
  return smoothed;
}

// Sweeps and threads as described in gpi_solver.h.
GpiSolution SolveGpi(const GpiProblem& problem,
                     const GpiSolveOptions& options) {
  const Clock::time_point start = Clock::now();
  const Smoother smoother(problem);
  const Backup backup(problem);
  WorkerPool pool(ResolveThreadCount(options.threads));
  const int threads = pool.count();
  std::vector<SlabScratch> scratch(threads);
  for (SlabScratch& s : scratch) backup.Prepare(&s);

  GpiSolution solution;
  const std::size_t states = problem.state_count();
  solution.value.assign(states, 0.0);
  solution.policy.assign(states, 0);
  std::vector<double> smoothed(states, 0.0);  // S(0) = 0
  const std::size_t size = problem.layer_size();
  std::vector<double> partial(size);
  const int nx = problem.x_axis.size();
  const int nh = problem.heading_axis.size();
  SpinBarrier barrier(threads);

  auto sweep = [&](bool greedy) {
    pool.Run([&](int t) {
      SlabScratch& s = scratch[t];
      s.residual = 0.0;
      const Range slabs = Split(nh, t, threads);
      const Range blocks = Split(nx, t, threads);
      const Range columns = Split(smoother.plane(), t, threads);
      for (int layer = problem.layer_count() - 1; layer >= 0; --layer) {
        for (std::size_t ih = slabs.begin; ih < slabs.end; ++ih) {
          const std::size_t slab = static_cast<std::size_t>(layer) * nh + ih;
          if (greedy) {
            backup.Greedy(slab, smoothed.data(), solution.value.data(),
                          solution.policy.data(), &s);
          } else {
            backup.Evaluate(slab, smoothed.data(), solution.policy.data(),
                            solution.value.data(), &s);
          }
        }
        barrier.Wait();
        smoother.HeadingAndY(solution.value.data() + layer * size,
                             partial.data(), blocks.begin, blocks.end,
                             &s.smoothing);
        barrier.Wait();
        smoother.X(partial.data(), smoothed.data() + layer * size,
                   columns.begin, columns.end);
        barrier.Wait();
      }
    });
    ++solution.sweeps;
  };

  const int max_iterations = options.max_iterations > 0
                                 ? options.max_iterations
                                 : problem.max_iterations;
  double next_report = options.progress_interval_seconds;
  for (int iteration = 1; iteration <= max_iterations; ++iteration) {
    ThrowIfInterrupted();
    sweep(true);
    solution.iterations = iteration;
    solution.residual = 0.0;
    for (const SlabScratch& s : scratch) {
      solution.residual = std::max(solution.residual, s.residual);
    }
    if (solution.residual < problem.threshold) {
      solution.converged = true;
      break;
    }
    for (int e = 1; e < problem.evaluation_sweeps; ++e) {
      ThrowIfInterrupted();
      sweep(false);
    }
    const double elapsed =
        std::chrono::duration<double>(Clock::now() - start).count();
    if (options.progress != nullptr && elapsed >= next_report) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "gpi: iteration %d, %d sweeps, residual %.4g, %.1f s\n",
                    iteration, solution.sweeps, solution.residual, elapsed);
      *options.progress << line << std::flush;
      next_report = elapsed + options.progress_interval_seconds;
    }
  }
  solution.seconds =
      std::chrono::duration<double>(Clock::now() - start).count();
  return solution;
}

double InterpolatedValue(const GpiProblem& problem,
                         const std::vector<double>& value, int layer, double ex,
                         double ey, double eh) {
  const GridBracket xb = problem.x_axis.Locate(ex);
  const GridBracket yb = problem.y_axis.Locate(ey);
  const GridBracket hb = problem.heading_axis.Locate(eh);
  auto corner = [&](int ix, int iy) {
    const double* node = &value[problem.StateIndex(layer, ix, iy, 0)];
    return Lerp(node[hb.lower], node[hb.upper], hb.fraction);
  };
  const double v0 =
      Lerp(corner(xb.lower, yb.lower), corner(xb.lower, yb.upper), yb.fraction);
  const double v1 =
      Lerp(corner(xb.upper, yb.lower), corner(xb.upper, yb.upper), yb.fraction);
  return Lerp(v0, v1, xb.fraction);
}

}  // namespace safetrack
