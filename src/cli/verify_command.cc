// `safetrack verify RUN_DIR...`: whether run folders are complete and
// unchanged, checked against their run.json manifests.
#include <iostream>

#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_manifest.h"

namespace safetrack {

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

int RunVerifyCommand(const VerifyFlags& flags) {
  int exit_code = 0;
  for (const std::string& folder : flags.folders) {
    RunManifest manifest;
    if (!ReadRunManifest(folder, &manifest)) {
      throw InputError(folder + ": no " + kRunManifestName +
                       " (the run did not finish, or this is not a "
                       "safetrack run folder)");
    }
    const std::vector<std::string> problems = VerifyRunFolder(folder, manifest);
    if (problems.empty()) {
      if (!flags.quiet) {
        std::cout << folder << ": complete, " << manifest.files.size()
                  << " files match " << kRunManifestName << "\n";
      }
      continue;
    }
    exit_code = 1;
    std::cout << folder << ": " << problems.size() << " file(s) differ from "
              << kRunManifestName << ":\n";
    for (const std::string& problem : problems) {
      std::cout << "  " << problem << "\n";
    }
  }
  return exit_code;
}

}  // namespace safetrack
