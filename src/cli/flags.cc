// Every command's flags: the one file that includes CLI11 (its header
// costs some 5 s of compile time in each file that includes it). The
// commands themselves see only the flag structs of commands.h.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>
#include <tuple>

#include "render/animation/animation_output.h"
#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/sim/trajectory_import.h"
#include "src/sweep/sweep_plan.h"

namespace safetrack {
namespace {

// A check for floating-point flags: CLI11's Range lets NaN through (every
// comparison with it is false), and an infinite position or angle draws
// nothing. Use it before a Range.
const CLI::Validator& FiniteNumber() {
  static const CLI::Validator finite(
      [](std::string& text) {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) {
          return "expected a finite number, found " + text;
        }
        return std::string();
      },
      "FINITE");
  return finite;
}

void AddFolders(CLI::App* command, SnapshotFlags* flags) {
  command
      ->add_option("golden", flags->golden,
                   "Golden folder (or one golden file)")
      ->required();
  command
      ->add_option("run", flags->run,
                   "Run folder (or one file) to compare with it")
      ->required();
}

}  // namespace

void RenderFlags::AddTo(CLI::App* command) {
  command->add_option("--fps", fps, "GIF frames per second (render.fps)")
      ->check(FiniteNumber())
      ->check(CLI::Range(0.01, 100.0));
  command
      ->add_option("--stride", stride, "Draw every n-th step (render.stride)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--loop", loop,
                   "Times the GIF plays; 0 forever (render.loop)")
      ->check(CLI::Range(0, 65536));
  command->add_option("--size", size,
                      "Image size WxH in pixels, e.g. 600x600 "
                      "(render.width, render.height)");
}

void ScenarioFlags::AddTo(CLI::App* command) {
  command->add_option("--scenario", path,
                      "Scenario TOML file (default: the embedded pr3 "
                      "scenario)");
  command->add_option("--set", overrides,
                      "Override a scenario key: --set section.key=value "
                      "(repeatable)");
}

void ViewFlags::AddTo(CLI::App* command) {
  command
      ->add_option("--view", view,
                   "top (Cairo, the default) or 3d (OpenGL) (render.view)")
      ->check(CLI::IsMember(NamesOf(kRenderViewNames)));
  command
      ->add_option("--camera", camera,
                   "3d camera: orbit, chase or fixed (render.camera)")
      ->check(CLI::IsMember(NamesOf(kCameraModeNames)));
  command
      ->add_option("--fov", fov,
                   "3d vertical field of view in degrees (render.fov)")
      ->check(FiniteNumber())
      ->check(CLI::Range(1.0, 169.0));
  command
      ->add_option("--eye", eye,
                   "3d fixed camera position X Y Z in metres "
                   "(render.camera_eye)")
      ->expected(3)
      ->check(FiniteNumber());
  command
      ->add_option("--target", target,
                   "3d fixed camera target X Y Z (render.camera_target)")
      ->expected(3)
      ->check(FiniteNumber());
  command
      ->add_option("--gl", gl,
                   "3d OpenGL context: osmesa or egl (default: whichever "
                   "works) (render.gl)")
      ->check(CLI::IsMember(NamesOf(kGlBackendNames)));
  command
      ->add_option("--msaa", msaa,
                   "3d samples per pixel, 1 for none (render.msaa)")
      ->check(CLI::Range(1, 16));
  command->add_option("--background", background,
                      "Background colour #rrggbb "
                      "(render.colors.background)");
}

CLI::App* AddRunCommand(CLI::App* app, RunFlags* flags) {
  CLI::App* run = app->add_subcommand(
      "run",
      "Run one closed-loop simulation; writes trajectory.csv, metrics.json, "
      "the resolved scenario.toml, animation.gif, and the report (figures/, "
      "report.md, report.html)");
  flags->scenario.AddTo(run);
  run->add_option("--controller", flags->controller,
                  "Controller (shorthand for --set controller.kind=...)");
  run->add_option("--seed", flags->seed, "Noise seed (noise.seed)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--noise", flags->noise,
                  "Noise stream: default, numpy-legacy or off (noise.stream)");
  run->add_option("--steps", flags->steps,
                  "Number of steps (sets time.duration = steps * dt)")
      ->check(CLI::Range(1, kMaxSteps));
  run->add_option("--out", flags->out_folder,
                  "Output folder (default: out/<scenario>-<controller>)");
  run->add_flag("--no-timing", flags->no_timing,
                "Do not measure solve times (output is byte-reproducible)");
  run->add_flag("--no-gif", flags->no_gif, "Do not write animation.gif");
  run->add_flag("--no-report", flags->no_report,
                "Do not write figures/, report.md and report.html");
  run->add_flag("--frames", flags->frames,
                "Also write every frame as frames/frame_NNNN.png");
  flags->render.AddTo(run);
  flags->view.AddTo(run);
  run->add_option("--policy", flags->policy,
                  "GPI policy file from `safetrack gpi` (gpi.policy; by "
                  "default the GPI controller solves and caches in out/gpi/)");
  run->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return run;
}

