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

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/animation/animation_output.h"
#include "render/animation/view3d.h"
#include "render/figures/run_figures.h"
#include "render/figures/sweep_figures_output.h"
#include "render/report/report_output.h"
#include "src/sweep/sweep_figure_settings.h"
#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_runner.h"
#ifdef SAFETRACK_PYTHON_GL
#include "render/gl/gl_view3d.h"
#endif
#include "render/snapshot/snapshot_image_files.h"
#include "render/snapshot/snapshot_page.h"
#include "src/base/csv.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/control/gpi/gpi_controller.h"
#include "src/control/gpi/gpi_policy_file.h"
#include "src/control/gpi/gpi_solver.h"
#include "src/model/random_starts.h"
#include "src/model/reference.h"
#include "src/run/run_folder.h"
#include "src/run/run_job.h"
#include "src/scenario/controllers.h"
#include "src/scenario/scenario.h"
#include "src/scenario/toml_section.h"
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

// Ctrl-C during a long call: while C++ runs, the interpreter cannot act on
// SIGINT, so each long call takes the signal itself (on the main thread,
// where Python handles signals) and the library stops at its next safe
// point (Interrupted, raised as KeyboardInterrupt). A Ctrl-C that came too
// late to stop the call is handed back to Python when it returns.
class InterruptScope {
 public:
  InterruptScope() {
    if (PyGILState_Check() && IsMainThread()) handler_.emplace();
  }
  ~InterruptScope() {
    if (!handler_) return;
    handler_.reset();
    if (InterruptRequested() && std::uncaught_exceptions() == 0) {
      PyErr_SetInterrupt();
    }
  }

 private:
  static bool IsMainThread() {
    const py::module_ threading = py::module_::import("threading");
    return threading.attr("current_thread")().is(
        threading.attr("main_thread")());
  }
  std::optional<ScopedInterruptHandler> handler_;
};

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
    decision->control = {0.0, 0.0};  // stands (within the limits once clipped)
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

// The simulation options for a controller safetrack did not build: "auto"
// filters the built-in planners only, so a user's own controller runs as
// written unless [safety] mode is "on".
SimulationOptions UserControllerOptions(const Scenario& scenario,
                                        bool measure_time) {
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = measure_time;
  if (scenario.safety.mode == SafetyMode::kAuto) options.safety_filter.reset();
  return options;
}

RunOutcome SimulateWithPython(const Scenario& scenario, py::function function,
                              bool measure_time) {
  PythonController controller(std::move(function));
  RunOutcome outcome;
  {
    InterruptScope interrupt;
    py::gil_scoped_release release;
    outcome = RunController(
        scenario, UserControllerOptions(scenario, measure_time), controller);
  }
  controller.RethrowError();
  return outcome;
}

// A simulated run: the scenario it ran and what came of it.
struct PyRun {
  Scenario scenario;
  RunOutcome outcome;
  // What the record holds: all of it for a run safetrack simulated; for
  // one from arrays, what was given (info says how).
  RecordContent content;
  std::optional<ImportedRunInfo> imported;
};

// A run safetrack simulated with the user's controller: all of the record,
// but no margin or tables of the scenario's controller apply to it.
RecordContent UsersController() {
  RecordContent content;
  content.controller = false;
  return content;
}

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

// A run folder read back (`safetrack run`'s or Run.save's).
PyRun LoadRun(const std::string& folder) {
  RunFolder loaded = LoadRunFolder(folder);
  PyRun run{std::move(loaded.scenario),
            {std::move(loaded.record), {}},
            loaded.content,
            std::nullopt};
  if (!ParseMetricsJson(loaded.metrics_json, &run.outcome.metrics)) {
    throw InputError(folder +
                     "/metrics.json: not the metrics safetrack writes");
  }
  return run;
}

// Row r of a C-contiguous (rows, columns) array, or NaN when absent.
double At(const std::optional<py::array_t<double>>& array, py::ssize_t row,
          py::ssize_t column) {
  if (!array) return NAN;
  return array->at(row, column);
}

