// WriteReport (render/report/report_output.h): draws the runs' figures and
// writes report.md and report.html, embedding the figures and animations it
// has in memory. The report holds no dates or absolute paths, so the same
// runs give the same bytes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "render/figures/run_figures.h"
#include "render/figures/run_figures_3d.h"
#include "render/report/report_document.h"
#include "render/report/report_output.h"
#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/base/number_format.h"
#include "src/run/run_folder.h"
#include "src/scenario/scenario.h"
#include "src/sim/trajectory.h"

namespace safetrack {
namespace {
namespace fs = std::filesystem;

// A run as the report uses it: the request's run, its label and metrics.
struct LoadedRun {
  const RunFolder* files = nullptr;
  std::string label;
  nlohmann::ordered_json metrics;
};

// A run's own label (--label, or a trajectory's file name), else its
// folder's name.
std::string BaseLabel(const RunFolder& run) {
  return run.label.empty() ? FolderName(run.folder) : run.label;
}

// A single run is named by its label, else its controller, so its figures
// do not depend on where the folder is (a snapshot check compares them
// across folders). Runs compared are named by their labels or folders;
// equal names get " (2)", " (3)" ... in order.
void AssignLabels(std::vector<LoadedRun>* runs) {
  if (runs->size() == 1) {
    const RunFolder& run = *runs->front().files;
    runs->front().label = !run.label.empty()
                              ? run.label
                              : std::string(ToString(run.scenario.controller));
    return;
  }
  std::map<std::string, int> taken;
  for (const LoadedRun& run : *runs) ++taken[BaseLabel(*run.files)];
  std::map<std::string, int> seen;
  for (LoadedRun& run : *runs) {
    const std::string name = BaseLabel(*run.files);
    if (taken[name] == 1 || ++seen[name] == 1) {
      run.label = name;
      continue;
    }
    int n = seen[name];
    std::string label;
    do {
      label = name + " (" + std::to_string(n++) + ")";
    } while (taken.count(label) > 0);
    taken[label] = 1;
    run.label = label;
  }
}

// Six significant digits: enough to tell settings apart, short enough to
// read (the exact values are in scenario.toml).
std::string Short(double value) { return FormatSignificant(value, 6); }

std::string Weight(const Eigen::Matrix2d& m) {
  if (m(0, 1) == 0.0 && m(1, 0) == 0.0) {
    if (m(0, 0) == m(1, 1)) return Short(m(0, 0));
    return "diag(" + Short(m(0, 0)) + ", " + Short(m(1, 1)) + ")";
  }
  return "[[" + Short(m(0, 0)) + ", " + Short(m(0, 1)) + "], [" +
         Short(m(1, 0)) + ", " + Short(m(1, 1)) + "]]";
}

std::string ObstacleList(const World& world) {
  std::string obstacles;
  for (const CircleObstacle& o : world.obstacles) {
    if (!obstacles.empty()) obstacles += "; ";
    obstacles += "(" + Short(o.center_x) + ", " + Short(o.center_y) + ") r " +
                 Short(o.radius) + " m";
  }
  for (const PolygonObstacle& polygon : world.polygons) {
    if (!obstacles.empty()) obstacles += "; ";
    obstacles += "polygon";
    for (const PlanarPoint& v : polygon.vertices) {
      obstacles += " (" + Short(v.x) + ", " + Short(v.y) + ")";
    }
  }
  return obstacles.empty() ? "none" : obstacles;
}

// The scenario keys a reader needs to tell runs apart; names are the
// scenario file's keys.
std::vector<ReportValue> Parameters(const Scenario& s) {
  std::vector<ReportValue> out;
  const auto add = [&out](const std::string& name, const std::string& value) {
    out.push_back({name, value, false});
  };
  add("name", s.name);
  add("time.dt", Short(s.dt_seconds) + " s");
  add("steps", std::to_string(s.steps()));
  add("robot.start", "x " + Short(s.start.x) + " m, y " + Short(s.start.y) +
                         " m, θ " + Short(s.start.theta_radians) + " rad");
  add("robot.limits", "v [" + Short(s.limits.v.lower) + ", " +
                          Short(s.limits.v.upper) + "] m/s, ω [" +
                          Short(s.limits.w.lower) + ", " +
                          Short(s.limits.w.upper) + "] rad/s");
  add("noise.stream", std::string(ToString(s.noise)));
  add("noise.sigma", "x " + Short(s.sigma[0]) + " m, y " + Short(s.sigma[1]) +
                         " m, θ " + Short(s.sigma[2]) + " rad");
  add("noise.seed", std::to_string(s.seed));
  add("reference.kind", std::string(ToString(s.reference.kind)));
  add("obstacles", ObstacleList(s.world));
  add("controller.kind", std::string(ToString(s.controller)));
  if (s.controller == ControllerKind::kP) {
    add("p.k_v", Short(s.p.k_v) + " 1/s");
    add("p.k_w", Short(s.p.k_w) + " 1/s");
  } else if (s.controller == ControllerKind::kCec) {
    const CecOptions& c = s.cec;
    add("cec.solver", std::string(ToString(c.solver)));
    add("cec.horizon", std::to_string(c.horizon) + " steps");
    add("cec.gamma", Short(c.gamma));
    add("cec.Q, q, R", Weight(c.Q) + ", " + Short(c.q) + ", " + Weight(c.R));
    add("cec.margin",
        Short(c.margin_m) + " m + " + Short(c.margin_sigma_multiple) + " σ");
    add("cec.max_iterations", std::to_string(c.max_iterations));
  } else if (s.controller == ControllerKind::kGpi) {
    const GpiOptions& g = s.gpi;
    add("gpi.layers", std::string(ToString(g.layers)));
    add("gpi.grid", std::to_string(g.error_points[0]) + " × " +
                        std::to_string(g.error_points[1]) + " × " +
                        std::to_string(g.heading_points) + " states, " +
                        std::to_string(g.v_points) + " × " +
                        std::to_string(g.w_points) + " controls");
    add("gpi.gamma", Short(g.gamma));
    add("gpi.Q, q, R", Weight(g.Q) + ", " + Short(g.q) + ", " + Weight(g.R));
    add("gpi.lookup", std::string(ToString(g.lookup)));
  }
  return out;
}

// What is known of a trajectory from elsewhere: how it was read, what its
// file held, and the world and settings given with it.
std::vector<ReportValue> ImportedParameters(const RunFolder& run) {
  const ImportedRunInfo& info = *run.imported;
  const Scenario& s = run.scenario;
  const auto& samples = run.record.samples;
  std::vector<ReportValue> out;
  const auto add = [&out](const std::string& name, const std::string& value) {
    out.push_back({name, value, false});
  };
  add("source",
      info.source + ", " + std::to_string(samples.size()) + " samples");
  add("time",
      Short(samples.back().t_seconds - samples.front().t_seconds) + " s, " +
          (info.has_time
               ? std::string("from the file")
               : "one sample every " + Short(info.dt_seconds) + " s (--dt)"));
  add("heading",
      info.has_heading ? "from the file" : "from the direction of motion");
  add("reference", run.content.reference ? "from the file" : "none");
  std::string controls = "none";
  if (run.content.controls) {
    controls = run.content.requested ? "v, w and the requested v_cmd, w_cmd"
                                     : "v, w (applied; no requests)";
  }
  add("controls", controls);
  if (!info.extra.empty()) {
    std::string names;
    for (const ImportedSeries& series : info.extra) {
      names += (names.empty() ? "" : ", ") + series.name;
    }
    add("other columns", names);
  }
  add("world", info.world_source.empty()
                   ? std::string("none (no arena, obstacles or collisions)")
                   : info.world_source);
  if (s.world.HasArena()) {
    add("arena", "x [" + Short(s.world.x_limits.lower) + ", " +
                     Short(s.world.x_limits.upper) + "] m, y [" +
                     Short(s.world.y_limits.lower) + ", " +
                     Short(s.world.y_limits.upper) + "] m");
  }
  if (s.world.HasBounds()) add("obstacles", ObstacleList(s.world));
  add("robot.limits", info.scenario_given
                          ? "v [" + Short(s.limits.v.lower) + ", " +
                                Short(s.limits.v.upper) + "] m/s, ω [" +
                                Short(s.limits.w.lower) + ", " +
                                Short(s.limits.w.upper) + "] rad/s"
                          : std::string("not known (no scenario given)"));
  add("cost.Q, q, R, gamma",
      Weight(s.cost.Q) + ", " + Short(s.cost.q) + ", " + Weight(s.cost.R) +
          ", " + Short(s.cost.gamma) +
          (info.scenario_given ? "" : " (safetrack's defaults)"));
  return out;
}

std::string MetricText(const nlohmann::ordered_json& value) {
  if (value.is_null()) return "n/a";  // not measured (--no-timing)
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number_integer() || value.is_boolean()) return value.dump();
  if (!value.is_number()) return value.dump();
  const double x = value.get<double>();
  const double magnitude = std::abs(x);
  char text[32];
  if (x == 0.0 || (magnitude >= 1e-3 && magnitude < 1e9)) {
    std::snprintf(text, sizeof text, "%.4f", x);
  } else {
    std::snprintf(text, sizeof text, "%.3e", x);
  }
  return text;
}

// A run's metrics; a trajectory from elsewhere shows those its data gave
// and names the others once, rather than a column of "n/a".
std::vector<ReportValue> MetricValuesOf(const nlohmann::ordered_json& metrics,
                                        bool imported) {
  std::vector<ReportValue> out;
  std::vector<std::string> unmeasured;
  for (const auto& [key, value] : metrics.items()) {
    if (imported && value.is_null()) {
      // A family of metrics (status_ok, status_failed, ...) named once.
      std::string name = key;
      for (const char* family : {"status_", "solve_us_"}) {
        if (key.rfind(family, 0) == 0) name = std::string(family) + "*";
      }
      if (std::find(unmeasured.begin(), unmeasured.end(), name) ==
          unmeasured.end()) {
        unmeasured.push_back(name);
      }
      continue;
    }
    ReportValue row;
    row.name = key;
    row.value = MetricText(value);
    // Right-aligned whatever the type, so a column reads as one.
    row.numeric = true;
    out.push_back(row);
  }
  if (!unmeasured.empty()) {
    std::string names;
    for (const std::string& name : unmeasured) {
      names += (names.empty() ? "" : ", ") + name;
    }
    out.push_back({"not in the data", names, false});
  }
  return out;
}

std::string Title(const std::vector<LoadedRun>& runs) {
  if (runs.size() == 1 && runs[0].files->imported) {
    return "Trajectory report: " + runs[0].label;
  }
  if (runs.size() == 1) {
    return "Run report: " + runs[0].files->scenario.name + ", controller " +
           std::string(ToString(runs[0].files->scenario.controller));
  }
  std::string title = "Comparison: ";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    title += (i > 0 ? " vs " : "") + runs[i].label;
  }
  return title;
}