CLI::App* AddRenderCommand(CLI::App* app, RenderCommandFlags* flags) {
  CLI::App* render = app->add_subcommand(
      "render",
      "Draw a trajectory (a run folder, or a file from any tool: CSV or TSV "
      "with columns found by name, x and y at the least; TUM; JSON Lines) "
      "as an animated GIF, PNG frames or one PNG frame. Its world is the "
      "run's or --scenario's, --world's, or none");
  render
      ->add_option("trajectory", flags->trajectory_paths,
                   "The trajectory file or run folder; more than one are "
                   "drawn in one animation on a shared clock, the first's "
                   "samples giving the frames and a longer one's adding "
                   "frames to its end (at most 7)")
      ->required();
  flags->input.AddTo(render);
  render
      ->add_option("--layout", flags->layout,
                   "Several trajectories: overlay (one view, the default) or "
                   "grid (a panel each, on the same axes)")
      ->check(CLI::IsMember(NamesOf(kRunLayoutNames)));
  flags->scenario.AddTo(render);
  render->add_option("--out", flags->out,
                     "FILE.gif, a folder for PNG frames, or FILE.png with "
                     "--step (default: animation.gif beside the CSV)");
  render->add_option("--step", flags->step, "Write only the frame of step K")
      ->check(CLI::NonNegativeNumber);
  flags->render.AddTo(render);
  flags->view.AddTo(render);
  render->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return render;
}

void TrajectoryInputFlags::AddTo(CLI::App* command) {
  command->add_option("--label", labels,
                      "The name of each trajectory in legends, in order "
                      "(default: its file or folder name; repeatable)");
  command
      ->add_option("--align", align,
                   "start: every trajectory's time counts from its first "
                   "sample (logs of different clocks); none: as written")
      ->check(CLI::IsMember({"start", "none"}));
  command->add_option("--world", world_path,
                      "A world alone for trajectories from elsewhere: a TOML "
                      "file of [arena] and [[obstacle]] tables");
  command
      ->add_option("--format", format,
                   "A trajectory file's format: csv, tsv, tum, jsonl "
                   "(default: by its extension)")
      ->check(CLI::IsMember(NamesOf(kTrajectoryFormatNames)));
  command
      ->add_option("--dt", dt_seconds,
                   "Seconds between rows of a file without a time column "
                   "(default: the scenario's time.dt)")
      ->check(CLI::PositiveNumber);
  command->add_flag("--degrees", degrees,
                    "Headings in trajectory files are in degrees");
}

CLI::App* AddGpiCommand(CLI::App* app, GpiFlags* flags) {
  CLI::App* gpi = app->add_subcommand(
      "gpi",
      "Solve the GPI controller's value and policy tables for a scenario and "
      "write the policy file");
  flags->scenario.AddTo(gpi);
  gpi->add_option("--out", flags->out,
                  "Policy file (default: the cache out/gpi/<scenario>-<hash>"
                  ".policy that `run --controller gpi` reads)");
  gpi->add_flag("-q,--quiet", flags->quiet,
                "Print nothing on success (no progress either)");
  return gpi;
}