// A run safetrack did not simulate, from arrays already checked by the
// Python layer: states (N + 1, 3), or (N + 1, 2) with headings from motion
// as a file without them is read; references (N + 1, 3), controls (N, 2)
// and times (N + 1,) each optional. Its world is the scenario's when one
// was given, else none; measured from what it holds, as `safetrack report`
// measures a file.
PyRun RunFromArrays(const Scenario& scenario, bool scenario_given,
                    const py::array_t<double>& states,
                    const std::optional<py::array_t<double>>& references,
                    const std::optional<py::array_t<double>>& controls,
                    const std::optional<py::array_t<double>>& times) {
  PyRun run{scenario, {}, {}, ImportedRunInfo{}};
  if (!scenario_given) run.scenario.world = World::None();
  run.content = {references.has_value(),
                 controls.has_value(),
                 false,
                 false,
                 false,
                 scenario_given,
                 false};
  std::vector<TrajectorySample>& samples = run.outcome.record.samples;
  const py::ssize_t rows = states.shape(0);
  const bool headings = states.shape(1) == 3;
  samples.resize(rows);
  for (py::ssize_t k = 0; k < rows; ++k) {
    TrajectorySample& s = samples[k];
    s.step = static_cast<int>(k);
    s.t_seconds = times ? times->at(k) : k * scenario.dt_seconds;
    s.pose = {states.at(k, 0), states.at(k, 1),
              headings ? states.at(k, 2) : 0.0};
    s.reference = {At(references, k, 0), At(references, k, 1),
                   At(references, k, 2)};
    if (controls && k + 1 < rows) {
      s.has_control = true;
      s.control = {controls->at(k, 0), controls->at(k, 1)};
      s.requested = s.control;
    }
  }
  if (!headings) {
    std::vector<Pose*> poses;
    for (TrajectorySample& s : samples) poses.push_back(&s.pose);
    HeadingsFromMotion(poses);
  }
  ImportedRunInfo& info = *run.imported;
  info.source = "NumPy arrays";
  info.has_heading = headings;
  info.has_time = times.has_value();
  info.dt_seconds = scenario.dt_seconds;
  info.scenario_given = scenario_given;
  if (scenario_given) info.world_source = "scenario=";
  run.outcome.metrics =
      MeasureRun(run.scenario, run.outcome.record, "external", run.content);
  return run;
}

// The environment's side of one step: the sample taken and what it cost.
struct EnvStep {
  Pose pose;                 // x_{k+1}
  Pose reference;            // r_{k+1}
  Control control;           // u_k as applied
  double stage_cost = 0.0;   // l(e_k, u_k)
  double clearance_m = 0.0;  // of x_{k+1}
  bool safety_intervened = false;
  bool finished = false;
  int step = 0;  // k + 1
};

// A closed loop driven one control at a time (the Python Env).
class PyEnv {
 public:
  explicit PyEnv(Scenario scenario)
      : scenario_(std::move(scenario)),
        reference_(MakeReference(scenario_.reference, scenario_.dt_seconds)) {}

  void Reset(std::uint64_t seed, const Pose& start) {
    SimulationOptions options = UserControllerOptions(scenario_, false);
    options.seed = seed;
    options.start = start;
    seed_ = seed;
    simulation_.emplace(options, *reference_);
  }

  EnvStep Step(double v, double w) {
    Simulation& simulation = Started();
    ControlDecision decision;
    decision.control = {v, w};
    const TrajectorySample& taken = simulation.Advance(decision);
    EnvStep out;
    out.control = taken.control;
    out.safety_intervened = taken.safety_intervened;
    out.stage_cost = scenario_.cost.Tracking(taken.pose, taken.reference) +
                     scenario_.cost.Effort(taken.control);
    const TrajectorySample& now = simulation.record().samples.back();
    out.pose = now.pose;
    out.reference = now.reference;
    out.clearance_m = scenario_.world.Clearance(now.pose.x, now.pose.y);
    out.finished = simulation.finished();
    out.step = now.step;
    return out;
  }

  const TrajectorySample& Current() {
    return Started().record().samples.back();
  }
  double Clearance() {
    const Pose& p = Current().pose;
    return scenario_.world.Clearance(p.x, p.y);
  }

