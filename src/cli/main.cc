// The safetrack command line. User errors end with one message on stderr
// and exit code 2; internal failures with exit code 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "input_error.h"
#include "run_job.h"
#include "scenario.h"

namespace {

struct RunFlags {
  std::string scenario_path;
  std::string controller;
  std::string noise;
  std::string out_folder;
  std::vector<std::string> overrides;
  long long seed = -1;
  int steps = 0;
  bool no_timing = false;
  bool quiet = false;
};

safetrack::Scenario ResolveScenario(const RunFlags& flags) {
  safetrack::Scenario scenario =
      flags.scenario_path.empty() ? safetrack::DefaultScenario()
                                  : safetrack::LoadScenario(flags.scenario_path);
  for (const std::string& assignment : flags.overrides) {
    safetrack::ApplyOverride(assignment, &scenario);
  }
  if (!flags.controller.empty()) {
    safetrack::ApplyOverride("controller.kind=\"" + flags.controller + "\"",
                             &scenario);
  }
  if (!flags.noise.empty()) {
    safetrack::ApplyOverride("noise.stream=\"" + flags.noise + "\"",
                             &scenario);
  }
  if (flags.seed >= 0) {
    safetrack::ApplyOverride("noise.seed=" + std::to_string(flags.seed),
                             &scenario);
  }
  if (flags.steps > 0) safetrack::SetSteps(flags.steps, &scenario);
  return scenario;
}

int Run(const RunFlags& flags) {
  const safetrack::Scenario scenario = ResolveScenario(flags);
  const std::string folder =
      flags.out_folder.empty()
          ? "out/" + scenario.name + "-" + scenario.controller
          : flags.out_folder;
  const safetrack::RunOutcome outcome =
      safetrack::RunScenarioToFolder(scenario, !flags.no_timing, folder);
  if (!flags.quiet) {
    std::cout << "safetrack run: scenario " << scenario.name << " -> "
              << folder << "/\n"
              << safetrack::FormatMetricsTable(outcome.metrics);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "safetrack: safe trajectory tracking of a differential-drive robot.\n"
      "Simulates a controller following a reference among obstacles and "
      "writes the trajectory and its metrics."};
  app.set_version_flag("--version", std::string("safetrack ") +
                                        SAFETRACK_VERSION);
  app.require_subcommand(1);

  RunFlags flags;
  CLI::App* run = app.add_subcommand(
      "run", "Run one closed-loop simulation; writes trajectory.csv, "
             "metrics.json and the resolved scenario.toml");
  run->add_option("--scenario", flags.scenario_path,
                  "Scenario TOML file (default: the embedded pr3 scenario)");
  run->add_option("--controller", flags.controller,
                  "Controller: p (shorthand for --set controller.kind=...)");
  run->add_option("--seed", flags.seed, "Noise seed (noise.seed)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--noise", flags.noise,
                  "Noise stream: default, numpy-legacy or off (noise.stream)");
  run->add_option("--steps", flags.steps,
                  "Number of steps (sets time.duration = steps * dt)")
      ->check(CLI::PositiveNumber);
  run->add_option("--out", flags.out_folder,
                  "Output folder (default: out/<scenario>-<controller>)");
  run->add_option("--set", flags.overrides,
                  "Override a scenario key: --set section.key=value "
                  "(repeatable)");
  run->add_flag("--no-timing", flags.no_timing,
                "Do not measure solve times (output is byte-reproducible)");
  run->add_flag("-q,--quiet", flags.quiet, "Print nothing on success");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    std::cerr << "safetrack: error: " << error.what()
              << "\nRun 'safetrack --help' for usage.\n";
    return 2;
  }
  try {
    if (run->parsed()) return Run(flags);
  } catch (const safetrack::InputError& error) {
    std::cerr << "safetrack: error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "safetrack: internal error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