CLI::App* AddSnapshotCommand(CLI::App* app, SnapshotFlags* flags) {
  CLI::App* snapshot = app->add_subcommand(
      "snapshot",
      "Compare run folders with golden copies (trajectory.csv by column, "
      "metrics.json by key, PNG and GIF images by pixel) or update them");
  snapshot->require_subcommand(1);

  CLI::App* check = snapshot->add_subcommand(
      "check",
      "Compare RUN with GOLDEN; exit 0 when they match within tolerance, 1 "
      "when they differ (diff figures in RUN.snapshot-diff/), 2 when "
      "something cannot be compared. Tolerances come from "
      "GOLDEN/snapshot.toml, then --set, then the shorthand flags");
  AddFolders(check, flags);
  check->add_option("--junit", flags->junit,
                    "Also write a JUnit XML report to FILE");
  check->add_option("--diff-dir", flags->diff_folder,
                    "Folder for the diff figures (default: "
                    "RUN.snapshot-diff beside the run)");
  check->add_flag("--no-diff", flags->no_diff, "Do not write diff figures");
  check
      ->add_option("--set", flags->overrides,
                   "Set a snapshot.toml key: --set "
                   "trajectory.columns.x.abs=1e-4 (repeatable)")
      ->allow_extra_args(false);
  check
      ->add_option("--abs", flags->abs,
                   "Absolute tolerance of every column and metric "
                   "(trajectory.abs, metrics.abs)")
      ->check(CLI::NonNegativeNumber);
  check
      ->add_option("--rel", flags->rel,
                   "Relative tolerance of every column and metric "
                   "(trajectory.rel, metrics.rel)")
      ->check(CLI::NonNegativeNumber);
  check
      ->add_option("--ignore", flags->ignore,
                   "Do not compare columns or metrics matching NAME "
                   "(* matches anything; repeatable)")
      ->allow_extra_args(false);
  check
      ->add_option("--pixel-threshold", flags->pixel_threshold,
                   "A pixel differs when a channel moves more than "
                   "this, 0-255 (image.pixel_threshold)")
      ->check(CLI::Range(0, 255));
  check
      ->add_option("--max-differing-fraction", flags->max_fraction,
                   "Largest share of differing pixels that still "
                   "matches (image.max_differing_fraction)")
      ->check(CLI::Range(0.0, 1.0));
  check->add_flag("--include-timing", flags->include_timing,
                  "Compare timing data too (solve_us columns, solve_us_* and "
                  "wall_s metrics, figures/solve_time.*), which differs "
                  "between any two runs that measured it");
  check->add_option("--html", flags->html_folder,
                    "Also write a review page, DIR/index.html: one "
                    "self-contained file with every file's verdict, its "
                    "largest differences, and golden | new | diff images "
                    "(failing files first)");
  check->add_flag("--allow-extra-columns", flags->allow_extra_columns,
                  "Compare the CSV columns both files have and report those "
                  "only one has, instead of refusing "
                  "(trajectory.allow_extra_columns)");
  check->add_flag("-v,--verbose", flags->verbose,
                  "Print details of matching files too");
  check->add_flag("-q,--quiet", flags->quiet,
                  "Print nothing when everything matches");

  CLI::App* update = snapshot->add_subcommand(
      "update",
      "Make GOLDEN hold RUN's compared files (.csv, .json, .png, .gif; not "
      "run.json) with timing data removed, replacing the folder in one "
      "step; other files in GOLDEN (snapshot.toml) are kept");
  AddFolders(update, flags);
  update->add_flag("--include-timing", flags->include_timing,
                   "Keep the timing data (and figures/solve_time.*) in the "
                   "golden");
  update->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  // Runs only when `update` was given.
  update->callback([flags] { flags->update = true; });

  CLI::App* replay = snapshot->add_subcommand(
      "replay",
      "Replay a golden closed loop step by step: at each step ask the "
      "controller for its control at the golden state and the model for the "
      "next state from the golden control and the same noise, and compare "
      "them with the golden's; exit 0 when every step matches, 1 at the "
      "first that does not (named), 2 when it cannot replay");
  replay
      ->add_option("golden", flags->golden,
                   "Golden run folder (trajectory.csv and scenario.toml), "
                   "or its trajectory.csv")
      ->required();
  replay->add_option("--scenario", flags->scenario,
                     "Scenario of the run (default: scenario.toml beside "
                     "the trajectory)");
  replay
      ->add_option("--set", flags->scenario_overrides,
                   "Override a scenario key: --set section.key=value "
                   "(repeatable), e.g. to see where a change first acts")
      ->allow_extra_args(false);
  replay
      ->add_option("--control-tol", flags->control_tolerance,
                   "Largest |difference| of v (m/s) and w (rad/s) that "
                   "matches (default 1e-5)")
      ->check(CLI::NonNegativeNumber);
  replay
      ->add_option("--state-tol", flags->state_tolerance,
                   "Largest |difference| of x, y (m) and theta (rad) that "
                   "matches (default 1e-9)")
      ->check(CLI::NonNegativeNumber);
  replay->add_flag("-q,--quiet", flags->quiet,
                   "Print nothing when every step matches");
  replay->callback([flags] { flags->replay = true; });
  return snapshot;
}