  PyRun Record() {
    PyRun run{
        scenario_, {Started().record(), {}}, UsersController(), std::nullopt};
    run.scenario.seed = seed_;
    run.outcome.metrics =
        MeasureRun(run.scenario, run.outcome.record, "python");
    return run;
  }

  const Scenario& scenario() const { return scenario_; }

 private:
  Simulation& Started() {
    if (!simulation_) {
      throw std::logic_error("call reset() before step()");
    }
    return *simulation_;
  }

  Scenario scenario_;
  std::unique_ptr<Reference> reference_;
  std::optional<Simulation> simulation_;
  std::uint64_t seed_ = 0;
};

// A GPI problem with its solution, solved in memory or read from a file.
struct PyPolicy {
  Scenario scenario;
  GpiProblem problem;
  std::shared_ptr<const GpiSolution> solution;
};

PyPolicy SolveScenarioGpi(const Scenario& scenario, int threads) {
  PyPolicy policy{scenario, MakeScenarioGpiProblem(scenario), nullptr};
  GpiSolveOptions options;
  options.threads = threads;
  InterruptScope interrupt;
  py::gil_scoped_release release;
  policy.solution =
      std::make_shared<const GpiSolution>(SolveGpi(policy.problem, options));
  return policy;
}

// The solution simulate(controller="gpi"), figures and reports use: the
// session's, one per problem (GpiSolutions without the file cache: the
// module writes only where it is asked to), or gpi.policy's file when the
// scenario names one, as the CLI reads it. Solved with the GIL released;
// the mutex keeps the shared cache to one solve at a time.
std::shared_ptr<const GpiSolution> ScenarioGpiSolution(
    const Scenario& scenario, const GpiProblem& problem) {
  static std::mutex mutex;
  static GpiSolutions session(nullptr, /*file_cache=*/false);
  InterruptScope interrupt;
  py::gil_scoped_release release;
  const std::lock_guard<std::mutex> lock(mutex);
  return session.For(scenario, problem);
}

RunOutcome SimulateGpi(const Scenario& scenario, const GpiProblem& problem,
                       const GpiSolution& solution, bool measure_time) {
  const GpiController controller(problem, solution, scenario.limits,
                                 MakeCecController(scenario));
  SimulationOptions options = MakeSimulationOptions(scenario);
  options.measure_time = measure_time;
  InterruptScope interrupt;
  py::gil_scoped_release release;
  return RunController(scenario, options, controller);
}

// The 3D view when the module is built with OpenGL, else null (a request
// for it then says so, as the CLI does).
const View3d* ModuleView3d() {
#ifdef SAFETRACK_PYTHON_GL
  static const GlView3d view;
  return &view;
#else
  return nullptr;
#endif
}

// Draws `run` with the [render] settings of `settings` (the run's own
// scenario with the caller's overrides) and, when `size` is not empty, its
// "WxH": a GIF, a folder of frames, or the one frame of `step` (>= 0).
// `compared` runs are drawn in the same frames, named by `labels` (the
// main run's first), overlaid or in a grid of panels (`layout`).
std::vector<std::string> RenderRun(const PyRun& run, const Scenario& settings,
                                   const std::string& path, int step,
                                   const std::string& size,
                                   const std::vector<const PyRun*>& compared,
                                   const std::vector<std::string>& labels,
                                   const std::string& layout) {
  AnimationRequest request;
  const std::optional<RunLayout> chosen = ValueOf(kRunLayoutNames, layout);
  if (!chosen) {
    throw InputError("layout: expected overlay or grid, found '" + layout +
                     "'");
  }
  request.layout = *chosen;
  request.record = &run.outcome.record;
  request.world = &settings.world;
  request.settings = settings.render;
  if (!size.empty()) {
    ParseImageSizeOrThrow(size, "size", &request.settings.width_px,
                          &request.settings.height_px);
  }
  request.margin_m = run.content.controller ? DrawnMargin(settings) : 0.0;
  request.view3d = ModuleView3d();
  if (!compared.empty()) {
    request.label = labels.at(0);
    for (std::size_t i = 0; i < compared.size(); ++i) {
      request.compared.push_back(
          {&compared[i]->outcome.record, labels.at(i + 1)});
    }
  }
  const int rows = static_cast<int>(run.outcome.record.samples.size());
  InterruptScope interrupt;
  py::gil_scoped_release release;
  if (step >= 0) {
    WriteFrame(request, step, path);
    return {path};
  }
  CheckAnimationCost(request.settings, rows, path);
  return WriteAnimation(request, path);
}

