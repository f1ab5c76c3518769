// The safetrack subcommands. Each Add*Command registers its flags on the
// app and returns the subcommand; Run* executes it once parsed. User errors
// are thrown as InputError and become exit code 2 in main().
#ifndef SAFETRACK_SRC_CLI_COMMANDS_H_
#define SAFETRACK_SRC_CLI_COMMANDS_H_

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "render_settings.h"
#include "scenario.h"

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
  std::string controller;
  std::string noise;
  std::string out_folder;
  long long seed = -1;
  int steps = 0;
  bool no_timing = false;
  bool no_gif = false;
  bool frames = false;
  bool quiet = false;
  std::string policy;  // GPI policy file (gpi.policy)
};

struct RenderCommandFlags {
  std::string trajectory_path;
  ScenarioFlags scenario;
  RenderFlags render;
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

// The safety margin a controller keeps round obstacles, for drawing.
double DrawnMargin(const Scenario& scenario);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_CLI_COMMANDS_H_