void FigureStyleFlags::AddTo(CLI::App* command) {
  command
      ->add_option("--figure-style", style,
                   "Figure preset: screen (each figure's own size), column "
                   "(3.5 in wide, 8 pt text, 300 dpi) or page (7 in, 9 pt, "
                   "300 dpi) (figures.style)")
      ->check(CLI::IsMember(NamesOf(kFigureStylePresetNames)));
  command->add_option("--figure-width", width,
                      "Figure width with its unit: 3.5in, 252pt, 8.9cm or "
                      "89mm (figures.width)");
  command->add_option("--figure-height", height,
                      "Figure height (default: the figure's own shape at "
                      "its width) (figures.height)");
  command
      ->add_option("--font-size", font_size,
                   "Text size of axis titles in points; ticks 0.9x, titles "
                   "1.1x (figures.font_size)")
      ->check(FiniteNumber())
      ->check(CLI::Range(kMinFigureFontPt, kMaxFigureFontPt));
  command
      ->add_option("--dpi", dpi,
                   "Resolution of the PNG figures (default 150, 300 for the "
                   "column and page styles) (figures.dpi)")
      ->check(FiniteNumber())
      ->check(CLI::Range(kMinFigureDpi, kMaxFigureDpi));
  command->add_flag("--text-as-text", text_as_text,
                    "SVG figures keep their text as <text> in the embedded "
                    "font, editable (PDF text always is) "
                    "(figures.text_as_text)");
}

FigureStyle FigureStyleFlags::Style() const {
  FigureStyle out;
  if (!style.empty()) out.preset = ValueOf(kFigureStylePresetNames, style);
  for (auto [flag, text, field] :
       {std::tuple{"--figure-width", &width, &out.width_pt},
        std::tuple{"--figure-height", &height, &out.height_pt}}) {
    if (text->empty()) continue;
    double points = 0.0;
    if (!ParseFigureLength(*text, &points)) {
      throw InputError(std::string(flag) +
                       ": expected a length such as 3.5in, 252pt, 8.9cm or "
                       "89mm, found \"" +
                       *text + "\"");
    }
    *field = points;
  }
  if (font_size > 0) out.font_size_pt = font_size;
  if (dpi > 0) out.dpi = dpi;
  if (text_as_text) out.text_as_text = true;
  std::string error;
  if (!out.IsValid(&error)) {
    // The font size and dpi flags check their own ranges: a side is out of
    // range.
    const bool width_bad = error.rfind("width", 0) == 0;
    throw InputError((width_bad ? "--figure-width" : "--figure-height") +
                     error.substr(error.find(':')) + ", found " +
                     (width_bad ? width : height));
  }
  return out;
}

void SweepFigureFlags::AddTo(CLI::App* command) {
  AddChoicesTo(command);
  style.AddTo(command);
}

void SweepFigureFlags::AddChoicesTo(CLI::App* command) {
  command
      ->add_option("--figure-seed", seed,
                   "Seed of the trajectory panels (default: the first seed)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--figure-metric", metrics,
                      "Metric of a figure, one of the summarized ones or "
                      "\"all\" (repeatable; default: figures.metrics, else "
                      "reported_metric, else the first summarized)");
  command->add_flag("--no-figures", none, "Do not draw the figures");
}

CLI::App* AddSweepCommand(CLI::App* app, SweepFlags* flags) {
  CLI::App* sweep = app->add_subcommand(
      "sweep",
      "Run every case x seed of a sweep file in parallel; writes runs.csv, "
      "summary.csv, summary.json, summary.md and summary.tex and prints the "
      "summary, "
      "and for a whole sweep (not a shard) figures/. Resumes where an "
      "interrupted sweep into the same folder stopped");
  sweep->add_option("file", flags->file, "Sweep TOML file")->required();
  sweep->add_option("--out", flags->out,
                    "Output folder (default: out/sweep-<name>, or "
                    "out/sweep-<name>/shard-I-of-N)");
  sweep
      ->add_option("--jobs", flags->jobs,
                   "Worker threads (default: every core)")
      ->check(CLI::Range(1, 4096));
  sweep
      ->add_option("--timing-jobs", flags->timing_jobs,
                   "At most this many runs at once while they measure solve "
                   "times (1: clean per-step times; default: --jobs)")
      ->check(CLI::Range(1, 4096));
  sweep->add_option("--seeds", flags->seeds,
                    "Run seeds 1..N (--seeds N) or FIRST..LAST (--seeds "
                    "FIRST-LAST) instead of the file's; more seeds into a "
                    "finished sweep's folder run only the new ones");
  sweep->add_option("--shard", flags->shard,
                    "Run only the I-th of N disjoint slices (I from 0; "
                    "default from SLURM_ARRAY_TASK_ID and "
                    "SLURM_ARRAY_TASK_COUNT)");
  sweep->add_flag("--keep-runs", flags->keep_runs,
                  "Also write each run's trajectory.csv, metrics.json and "
                  "scenario.toml under runs/<case>-<seed>/");
  sweep->add_flag("--no-timing", flags->no_timing,
                  "Do not measure solve times (output is byte-reproducible)");
  flags->figures.AddTo(sweep);
  sweep->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return sweep;
}

