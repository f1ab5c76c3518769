# libFuzzer targets for the readers of user input (SAFETRACK_FUZZ=ON, clang
# only). The top-level CMakeLists.txt builds every target with
# -fsanitize=fuzzer-no-link,address,undefined; these binaries add libFuzzer's
# main. tests/fuzz/run.sh builds and runs them; each takes libFuzzer's flags
# and a corpus folder, or files to reproduce a finding:
#   build-fuzz/tests/fuzz/scenario_fuzzer crash-0123...
# This folder is added before the core is defined: targets are linked by
# name, which CMake resolves once every target exists.

# safetrack_fuzzer(NAME [LIBRARY]): NAME.cc linked with LIBRARY (default
# the core) and libFuzzer.
function(safetrack_fuzzer name)
  set(library safetrack_core)
  if(ARGC GREATER 1)
    set(library ${ARGV1})
  endif()
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE -Wall -Wextra -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${library})
  # Relative paths in fuzzed files resolve in data/ (a waypoint CSV and a
  # base scenario the seeds name).
  target_compile_definitions(${name} PRIVATE
    SAFETRACK_FUZZ_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

safetrack_fuzzer(scenario_fuzzer)
safetrack_fuzzer(sweep_fuzzer)
safetrack_fuzzer(trajectory_csv_fuzzer)
safetrack_fuzzer(trajectory_import_fuzzer)
safetrack_fuzzer(gpi_policy_fuzzer)
safetrack_fuzzer(plan_json_fuzzer)
safetrack_fuzzer(run_json_fuzzer)
safetrack_fuzzer(records_log_fuzzer)
# The readers of images and surfaces are the renderer's.
safetrack_fuzzer(image_fuzzer safetrack_render)
safetrack_fuzzer(surface_csv_fuzzer safetrack_render)

# Writes gpi_policy_fuzzer's seeds: policy files carrying the current
# problem hash.
add_executable(gpi_policy_seeds gpi_policy_seeds.cc)
target_compile_options(gpi_policy_seeds PRIVATE -Wall -Wextra)
target_link_libraries(gpi_policy_seeds PRIVATE safetrack_core)

add_custom_target(safetrack_fuzzers DEPENDS scenario_fuzzer sweep_fuzzer
  trajectory_csv_fuzzer trajectory_import_fuzzer gpi_policy_fuzzer
  gpi_policy_seeds plan_json_fuzzer records_log_fuzzer
  run_json_fuzzer image_fuzzer surface_csv_fuzzer)
