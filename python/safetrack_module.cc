// The compiled part of the Python module `safetrack` (python/safetrack/
// holds the Python part, with the docstrings and type hints). A thin layer
// over the library: scenarios are read and validated as the command line
// reads them, runs are simulated by the same Simulate, and errors carry the
// command line's messages. Long calls release the GIL; a Python controller
// takes it back for each step.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/animation/animation_output.h"
#include "render/snapshot/snapshot_image_files.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/model/reference.h"
#include "src/run/run_job.h"
#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/sim/metrics.h"
#include "src/sim/safety_filter.h"
#include "src/sim/simulator.h"
#include "src/snapshot/snapshot_check.h"
#include "src/snapshot/snapshot_options.h"
#include "src/snapshot/snapshot_report.h"

namespace py = pybind11;

namespace safetrack {
namespace {

py::array_t<double> PoseArray(const Pose& pose) {
  py::array_t<double> array(3);
  double* p = array.mutable_data();
  p[0] = pose.x;
  p[1] = pose.y;
  p[2] = pose.theta_radians;
  return array;
}

// A controller written in Python: f(state, reference, k) -> (v, w), with
// NumPy arrays (x, y, theta) in. The first exception it raises is kept and
// raised again once the simulation returns; from then on it is not called
// and the robot stands.
class PythonController final : public Controller {
 public:
  explicit PythonController(py::function function)
      : function_(std::move(function)) {}
  ~PythonController() override {
    py::gil_scoped_acquire gil;
    function_ = py::function();
  }

  std::string_view name() const override { return "python"; }

  void Compute(const ControlRequest& request, ControllerWorkspace*,
               ControlDecision* decision) const override {
    decision->status = SolverStatus::kFailed;
    if (error_) return;
    py::gil_scoped_acquire gil;
    try {
      const py::object result =
          function_(PoseArray(request.pose), PoseArray(request.reference_pose),
                    request.step);
      const auto control = result.cast<std::pair<double, double>>();
      decision->control = {control.first, control.second};
      decision->status = SolverStatus::kOk;
    } catch (py::error_already_set& error) {
      error_ = std::make_shared<py::error_already_set>(std::move(error));
    } catch (const py::cast_error&) {
      PyErr_SetString(PyExc_TypeError,
                      "the controller must return two numbers (v, w)");
      error_ = std::make_shared<py::error_already_set>();
    }
  }

  // Raises what the function raised, if it did.
  void RethrowError() const {
    if (error_) throw *error_;
  }

 private:
  py::function function_;
  // Set from Compute, which the simulator calls from one thread at a time.
  mutable std::shared_ptr<py::error_already_set> error_;
};

RunOutcome SimulateWithPython(const Scenario& scenario, py::function function,
                              bool measure_time) {
  const std::unique_ptr<Reference> reference =
      MakeReference(scenario.reference, scenario.dt_seconds);
  PythonController controller(std::move(function));
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = measure_time;
  // "auto" filters the built-in planners only: a user's own controller
  // runs as written unless [safety] mode is "on".
  if (scenario.safety.mode == SafetyMode::kAuto) options.safety_filter.reset();
  RunOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome.record = Simulate(options, *reference, controller);
  }
  controller.RethrowError();
  outcome.metrics = ComputeMetrics(outcome.record, scenario.world,
                                   scenario.limits, scenario.cost);
  outcome.metrics.seed = scenario.seed;
  outcome.metrics.controller = "python";
  outcome.metrics.noise = std::string(ToString(scenario.noise));
  return outcome;
}

// A simulated run: the scenario it ran and what came of it.
struct PyRun {
  Scenario scenario;
  RunOutcome outcome;
};

// One row per sample (or per step with a control): the pose (x, y, theta)
// or the control (v, w) a member of TrajectorySample holds.
py::array_t<double> PoseColumns(const TrajectoryRecord& record,
                                Pose TrajectorySample::*member) {
  py::array_t<double> array({record.samples.size(), std::size_t{3}});
  double* out = array.mutable_data();
  for (const TrajectorySample& s : record.samples) {
    const Pose& pose = s.*member;
    *out++ = pose.x;
    *out++ = pose.y;
    *out++ = pose.theta_radians;
  }
  return array;
}

py::array_t<double> ControlColumns(const TrajectoryRecord& record,
                                   Control TrajectorySample::*member) {
  std::size_t rows = 0;
  for (const TrajectorySample& s : record.samples) rows += s.has_control;
  py::array_t<double> array({rows, std::size_t{2}});
  double* out = array.mutable_data();
  for (const TrajectorySample& s : record.samples) {
    if (!s.has_control) continue;
    *out++ = (s.*member).v;
    *out++ = (s.*member).w_radians;
  }
  return array;
}

}  // namespace
}  // namespace safetrack