// The report page of the runs, their figures and a note on the 3D view.
ReportDocument MakeDocument(const std::vector<LoadedRun>& runs,
                            const std::vector<WrittenFigure>& written,
                            const std::string& note_3d, const fs::path& out) {
  ReportDocument document;
  document.title = Title(runs);
  const bool all_imported =
      std::all_of(runs.begin(), runs.end(),
                  [](const LoadedRun& run) { return run.files->imported; });
  if (all_imported) document.parameters_title = "Data";
  if (runs.size() == 1 && all_imported) {
    document.intro = "A trajectory from elsewhere (" +
                     runs[0].files->imported->source +
                     "): what it holds, the metrics its data gives and its "
                     "figures.";
  }
  for (const LoadedRun& run : runs) {
    const bool imported = run.files->imported.has_value();
    ReportRun& entry = document.runs.emplace_back();
    entry.label = run.label;
    entry.folder = FolderName(run.files->folder);
    entry.parameters = imported ? ImportedParameters(*run.files)
                                : Parameters(run.files->scenario);
    entry.metrics = MetricValuesOf(run.metrics, imported);
    if (!run.files->animation_gif.empty()) {
      const fs::path gif =
          fs::absolute(fs::path(run.files->folder) / "animation.gif");
      entry.animation_path =
          fs::relative(gif, fs::absolute(out)).generic_string();
      entry.animation_gif = run.files->animation_gif;
    }
  }
  for (const WrittenFigure& figure : written) {
    document.figures.push_back(
        {figure.name, figure.title, figure.caption, figure.png, figure.vector});
  }
  if (!note_3d.empty()) document.notes.push_back(note_3d);
  return document;
}