// The GPI solutions of the GPI runs among `runs`, by problem hash, obtained
// with the GIL held (ScenarioGpiSolution may solve) before anything draws.
std::map<std::uint64_t, std::shared_ptr<const GpiSolution>> RunSolutions(
    const std::vector<const PyRun*>& runs) {
  std::map<std::uint64_t, std::shared_ptr<const GpiSolution>> solutions;
  for (const PyRun* run : runs) {
    if (run->scenario.controller != ControllerKind::kGpi ||
        run->outcome.metrics.controller != ToString(ControllerKind::kGpi)) {
      continue;
    }
    const GpiProblem problem = MakeScenarioGpiProblem(run->scenario);
    solutions[ProblemHash(problem)] =
        ScenarioGpiSolution(run->scenario, problem);
  }
  return solutions;
}

std::shared_ptr<const GpiSolution> FindSolution(
    const std::map<std::uint64_t, std::shared_ptr<const GpiSolution>>&
        solutions,
    const Scenario& scenario) {
  if (scenario.controller != ControllerKind::kGpi) return nullptr;
  const auto found =
      solutions.find(ProblemHash(MakeScenarioGpiProblem(scenario)));
  return found == solutions.end() ? nullptr : found->second;
}

// A figure style as Python gives it: None, a preset's name ("column"), or a
// mapping of the sweep file's [figures] style keys (the package turns NumPy
// scalars into Python's), read and validated as that table is, the argument
// `name` opening the messages. Called with the GIL held.
FigureStyle StyleFromPython(const py::object& style, const std::string& name) {
  if (style.is_none()) return {};
  toml::table table;
  if (py::isinstance<py::str>(style)) {
    table.insert("style", style.cast<std::string>());
  } else if (py::isinstance<py::dict>(style)) {
    for (const auto& [key, value] : style.cast<py::dict>()) {
      const std::string field = py::str(key);
      if (py::isinstance<py::bool_>(value)) {
        table.insert(field, value.cast<bool>());
      } else if (py::isinstance<py::int_>(value)) {
        table.insert(field, value.cast<std::int64_t>());
      } else if (py::isinstance<py::float_>(value)) {
        table.insert(field, value.cast<double>());
      } else if (py::isinstance<py::str>(value)) {
        table.insert(field, value.cast<std::string>());
      } else {
        throw InputError(name + ": " + field +
                         ": expected a string, a number or a bool, found " +
                         std::string(py::str(py::type::of(value))));
      }
    }
  } else {
    throw InputError(name +
                     ": expected None, a style (\"screen\", \"column\", "
                     "\"page\") or a dict of its keys");
  }
  const TomlSection section(table, "", name, /*report_lines=*/false);
  section.AllowOnly(
      {"style", "width", "height", "font_size", "dpi", "text_as_text"});
  return ReadFigureStyleKeys(section);
}

// The figures `safetrack report` draws, of one run or of runs compared.
std::vector<std::string> WriteFigures(const std::vector<const PyRun*>& runs,
                                      const std::vector<std::string>& labels,
                                      const std::string& folder, double dpi,
                                      const py::object& style_object) {
  const ResolvedFigureStyle style = ResolveFigureStyle(
      StyleFromPython(style_object, "style"), dpi, "figures");
  const auto solutions = RunSolutions(runs);
  std::vector<RunFigureInput> inputs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PyRun& run = *runs[i];
    inputs.push_back({labels.at(i), &run.scenario, &run.outcome.record,
                      run.outcome.metrics.controller == "gpi"
                          ? FindSolution(solutions, run.scenario)
                          : nullptr,
                      run.content});
  }
  const FigureFileOptions options = FigureFileOptionsOf(style);
  InterruptScope interrupt;
  py::gil_scoped_release release;
  std::vector<std::string> written;
  for (const WrittenFigure& figure :
       WriteRunFigures(inputs, folder, options, style)) {
    for (const char* extension : {"png", "svg", "pdf"}) {
      if (!figure.vector && std::string(extension) != "png") continue;
      written.push_back(folder + "/" + figure.name + "." + extension);
    }
  }
  return written;
}

