// `safetrack verify RUN_DIR...`: whether run folders are complete and
// unchanged, checked against their run.json manifests.
#include <iostream>

#include "src/base/input_error.h"
#include "src/cli/commands.h"
#include "src/run/run_manifest.h"

namespace safetrack {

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