// The files a report writes, relative to its folder.
std::vector<std::string> ReportFiles(const std::vector<WrittenFigure>& written,
                                     const FigureFileOptions& options) {
  std::vector<std::string> files;
  for (const WrittenFigure& figure : written) {
    if (!figure.vector) {
      files.push_back("figures/" + figure.name + ".png");
      continue;
    }
    for (FigureFormat format : options.formats) {
      files.push_back("figures/" + figure.name + "." +
                      FigureFormatExtension(format));
    }
  }
  files.push_back("report.md");
  files.push_back("report.html");
  return files;
}

}  // namespace

std::vector<std::string> WriteReport(const ReportRequest& request) {
  if (request.runs.empty()) {
    throw InputError("report: expected at least one run folder");
  }
  if (request.runs.size() > 1 && request.out_folder.empty()) {
    throw InputError(
        "report: comparing several runs needs --out DIR for the report");
  }
  if (!(request.dpi >= 10.0 && request.dpi <= 1200.0)) {
    throw InputError("report: --dpi: expected a number in [10, 1200], found " +
                     Short(request.dpi));
  }
  const ResolvedFigureStyle style =
      ResolveFigureStyle(request.style, request.dpi, "report: figure style");
  const auto progress = [&request](const std::string& line) {
    if (request.progress) std::cerr << "safetrack report: " << line << "\n";
  };
  std::vector<LoadedRun> runs;
  for (const RunFolder& run : request.runs) {
    runs.push_back({&run, "", nlohmann::ordered_json::parse(run.metrics_json)});
  }
  AssignLabels(&runs);
  const std::string out_folder =
      request.out_folder.empty() ? runs[0].files->folder : request.out_folder;
  const fs::path out(out_folder);

  std::vector<RunFigureInput> inputs;
  for (const LoadedRun& run : runs) {
    inputs.push_back({run.label, &run.files->scenario, &run.files->record,
                      nullptr, run.files->content});
  }
  for (RunFigureInput& input : inputs) {
    if (input.scenario->controller == ControllerKind::kGpi &&
        input.content.controller && request.gpi_solution) {
      input.gpi_solution = request.gpi_solution(*input.scenario);
    }
  }
  const FigureFileOptions options = FigureFileOptionsOf(style);
  const fs::path figures_dir = out / "figures";
  progress("drawing figures into " + figures_dir.string());
  std::vector<WrittenFigure> written =
      WriteRunFigures(inputs, figures_dir.string(), options, style);
  std::string note_3d;
  if (runs.size() == 1) {
    ThrowIfInterrupted();
    progress("drawing the 3D view");
    for (WrittenFigure& figure : WriteRun3dFigures(
             inputs[0], figures_dir.string(), request.view3d, &note_3d)) {
      written.push_back(std::move(figure));
    }
    if (!note_3d.empty()) progress(note_3d);
  }

  const ReportDocument document = MakeDocument(runs, written, note_3d, out);
  ThrowIfInterrupted();
  progress("writing " + (out / "report.md").string() + " and report.html");
  WriteFileAtomically((out / "report.md").string(),
                      FormatReportMarkdown(document));
  WriteFileAtomically((out / "report.html").string(),
                      FormatReportHtml(document));
  return ReportFiles(written, options);
}

}  // namespace safetrack