PYBIND11_MODULE(_safetrack, m) {
  using namespace safetrack;
  m.doc() = "The compiled part of safetrack; use the `safetrack` package.";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  py::class_<Scenario>(m, "_Scenario")
      .def("copy", [](const Scenario& s) { return Scenario(s); })
      .def("apply",
           [](Scenario& s, const std::string& assignment) {
             ApplyOverride(assignment, &s);
           })
      .def("set_steps", [](Scenario& s, int steps) { SetSteps(steps, &s); })
      .def("to_toml", [](const Scenario& s) { return FormatScenarioToml(s); })
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("steps", &Scenario::steps)
      .def_property_readonly("view",
                             [](const Scenario& s) {
                               return std::string(ToString(s.render.view));
                             })
      .def_property_readonly("dt",
                             [](const Scenario& s) { return s.dt_seconds; });
  m.def("default_scenario", [] { return DefaultScenario(); });
  m.def("load_scenario",
        [](const std::string& path) { return LoadScenario(path); });

  py::class_<PyRun>(m, "_Run")
      .def_property_readonly("states",
                             [](const PyRun& run) {
                               return PoseColumns(run.outcome.record,
                                                  &TrajectorySample::pose);
                             })
      .def_property_readonly("references",
                             [](const PyRun& run) {
                               return PoseColumns(run.outcome.record,
                                                  &TrajectorySample::reference);
                             })
      .def_property_readonly("controls",
                             [](const PyRun& run) {
                               return ControlColumns(
                                   run.outcome.record,
                                   &TrajectorySample::control);
                             })
      .def_property_readonly("requested",
                             [](const PyRun& run) {
                               return ControlColumns(
                                   run.outcome.record,
                                   &TrajectorySample::requested);
                             })
      .def_property_readonly("times",
                             [](const PyRun& run) {
                               const auto& samples = run.outcome.record.samples;
                               py::array_t<double> times(samples.size());
                               double* t = times.mutable_data();
                               for (const TrajectorySample& s : samples) {
                                 *t++ = s.t_seconds;
                               }
                               return times;
                             })
      .def_property_readonly("scenario",
                             [](const PyRun& run) { return run.scenario; })
      .def("metrics_json",
           [](const PyRun& run) {
             return FormatMetricsJson(run.outcome.metrics);
           })
      .def("save",
           [](const PyRun& run, const std::string& folder) {
             return WriteRunFiles(run.scenario, run.outcome, folder);
           })
      .def("render", [](const PyRun& run, const std::string& path, int step,
                        const std::string& size, double fps, int stride) {
        AnimationRequest request;
        request.record = &run.outcome.record;
        request.world = &run.scenario.world;
        request.settings = run.scenario.render;
        if (!size.empty()) {
          ParseImageSizeOrThrow(size, "size", &request.settings.width_px,
                                &request.settings.height_px);
        }
        if (fps > 0) request.settings.fps = std::min(fps, 100.0);
        if (stride > 0) request.settings.stride = stride;
        request.margin_m = DrawnMargin(run.scenario);
        py::gil_scoped_release release;
        if (step >= 0) {
          WriteFrame(request, step, path);
          return std::vector<std::string>{path};
        }
        CheckAnimationCost(request.settings,
                           static_cast<int>(run.outcome.record.samples.size()),
                           path);
        return WriteAnimation(request, path);
      });

  // A snapshot check as `safetrack snapshot check` makes it: tolerances
  // from GOLDEN/snapshot.toml, then the assignments; returns the status
  // ("match", "differ" or "error"), the report and the diff folder.
  m.def("snapshot_check", [](const std::string& golden,
                             const std::string& fresh,
                             const std::vector<std::string>& assignments,
                             const std::string& diff_folder, bool write_diffs,
                             bool verbose) {
    SnapshotCheckOptions options;
    options.tolerances = LoadSnapshotOptions(golden);
    for (const std::string& assignment : assignments) {
      ApplySnapshotOverride(assignment, &options.tolerances);
    }
    options.diff_folder = diff_folder;
    options.write_diffs = write_diffs;
    SnapshotCheckResult result;
    {
      py::gil_scoped_release release;
      result = CheckSnapshot(golden, fresh, options, SnapshotImageFiles());
    }
    const std::string report = FormatSnapshotReport(result, verbose);
    const char* status = result.status() == SnapshotStatus::kMatch    ? "match"
                         : result.status() == SnapshotStatus::kDiffer ? "differ"
                                                                      : "error";
    return py::make_tuple(status, report, result.diff_folder);
  });
  m.def("snapshot_update",
        [](const std::string& golden, const std::string& fresh) {
          py::gil_scoped_release release;
          return UpdateSnapshot(golden, fresh);
        });

  m.def("simulate_builtin", [](const Scenario& scenario, bool measure_time) {
    PyRun run{scenario, {}};
    py::gil_scoped_release release;
    run.outcome = RunScenario(scenario, measure_time);
    return run;
  });
  m.def("simulate_callable", [](const Scenario& scenario, py::function function,
                                bool measure_time) {
    return PyRun{scenario, SimulateWithPython(scenario, std::move(function),
                                              measure_time)};
  });
}