// The report page (report.md, report.html and its figures) of one run or
// of runs compared, into `folder`.
std::vector<std::string> WriteRunsReport(const std::vector<const PyRun*>& runs,
                                         const std::vector<std::string>& labels,
                                         const std::string& folder, double dpi,
                                         const py::object& style) {
  const auto solutions = RunSolutions(runs);
  ReportRequest request;
  request.style = StyleFromPython(style, "style");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunFolder run;
    // One run's report names the folder it is in; runs compared, by label.
    run.folder = runs.size() == 1 ? folder : labels.at(i);
    run.scenario = runs[i]->scenario;
    run.record = runs[i]->outcome.record;
    run.content = runs[i]->content;
    run.imported = runs[i]->imported;
    if (run.imported) run.label = labels.at(i);
    run.metrics_json = FormatMetricsJson(runs[i]->outcome.metrics);
    request.runs.push_back(std::move(run));
  }
  request.out_folder = folder;
  request.dpi = dpi;
  request.gpi_solution = [&solutions](const Scenario& scenario) {
    return FindSolution(solutions, scenario);
  };
  request.view3d = ModuleView3d();
  InterruptScope interrupt;
  py::gil_scoped_release release;
  std::vector<std::string> written = WriteReport(request);
  for (std::string& name : written) name = folder + "/" + name;
  return written;
}

