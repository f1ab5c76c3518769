// The [gpi] section of a scenario file: validated reads into GpiOptions and
// the section as written into a resolved scenario, which reads back to the
// same options.
#ifndef SAFETRACK_SRC_SCENARIO_GPI_OPTIONS_TOML_H_
#define SAFETRACK_SRC_SCENARIO_GPI_OPTIONS_TOML_H_

#include <string>

#include "src/control/gpi/gpi_problem.h"
#include "src/scenario/toml_section.h"

namespace safetrack {

// Applies the keys of a [gpi] table; a relative `policy` path is resolved
// against `base_folder`. Throws InputError naming the key on a bad value.
void ApplyGpiToml(const TomlSection& section, const std::string& base_folder,
                  GpiOptions* options);

// "[gpi]\n" and every key, one per line.
std::string FormatGpiToml(const GpiOptions& options);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SCENARIO_GPI_OPTIONS_TOML_H_
