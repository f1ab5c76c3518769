// The safetrack command line. User errors end with one message on stderr
// and exit code 2; internal failures with exit code 1.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/base/terminal_text.h"
#include "src/cli/commands.h"

namespace {

// Puts `buffer` under std::cout until destroyed, then flushes it and puts
// back the one before.
class CoutBuffer {
 public:
  explicit CoutBuffer(std::streambuf* buffer)
      : previous_(std::cout.rdbuf(buffer)) {}
  ~CoutBuffer() {
    std::cout.flush();
    std::cout.rdbuf(previous_);
  }
  CoutBuffer(const CoutBuffer&) = delete;
  CoutBuffer& operator=(const CoutBuffer&) = delete;

 private:
  std::streambuf* previous_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "safetrack: safe trajectory tracking of a differential-drive robot.\n"
      "Simulates a controller following a reference among obstacles, writes "
      "the trajectory and its metrics, and draws what happened."};
  app.set_version_flag("--version",
                       std::string("safetrack ") + SAFETRACK_VERSION);
  app.require_subcommand(1);

  safetrack::RunFlags run_flags;
  CLI::App* run = safetrack::AddRunCommand(&app, &run_flags);
  safetrack::RenderCommandFlags render_flags;
  CLI::App* render = safetrack::AddRenderCommand(&app, &render_flags);
  safetrack::GpiFlags gpi_flags;
  CLI::App* gpi = safetrack::AddGpiCommand(&app, &gpi_flags);
  safetrack::SurfaceFlags surface_flags;
  CLI::App* surface = safetrack::AddSurfaceCommand(&app, &surface_flags);
  safetrack::SnapshotFlags snapshot_flags;
  CLI::App* snapshot = safetrack::AddSnapshotCommand(&app, &snapshot_flags);
  safetrack::SweepFlags sweep_flags;
  CLI::App* sweep = safetrack::AddSweepCommand(&app, &sweep_flags);
  safetrack::MergeFlags merge_flags;
  CLI::App* merge = safetrack::AddMergeCommand(&app, &merge_flags);
  safetrack::VerifyFlags verify_flags;
  CLI::App* verify = safetrack::AddVerifyCommand(&app, &verify_flags);
  safetrack::ReportFlags report_flags;
  CLI::App* report = safetrack::AddReportCommand(&app, &report_flags);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    // CLI11 says "A subcommand is required" for a misspelt command; name it.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string commands;
      for (const CLI::App* command : app.get_subcommands({})) {
        commands += (commands.empty() ? "" : ", ") + command->get_name();
      }
      std::cerr << "safetrack: error: unknown command '"
                << safetrack::ForTerminal(argv[1])
                << "' (commands: " << commands << ")\n";
      return 2;
    }
    std::cerr << "safetrack: error: " << safetrack::ForTerminal(error.what())
              << "\nRun 'safetrack --help' for usage.\n";
    return 2;
  }
  run_flags.command_line.assign(argv, argv + argc);
  report_flags.command_line = run_flags.command_line;
  safetrack::InstallInterruptHandlers();
  // What commands print quotes user input too (case names, file names,
  // notes): escaped on its way to the terminal, as error messages are.
  safetrack::TerminalStreambuf escaped_stdout(std::cout.rdbuf());
  const CoutBuffer stdout_buffer(&escaped_stdout);
  try {
    if (run->parsed()) return safetrack::RunRunCommand(run_flags);
    if (render->parsed()) return safetrack::RunRenderCommand(render_flags);
    if (gpi->parsed()) return safetrack::RunGpiCommand(gpi_flags);
    if (surface->parsed()) return safetrack::RunSurfaceCommand(surface_flags);
    if (sweep->parsed()) return safetrack::RunSweepCommand(sweep_flags);
    if (merge->parsed()) return safetrack::RunMergeCommand(merge_flags);
    if (verify->parsed()) return safetrack::RunVerifyCommand(verify_flags);
    if (report->parsed()) return safetrack::RunReportCommand(report_flags);
    if (snapshot->parsed()) {
      return safetrack::RunSnapshotCommand(snapshot_flags);
    }
  } catch (const safetrack::InputError& error) {
    std::cerr << "safetrack: error: " << safetrack::ForTerminal(error.what())
              << "\n";
    return 2;
  } catch (const safetrack::Interrupted&) {
    // 128 + SIGINT, as a shell reports a command killed by Ctrl-C.
    std::cerr << "safetrack: interrupted; finished work is kept\n";
    return 130;
  } catch (const std::exception& error) {
    std::cerr << "safetrack: internal error: "
              << safetrack::ForTerminal(error.what()) << "\n";
    return 1;
  }
  return 0;
}
