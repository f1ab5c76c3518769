// A small Levenberg-Marquardt solver for the CEC horizon problem that works
// on the normal equations directly. ceres::TinySolver forms the dense
// Jacobian J (7T x 2T) and multiplies J'J itself, which at T = 20 is half of
// a solve; this solver asks the function for J'J and J'f instead
// (CecSineControlCost::EvaluateNormal builds them in O(T^2) from the
// Jacobian's structure) and otherwise repeats TinySolver's algorithm step
// for step, with the same options, stopping rules and iteration count, so
// either can be chosen (CecSolver) and TinySolver stays the reference.
//
// With f the residuals at x, cost F = |f|^2 / 2, the Jacobi scaling
// S = diag(1 / (1 + |J_i|)) fixed at the first evaluation (|J_i| the column
// norms, sqrt of J'J's diagonal), N = S J'J S and g = -S J'f, each
// iteration solves by Cholesky (CholeskySolve)
//
//   (N + mu diag(clamp(N_ii, 1e-6, 1e32))) d = g,   dx = S d,
//
// stops if |dx| < tol_x (|x| + tol_x), and accepts x + dx when the gain
// ratio rho = (2F - |f(x + dx)|^2) / (d' (2g - N d)) is positive, with
// mu *= max(1/3, 1 - (2 rho - 1)^3) and nu = 2; otherwise mu *= nu, nu *= 2.
// It stops when |cost change| < tol_f (twice the cost, as in TinySolver),
// max |g| < tol_g, F < cost_threshold, or after max_iterations steps.
// One departure: if the damped matrix is not positive definite (only with
// non-finite values) the solve stops as if the step were too small, where
// TinySolver would go on with an undefined step.
// The iteration cap is read before each step, so the function may lower it
// to end a solve early (CecSineControlCost::SetDeadline). All buffers are
// sized once, in the constructor: a solve allocates nothing.
#ifndef SAFETRACK_SRC_CONTROL_CEC_CEC_LEVENBERG_MARQUARDT_H_
#define SAFETRACK_SRC_CONTROL_CEC_CEC_LEVENBERG_MARQUARDT_H_

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace safetrack {

// `Function` has NumParameters(), NumResiduals(),
// operator()(const double* x, double* residuals, nullptr) and
// EvaluateNormal(const double* x, double* residuals, Eigen::MatrixXd* jtj,
// Eigen::VectorXd* jtf), each returning false on failure.
template <typename Function>
class CecLevenbergMarquardt {
 public:
  struct Options {
    int max_iterations = 10;  // LM steps (TinySolver's cap minus one)
    double gradient_tolerance = 1e-10;
    double parameter_tolerance = 1e-8;
    double function_tolerance = 1e-6;
    double cost_threshold = std::numeric_limits<double>::epsilon();
    double initial_trust_region_radius = 1e4;
  };
  enum class Status {
    kGradientTooSmall,
    kStepTooSmall,
    kCostTooSmall,
    kMaxIterations,
    kCostChangeTooSmall,
  };
  struct Summary {
    double initial_cost = -1;
    double final_cost = -1;
    double gradient_max_norm = -1;
    int iterations = 0;  // LM steps taken, accepted or not
    Status status = Status::kMaxIterations;
  };

  CecLevenbergMarquardt(int num_parameters, int num_residuals)
      : residuals_(num_residuals),
        trial_residuals_(num_residuals),
        scaling_(num_parameters),
        gradient_(num_parameters),
        step_(num_parameters),
        dx_(num_parameters),
        x_new_(num_parameters),
        model_step_(num_parameters),
        normal_(num_parameters, num_parameters),
        regularized_(num_parameters, num_parameters) {}

  Options options;

  const Summary& Solve(const Function& function, Eigen::VectorXd* x_inout) {
    Eigen::VectorXd& x = *x_inout;
    summary_ = Summary();
    first_update_ = true;
    Update(function, x);
    summary_.initial_cost = cost_;
    summary_.final_cost = cost_;
    if (summary_.gradient_max_norm < options.gradient_tolerance) {
      summary_.status = Status::kGradientTooSmall;
      return summary_;
    }
    if (cost_ < options.cost_threshold) {
      summary_.status = Status::kCostTooSmall;
      return summary_;
    }
    double mu = 1.0 / options.initial_trust_region_radius;
    double nu = 2.0;
    int iteration = 1;
    for (; iteration <= options.max_iterations; ++iteration) {
      summary_.iterations = iteration;
      regularized_ = normal_;
      for (int i = 0; i < normal_.rows(); ++i) {
        regularized_(i, i) += mu * std::clamp(normal_(i, i), 1e-6, 1e32);
      }
      if (!CholeskySolve(&regularized_, gradient_, &step_)) {
        summary_.status = Status::kStepTooSmall;
        break;
      }
      dx_ = scaling_.cwiseProduct(step_);
      const double parameter_tolerance =
          options.parameter_tolerance *
          (x.norm() + options.parameter_tolerance);
      if (dx_.norm() < parameter_tolerance) {
        summary_.status = Status::kStepTooSmall;
        break;
      }
      x_new_ = x + dx_;
      function(x_new_.data(), trial_residuals_.data(), nullptr);
      const double cost_change = 2 * cost_ - trial_residuals_.squaredNorm();
      model_step_.noalias() = normal_ * step_;
      const double model_cost_change = step_.dot(2 * gradient_ - model_step_);
      const double rho = cost_change / model_cost_change;
      if (rho > 0) {
        x = x_new_;
        if (std::abs(cost_change) < options.function_tolerance) {
          cost_ = trial_residuals_.squaredNorm() / 2;
          summary_.status = Status::kCostChangeTooSmall;
          break;
        }
        Update(function, x);
        if (summary_.gradient_max_norm < options.gradient_tolerance) {
          summary_.status = Status::kGradientTooSmall;
          break;
        }
        if (cost_ < options.cost_threshold) {
          summary_.status = Status::kCostTooSmall;
          break;
        }
        const double t = 2 * rho - 1;
        mu *= std::max(1.0 / 3.0, 1.0 - t * t * t);
        nu = 2.0;
      } else {
        if (std::abs(cost_change) < options.function_tolerance) {
          summary_.status = Status::kCostChangeTooSmall;
          break;
        }
        mu *= nu;
        nu *= 2.0;
      }
    }
    if (iteration > options.max_iterations) {
      summary_.iterations = iteration - 1;
      summary_.status = Status::kMaxIterations;
    }
    summary_.final_cost = cost_;
    return summary_;
  }

 private:
  // Solves a x = b for a symmetric positive definite a (n x n, column
  // major), factoring a = L L' in place in its lower triangle column by
  // column (right-looking: L_jj = sqrt(a_jj), L_ij = a_ij / L_jj for i > j,
  // then a_ik -= L_ij L_kj for j < k <= i, two columns j at a time), then
  // L y = b and L' x = y.
  // Eigen's LLT does the same in blocks, which at n <= 100 costs more than
  // it saves. Returns false if a pivot is not positive (a not positive
  // definite, or not finite), leaving x unspecified.
  static bool CholeskySolve(Eigen::MatrixXd* a_inout, const Eigen::VectorXd& b,
                            Eigen::VectorXd* x_out) {
    const int n = static_cast<int>(a_inout->rows());
    double* a = a_inout->data();
    double* x = x_out->data();
    // Columns j and j + 1 are finished together, so that the update of the
    // trailing columns reads and writes each of them once per pair.
    auto finish = [&](double* column, int j) {
      const double pivot = column[j];
      if (!(pivot > 0.0)) return false;
      const double diagonal = std::sqrt(pivot);
      column[j] = diagonal;
      const double inverse = 1.0 / diagonal;
      for (int i = j + 1; i < n; ++i) column[i] *= inverse;
      return true;
    };
    int j = 0;
    for (; j + 1 < n; j += 2) {
      double* first = a + j * n;
      double* second = first + n;
      if (!finish(first, j)) return false;
      const double l_10 = first[j + 1];
      for (int i = j + 1; i < n; ++i) second[i] -= first[i] * l_10;
      if (!finish(second, j + 1)) return false;
      for (int k = j + 2; k < n; ++k) {
        double* target = a + k * n;
        const double l_k0 = first[k];
        const double l_k1 = second[k];
        for (int i = k; i < n; ++i) {
          target[i] -= first[i] * l_k0 + second[i] * l_k1;
        }
      }
    }
    if (j < n && !finish(a + j * n, j)) return false;
    // L y = b, column by column.
    for (int i = 0; i < n; ++i) x[i] = b[i];
    for (int j = 0; j < n; ++j) {
      const double* column = a + j * n;
      x[j] /= column[j];
      for (int i = j + 1; i < n; ++i) x[i] -= column[i] * x[j];
    }
    // L' x = y, row i of L' being column i of L.
    for (int i = n - 1; i >= 0; --i) {
      const double* column = a + i * n;
      double sum = x[i];
      for (int k = i + 1; k < n; ++k) sum -= column[k] * x[k];
      x[i] = sum / column[i];
    }
    return true;
  }

  // The cost, scaled normal equations and gradient norm at x.
  void Update(const Function& function, const Eigen::VectorXd& x) {
    function.EvaluateNormal(x.data(), residuals_.data(), &normal_, &gradient_);
    if (first_update_) {
      scaling_ = (1.0 + normal_.diagonal().array().sqrt()).inverse().matrix();
      first_update_ = false;
    }
    // N = S J'J S, g = -S J'f.
    normal_ = scaling_.asDiagonal() * normal_ * scaling_.asDiagonal();
    gradient_ = -scaling_.cwiseProduct(gradient_);
    summary_.gradient_max_norm = gradient_.cwiseAbs().maxCoeff();
    cost_ = residuals_.squaredNorm() / 2;
  }

  Summary summary_;
  bool first_update_ = true;
  double cost_ = 0.0;
  Eigen::VectorXd residuals_, trial_residuals_, scaling_, gradient_, step_, dx_,
      x_new_, model_step_;
  Eigen::MatrixXd normal_, regularized_;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CONTROL_CEC_CEC_LEVENBERG_MARQUARDT_H_