// A sweep as `safetrack sweep` runs one (its text parsed with the sweep
// file's validation; paths in it relative to `base_folder`), into `folder`,
// GPI policies solved in memory; then, unless `figures` is false, its
// figures. Returns the records as columns (case, seed and every metric),
// the summary and the figures written.
py::tuple RunPythonSweep(const std::string& text, const std::string& source,
                         const std::string& base_folder,
                         const std::string& folder, int jobs, int timing_jobs,
                         int seed_count, std::uint64_t first_seed,
                         bool measure_time, bool figures,
                         const std::vector<std::string>& figure_metrics,
                         const py::object& figure_style) {
  SweepLoadOptions load;
  load.seed_count = seed_count;
  load.first_seed = first_seed;
  load.measure_time = measure_time;
  const ExpandedSweep sweep = ParseSweep(text, source, base_folder, load);
  // Checked before any run, as the command line's flags are (the style as
  // it is read).
  CheckSweepFigureMetrics(sweep.plan, figure_metrics, "figure_metrics");
  const FigureStyle style = StyleFromPython(figure_style, "figure_style");
  SweepRunOptions options;
  options.jobs = jobs;
  options.timing_jobs = timing_jobs;
  options.gpi_file_cache = false;
  SweepRunReport report;
  SweepFiguresReport drawn;
  {
    InterruptScope interrupt;
    py::gil_scoped_release release;
    report = RunSweep(sweep, folder, options);
    if (figures) {
      SweepFigureRequest request;
      request.plan = &sweep.plan;
      request.records = &report.records;
      request.metrics = SweepFigureMetrics(sweep.plan, figure_metrics);
      request.style = style;
      request.seed = sweep.plan.seeds.front();
      GpiSolutions solutions(nullptr, /*file_cache=*/false);
      const CaseTrajectories runs =
          SimulateCasesAtSeed(sweep.scenarios, request.seed, &solutions);
      for (std::size_t c = 0; c < runs.scenarios.size(); ++c) {
        request.trajectories.push_back({&runs.scenarios[c], &runs.records[c]});
      }
      drawn = WriteSweepFigures(request, folder);
    }
  }
  py::dict columns;
  py::list cases;
  py::array_t<std::uint64_t> seeds(report.records.size());
  std::uint64_t* seed = seeds.mutable_data();
  for (const RunRecord& record : report.records) {
    cases.append(record.case_name);
    *seed++ = record.seed;
  }
  columns["case"] = cases;
  // The plan's columns (grid axes, `columns` keys): numbers as a float
  // array when every value is one, else the values' text.
  const SweepPlan& plan = sweep.plan;
  for (std::size_t k = 0; k < plan.column_names.size(); ++k) {
    std::vector<double> numbers;
    py::list texts;
    bool numeric = true;
    for (const RunRecord& record : report.records) {
      const std::string& text = plan.cases[plan.case_of(record.run)].columns[k];
      double number = 0.0;
      numeric = numeric && ParseCsvNumber(text, &number);
      numbers.push_back(number);
      texts.append(text);
    }
    if (numeric) {
      columns[plan.column_names[k].c_str()] =
          py::array_t<double>(numbers.size(), numbers.data());
    } else {
      columns[plan.column_names[k].c_str()] = texts;
    }
  }
  columns["seed"] = seeds;
  for (const MetricField& field : MetricFields()) {
    py::array_t<double> values(report.records.size());
    double* value = values.mutable_data();
    for (const RunRecord& record : report.records) {
      *value++ = field.get(record.metrics);
    }
    columns[field.name.c_str()] = values;
  }
  return py::make_tuple(columns, report.summary_markdown, drawn.written,
                        report.executed, report.recorded);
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
           [](Scenario& s, const std::vector<std::string>& assignments) {
             ApplyOverrides(assignments, &s);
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
                             [](const Scenario& s) { return s.dt_seconds; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def_property_readonly(
          "controller",
          [](const Scenario& s) { return std::string(ToString(s.controller)); })
      .def_property_readonly(
          "limits",
          [](const Scenario& s) {
            return py::make_tuple(
                py::make_tuple(s.limits.v.lower, s.limits.v.upper),
                py::make_tuple(s.limits.w.lower, s.limits.w.upper));
          })
      .def_property_readonly(
          "arena",
          [](const Scenario& s) {
            return py::make_tuple(
                py::make_tuple(s.world.x_limits.lower, s.world.x_limits.upper),
                py::make_tuple(s.world.y_limits.lower, s.world.y_limits.upper));
          })
      .def_property_readonly(
          "start", [](const Scenario& s) { return PoseArray(s.start); });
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
      .def_property_readonly(
          "plans",
          [](const PyRun& run) {
            py::list plans;
            for (const TrajectorySample& s : run.outcome.record.samples) {
              if (!s.has_control) continue;
              py::array_t<double> plan({s.plan_poses.size(), std::size_t{3}});
              double* out = plan.mutable_data();
              for (const Pose& pose : s.plan_poses) {
                *out++ = pose.x;
                *out++ = pose.y;
                *out++ = pose.theta_radians;
              }
              plans.append(std::move(plan));
            }
            return plans;
          })
      .def_property_readonly(
          "safety",
          [](const PyRun& run) {
            std::vector<bool> flags;
            for (const TrajectorySample& s : run.outcome.record.samples) {
              if (s.has_control) flags.push_back(s.safety_intervened);
            }
            return flags;
          })
      .def("metrics_json",
           [](const PyRun& run) {
             return FormatMetricsJson(run.outcome.metrics);
           })
      .def("save",
           [](const PyRun& run, const std::string& folder) {
             return WriteRunFiles(run.scenario, run.outcome, folder);
           })
      .def("render", &RenderRun);

  // A snapshot check as `safetrack snapshot check` makes it: tolerances
  // from GOLDEN/snapshot.toml, then the assignments; returns the status
  // ("match", "differ" or "error"), the report, the diff folder and the
  // review page (written when `html_folder` is given, else "").
  m.def("snapshot_check", [](const std::string& golden,
                             const std::string& fresh,
                             const std::vector<std::string>& assignments,
                             const std::string& diff_folder, bool write_diffs,
                             bool verbose, bool include_timing,
                             const std::string& html_folder) {
    SnapshotCheckOptions options;
    options.tolerances = LoadSnapshotOptions(golden);
    for (const std::string& assignment : assignments) {
      ApplySnapshotOverride(assignment, &options.tolerances);
    }
    if (include_timing) options.tolerances.IncludeTiming();
    options.diff_folder = diff_folder;
    options.write_diffs = write_diffs;
    options.keep_figures = !html_folder.empty();
    const std::string page =
        html_folder.empty()
            ? ""
            : (std::filesystem::path(html_folder) / "index.html").string();
    SnapshotCheckResult result;
    {
      InterruptScope interrupt;
      py::gil_scoped_release release;
      result = CheckSnapshot(golden, fresh, options, SnapshotImageFiles());
      if (!page.empty()) WriteFileAtomically(page, FormatSnapshotPage(result));
    }
    const std::string report = FormatSnapshotReport(result, verbose);
    const char* status = result.status() == SnapshotStatus::kMatch    ? "match"
                         : result.status() == SnapshotStatus::kDiffer ? "differ"
                                                                      : "error";
    return py::make_tuple(status, report, result.diff_folder, page);
  });
  m.def("snapshot_update", [](const std::string& golden,
                              const std::string& fresh, bool include_timing) {
    // As `safetrack snapshot update`: a new golden has no snapshot.toml.
    SnapshotOptions options = std::filesystem::exists(golden)
                                  ? LoadSnapshotOptions(golden)
                                  : SnapshotOptions{};
    if (include_timing) options.IncludeTiming();
    InterruptScope interrupt;
    py::gil_scoped_release release;
    return UpdateSnapshot(golden, fresh, options);
  });

  m.def("simulate_builtin", [](const Scenario& scenario, bool measure_time) {
    PyRun run{scenario, {}, {}, std::nullopt};
    InterruptScope interrupt;
    py::gil_scoped_release release;
    run.outcome = RunScenario(scenario, measure_time);
    return run;
  });
  m.def("simulate_callable",
        [](const Scenario& scenario, py::function function, bool measure_time) {
          return PyRun{
              scenario,
              SimulateWithPython(scenario, std::move(function), measure_time),
              UsersController(), std::nullopt};
        });

  using DoubleArray =
      py::array_t<double, py::array::c_style | py::array::forcecast>;
  m.def("load_run", &LoadRun);
  m.def("run_from_arrays", [](const Scenario& scenario, bool scenario_given,
                              const DoubleArray& states,
                              const std::optional<DoubleArray>& references,
                              const std::optional<DoubleArray>& controls,
                              const std::optional<DoubleArray>& times) {
    auto plain = [](const std::optional<DoubleArray>& a) {
      return a ? std::optional<py::array_t<double>>(*a) : std::nullopt;
    };
    return RunFromArrays(scenario, scenario_given, states, plain(references),
                         plain(controls), plain(times));
  });
  m.def("random_free_starts", [](const Scenario& scenario, int count,
                                 std::uint64_t seed, double min_clearance) {
    const std::vector<Pose> starts =
        RandomFreeStarts(scenario.world, count, seed, min_clearance);
    py::array_t<double> out({starts.size(), std::size_t{3}});
    double* p = out.mutable_data();
    for (const Pose& pose : starts) {
      *p++ = pose.x;
      *p++ = pose.y;
      *p++ = pose.theta_radians;
    }
    return out;
  });

  py::class_<PyEnv>(m, "_Env")
      .def(py::init<Scenario>())
      .def(
          "reset",
          [](PyEnv& env, std::uint64_t seed, double x, double y, double theta) {
            env.Reset(seed, {x, y, theta});
          })
      .def("step",
           [](PyEnv& env, double v, double w) {
             const EnvStep s = env.Step(v, w);
             return py::make_tuple(
                 py::make_tuple(s.pose.x, s.pose.y, s.pose.theta_radians,
                                s.reference.x, s.reference.y,
                                s.reference.theta_radians),
                 s.stage_cost, s.clearance_m, s.safety_intervened,
                 py::make_tuple(s.control.v, s.control.w_radians), s.finished,
                 s.step);
           })
      .def("current",
           [](PyEnv& env) {
             const TrajectorySample& s = env.Current();
             return py::make_tuple(
                 py::make_tuple(s.pose.x, s.pose.y, s.pose.theta_radians,
                                s.reference.x, s.reference.y,
                                s.reference.theta_radians),
                 env.Clearance(), s.step);
           })
      .def("record", &PyEnv::Record);

  py::class_<PyPolicy>(m, "_Policy")
      .def("save",
           [](const PyPolicy& p, const std::string& path) {
             WriteGpiPolicy(path, p.problem, *p.solution);
           })
      .def("value",
           [](const PyPolicy& p, int layer, double ex, double ey, double eh) {
             return InterpolatedValue(p.problem, p.solution->value, layer, ex,
                                      ey, eh);
           })
      .def_property_readonly(
          "layer_count",
          [](const PyPolicy& p) { return p.problem.layer_count(); })
      .def_property_readonly(
          "shape",
          [](const PyPolicy& p) {
            return py::make_tuple(
                p.problem.layer_count(), p.problem.x_axis.size(),
                p.problem.y_axis.size(), p.problem.heading_axis.size());
          })
      .def_property_readonly("values",
                             [](const PyPolicy& p) {
                               return py::array_t<double>(
                                   p.solution->value.size(),
                                   p.solution->value.data());
                             })
      .def_property_readonly(
          "controls",
          [](const PyPolicy& p) {
            py::array_t<double> out(
                {p.solution->policy.size(), std::size_t{2}});
            double* o = out.mutable_data();
            for (const std::uint16_t index : p.solution->policy) {
              const Control u = p.problem.ControlAt(index);
              *o++ = u.v;
              *o++ = u.w_radians;
            }
            return out;
          })
      .def_property_readonly("axes",
                             [](const PyPolicy& p) {
                               return py::make_tuple(
                                   p.problem.x_axis.nodes(),
                                   p.problem.y_axis.nodes(),
                                   p.problem.heading_axis.nodes());
                             })
      .def_property_readonly(
          "iterations",
          [](const PyPolicy& p) { return p.solution->iterations; })
      .def_property_readonly(
          "converged", [](const PyPolicy& p) { return p.solution->converged; })
      .def_property_readonly(
          "residual", [](const PyPolicy& p) { return p.solution->residual; })
      .def_property_readonly(
          "seconds", [](const PyPolicy& p) { return p.solution->seconds; })
      .def_property_readonly("scenario",
                             [](const PyPolicy& p) { return p.scenario; })
      .def("summary", [](const PyPolicy& p) {
        return FormatGpiSolveSummary(p.problem, *p.solution);
      });
  m.def("solve_gpi", &SolveScenarioGpi);
  m.def("load_policy", [](const std::string& path, const Scenario& scenario) {
    PyPolicy policy{scenario, MakeScenarioGpiProblem(scenario), nullptr};
    policy.solution = std::make_shared<const GpiSolution>(
        ReadGpiPolicy(path, policy.problem));
    return policy;
  });
  m.def("simulate_gpi", [](const Scenario& scenario, const PyPolicy* policy,
                           bool measure_time) {
    if (policy != nullptr) {
      const std::uint64_t solved = ProblemHash(policy->problem);
      const std::uint64_t wanted =
          ProblemHash(MakeScenarioGpiProblem(scenario));
      if (solved != wanted) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "the policy was solved for another scenario (problem "
                      "hash %016llx, this scenario's is %016llx); solve it "
                      "for this one with solve_gpi(scenario)",
                      static_cast<unsigned long long>(solved),
                      static_cast<unsigned long long>(wanted));
        throw InputError(text);
      }
      return PyRun{scenario,
                   SimulateGpi(scenario, policy->problem, *policy->solution,
                               measure_time),
                   {},
                   std::nullopt};
    }
    const GpiProblem problem = MakeScenarioGpiProblem(scenario);
    return PyRun{
        scenario,
        SimulateGpi(scenario, problem, *ScenarioGpiSolution(scenario, problem),
                    measure_time),
        {},
        std::nullopt};
  });
  m.def("write_figures", &WriteFigures);
  m.def("write_report", &WriteRunsReport);
  m.def("sweep", &RunPythonSweep);
}
