// The safetrack subcommands. Each Add*Command registers its flags on the
// app and returns the subcommand (src/cli/flags.cc); Run* executes it once
// parsed (src/cli/*_command.cc). User errors
// are thrown as InputError and become exit code 2 in main().
#ifndef SAFETRACK_SRC_CLI_COMMANDS_H_
#define SAFETRACK_SRC_CLI_COMMANDS_H_

#include <string>
#include <vector>

#include "render/figures/sweep_figures_output.h"
#include "src/cli/view3d.h"
#include "src/run/run_folder.h"
#include "src/scenario/figure_style.h"
#include "src/scenario/render_settings.h"
#include "src/scenario/scenario.h"
#include "src/sweep/sweep_plan.h"
#include "src/sweep/sweep_runner.h"

// CLI11 is included by src/cli/flags.cc alone, which defines every Add*
// and AddTo below; the commands see plain flag values.
namespace CLI {
class App;
}  // namespace CLI

namespace safetrack {

// Flags that change how a run is drawn, shared by `run` and `render`; they
// override the scenario's [render] section.
struct RenderFlags {
  double fps = 0.0;
  int stride = 0;
  int loop = -1;
  std::string size;
  void AddTo(CLI::App* command);
  void ApplyTo(RenderSettings* settings) const;
};

// Flags of the 3D view, shared by `run` and `render` (src/cli/common_flags.cc);
// they override the scenario's [render] keys of the same meaning.
struct ViewFlags {
  std::string view;                 // render.view: top or 3d
  std::string camera;               // render.camera
  double fov = 0.0;                 // render.fov
  std::vector<double> eye, target;  // render.camera_eye, camera_target
  std::string gl;                   // render.gl
  int msaa = 0;                     // render.msaa
  std::string background;           // render.colors.background
  void AddTo(CLI::App* command);
  void ApplyTo(RenderSettings* settings) const;
};

struct ScenarioFlags {
  std::string path;
  std::vector<std::string> overrides;
  void AddTo(CLI::App* command);
  // The default scenario, or `fallback_path` if no --scenario is given and
  // that file exists, then the file, then --set in order.
  Scenario Resolve(const std::string& fallback_path = "") const;
};

struct RunFlags {
  ScenarioFlags scenario;
  RenderFlags render;
  ViewFlags view;
  std::string controller;
  std::string noise;
  std::string out_folder;
  long long seed = -1;
  int steps = 0;
  bool no_timing = false;
  bool no_gif = false;
  bool frames = false;
  bool no_report = false;
  bool quiet = false;
  std::string policy;                     // GPI policy file (gpi.policy)
  std::vector<std::string> command_line;  // argv, recorded in run.json
};

// How `render` and `report` read trajectories from elsewhere, and name them.
struct TrajectoryInputFlags {
  std::vector<std::string> labels;  // --label, one per trajectory
  std::string align = "start";      // --align: start or none
  std::string world_path;           // --world: a world alone
  std::string format;               // --format: auto, csv, tsv, tum, jsonl
  double dt_seconds = 0.0;          // --dt: 0 takes the scenario's
  bool degrees = false;
  void AddTo(CLI::App* command);
  // The label of input i of `inputs`: --label's, else its default. Throws
  // InputError when --label is given but not once per input.
  std::string LabelOf(const std::vector<std::string>& inputs,
                      std::size_t i) const;
  // The import options and context of a file: `scenario` (given tells
  // whether --scenario or --set named one) and --world's or its world.
  TrajectoryInputOptions Options(const Scenario& scenario, bool given,
                                 const ScenarioFlags& scenario_flags) const;
};

struct RenderCommandFlags {
  // Trajectory files or run folders: the first drawn as the run, the others
  // compared with it in the same frames.
  std::vector<std::string> trajectory_paths;
  TrajectoryInputFlags input;
  std::string layout = "overlay";  // --layout: overlay or grid
  ScenarioFlags scenario;
  RenderFlags render;
  ViewFlags view;
  std::string out;
  int step = -1;
  bool quiet = false;
};

CLI::App* AddRunCommand(CLI::App* app, RunFlags* flags);
int RunRunCommand(const RunFlags& flags);

CLI::App* AddRenderCommand(CLI::App* app, RenderCommandFlags* flags);
int RunRenderCommand(const RenderCommandFlags& flags);

struct GpiFlags {
  ScenarioFlags scenario;
  std::string out;
  bool quiet = false;
};

CLI::App* AddGpiCommand(CLI::App* app, GpiFlags* flags);
int RunGpiCommand(const GpiFlags& flags);

struct SnapshotFlags {
  std::string golden;
  std::string run;
  std::string junit;
  std::string diff_folder;
  std::string html_folder;             // --html: the review page's folder
  std::vector<std::string> overrides;  // --set, snapshot.toml keys
  std::vector<std::string> ignore;
  double abs = -1.0;  // negative: not given
  double rel = -1.0;
  double max_fraction = -1.0;
  int pixel_threshold = -1;
  bool no_diff = false;
  bool verbose = false;
  bool quiet = false;
  bool update = false;          // `snapshot update` was given (else `check`)
  bool include_timing = false;  // compare and store timing data too
  bool allow_extra_columns = false;
  // `snapshot replay GOLDEN`: the scenario (default GOLDEN/scenario.toml),
  // its overrides and the tolerances.
  bool replay = false;
  std::string scenario;
  std::vector<std::string> scenario_overrides;
  double control_tolerance = 1e-5;
  double state_tolerance = 1e-9;
};

CLI::App* AddSnapshotCommand(CLI::App* app, SnapshotFlags* flags);
// Exit code 0 match, 1 differ, 2 cannot compare.
int RunSnapshotCommand(const SnapshotFlags& flags);

// How figures are sized (src/scenario/figure_style.h), shared by `sweep`,
// `merge` and `report`; each over the sweep file's [figures] key of the same
// meaning. Empty or zero: not given.
struct FigureStyleFlags {
  std::string style;          // --figure-style: screen, column, page
  std::string width;          // --figure-width: 3.5in, 252pt, 8.9cm, 89mm
  std::string height;         // --figure-height
  double font_size = 0.0;     // --font-size, points
  double dpi = 0.0;           // --dpi, the PNGs'
  bool text_as_text = false;  // --text-as-text: SVG <text>, font embedded
  void AddTo(CLI::App* command);
  // The style asked; throws InputError naming the flag for a bad value.
  FigureStyle Style() const;
};

// The figures of a whole sweep, shared by `sweep`, `merge` and `report` of a
// sweep folder (src/cli/sweep_command.cc).
struct SweepFigureFlags {
  long long seed = -1;  // the trajectories' seed; -1: the plan's first
  // --figure-metric, repeatable ("all": every summarized metric); empty:
  // SweepFigureMetrics' default.
  std::vector<std::string> metrics;
  bool none = false;  // --no-figures
  FigureStyleFlags style;
  // The choices and the style.
  void AddTo(CLI::App* command);
  // --figure-seed, --figure-metric and --no-figures alone, for `report`,
  // whose style flags are its own (ReportFlags::figure_style).
  void AddChoicesTo(CLI::App* command);
};

struct SweepFlags {
  std::string file;
  std::string out;
  std::string shard;  // "I/N"; empty: from the Slurm array, else 0/1
  int jobs = 0;
  int timing_jobs = 0;  // 0: as many as --jobs
  std::string seeds;    // "N" or "FIRST-LAST"; empty: the file's
  bool keep_runs = false;
  bool no_timing = false;
  bool quiet = false;
  SweepFigureFlags figures;
};

CLI::App* AddSweepCommand(CLI::App* app, SweepFlags* flags);
int RunSweepCommand(const SweepFlags& flags);

struct MergeFlags {
  std::vector<std::string> folders;
  std::string out;
  std::size_t max_runs = kDefaultMaxSweepRuns;
  bool quiet = false;
  SweepFigureFlags figures;
};

CLI::App* AddMergeCommand(CLI::App* app, MergeFlags* flags);

// Throws InputError unless every requested metric is summarized (or
// "all"), the seed is one of the plan's and the style flags are valid,
// before any run is spent on a sweep that cannot be drawn as asked.
void CheckFigureFlags(const SweepPlan& plan, const SweepFigureFlags& flags);
// The request for a sweep's figures: its plan and records, the metric and
// seed `flags` choose, and every case simulated again at that seed (the
// records keep metrics, not trajectories) into `runs`, which the request
// points into. Timing is off in these runs: paths without timing are
// reproducible.
SweepFigureRequest SweepFiguresOf(const SweepPlan& plan,
                                  const std::vector<Scenario>& cases,
                                  const std::vector<RunRecord>& records,
                                  const SweepFigureFlags& flags,
                                  CaseTrajectories* runs);
int RunMergeCommand(const MergeFlags& flags);

struct SurfaceFlags {
  std::string input;
  std::string out;
  int layer = 0;
  int heading = -1;
  bool log_scale = false;
  std::string size = "800x600";
  std::string gl = "auto";
  int msaa = 4;
  double azimuth = -60.0;
  double elevation = 35.0;
  bool quiet = false;
};

CLI::App* AddSurfaceCommand(CLI::App* app, SurfaceFlags* flags);
int RunSurfaceCommand(const SurfaceFlags& flags);

struct ReportFlags {
  // Run folders, trajectory files, or folders holding a trajectory.csv.
  std::vector<std::string> run_folders;
  TrajectoryInputFlags input;
  ScenarioFlags scenario;
  std::string out;
  FigureStyleFlags figure_style;
  bool quiet = false;
  std::vector<std::string> command_line;  // argv, recorded in run.json
  // For a sweep folder: the figures' metrics and seed (its style is
  // figure_style).
  SweepFigureFlags sweep_figures;
};

CLI::App* AddReportCommand(CLI::App* app, ReportFlags* flags);
int RunReportCommand(const ReportFlags& flags);

struct VerifyFlags {
  std::vector<std::string> folders;
  bool quiet = false;
};

CLI::App* AddVerifyCommand(CLI::App* app, VerifyFlags* flags);
// Exit code 0 complete, 1 a file differs; InputError without a manifest.
int RunVerifyCommand(const VerifyFlags& flags);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CLI_COMMANDS_H_