CLI::App* AddMergeCommand(CLI::App* app, MergeFlags* flags) {
  CLI::App* merge = app->add_subcommand(
      "merge",
      "Combine the output folders of a sweep's shards into the runs.csv, "
      "summaries and figures of the whole sweep");
  merge->add_option("folders", flags->folders, "Shard output folders")
      ->required();
  merge->add_option("--out", flags->out, "Output folder")->required();
  merge
      ->add_option("--max-runs", flags->max_runs,
                   "Largest sweep merged, in runs (as the sweep file's "
                   "max_runs; default 1000000)")
      ->check(CLI::Range(std::size_t{1}, kMaxSweepRunsCeiling));
  flags->figures.AddTo(merge);
  merge->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return merge;
}

CLI::App* AddSurfaceCommand(CLI::App* app, SurfaceFlags* flags) {
  CLI::App* surface = app->add_subcommand(
      "surface",
      "Draw a GPI value function (a .policy file from `safetrack gpi`) or "
      "any 2-D array (a CSV, one row a line) as a shaded 3D height surface "
      "(PNG, OpenGL)");
  surface->add_option("input", flags->input, "FILE.policy or FILE.csv")
      ->required();
  surface->add_option("--out", flags->out,
                      "PNG to write (default: the input with .png)");
  surface
      ->add_option("--layer", flags->layer,
                   "Policy files: the layer (reference phase)")
      ->check(CLI::NonNegativeNumber);
  surface
      ->add_option("--heading", flags->heading,
                   "Policy files: the heading-error node (default: the "
                   "one at zero)")
      ->check(CLI::NonNegativeNumber);
  surface->add_flag("--log", flags->log_scale,
                    "Height by log(1 + value - minimum)");
  surface->add_option("--size", flags->size, "Image size WxH (800x600)");
  surface->add_option("--gl", flags->gl, "OpenGL context: osmesa or egl")
      ->check(CLI::IsMember(NamesOf(kGlBackendNames)));
  surface->add_option("--msaa", flags->msaa, "Samples per pixel (4)")
      ->check(CLI::Range(1, 16));
  surface
      ->add_option("--azimuth", flags->azimuth,
                   "Camera azimuth in degrees (-60)")
      ->check(FiniteNumber());
  surface
      ->add_option("--elevation", flags->elevation,
                   "Camera elevation in degrees (35)")
      ->check(FiniteNumber())
      ->check(CLI::Range(-89.0, 89.0));
  surface->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return surface;
}

CLI::App* AddReportCommand(CLI::App* app, ReportFlags* flags) {
  CLI::App* report = app->add_subcommand(
      "report",
      "Draw the figures (PNG, SVG, PDF) of a run folder or of a trajectory "
      "from any tool (as render reads it) and write report.md and a "
      "self-contained report.html; with several, compare them; of a sweep's "
      "folder, its summary, paired comparison, figures and kept runs");
  report
      ->add_option("runs", flags->run_folders,
                   "Run folders, trajectory files (CSV, TSV, TUM, JSON "
                   "Lines) or folders holding a trajectory.csv (at most 8); "
                   "or one sweep folder")
      ->required();
  flags->input.AddTo(report);
  flags->scenario.AddTo(report);
  report->add_option("--out", flags->out,
                     "Where figures/, report.md and report.html go (default: "
                     "the run folder; required with several runs or a "
                     "trajectory file)");
  flags->figure_style.AddTo(report);
  flags->sweep_figures.AddChoicesTo(report);
  report->add_flag("-q,--quiet", flags->quiet, "Print nothing on success");
  return report;
}

CLI::App* AddVerifyCommand(CLI::App* app, VerifyFlags* flags) {
  CLI::App* verify = app->add_subcommand(
      "verify",
      "Check run folders against their run.json manifests: exit 0 when "
      "every listed file is there with its size and SHA-256, 1 when one is "
      "missing or differs, 2 when a folder has no valid manifest (an "
      "interrupted run, or not a safetrack run folder)");
  verify->add_option("folders", flags->folders, "Run folders")->required();
  verify->add_flag("-q,--quiet", flags->quiet, "Print only problems");
  return verify;
}

}  // namespace safetrack
