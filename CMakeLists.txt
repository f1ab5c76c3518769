cmake_minimum_required(VERSION 3.18)
project(safetrack VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SAFETRACK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAFETRACK_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# No fused multiply-add contraction: results must not depend on -march, and
# the numpy-compatible code paths must round exactly as numpy does.
set(SAFETRACK_WARNINGS -Wall -Wextra -ffp-contract=off)

# The default scenario is compiled in from its asset file.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/assets/scenarios/pr3.toml
     SAFETRACK_DEFAULT_SCENARIO)
configure_file(src/embedded_scenario.cc.in
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             assets/scenarios/pr3.toml)

add_library(safetrack_core STATIC
  src/angles.cc
  src/controller.cc
  src/controllers.cc
  src/cost.cc
  src/files.cc
  src/metrics.cc
  src/noise.cc
  src/p_controller.cc
  src/reference.cc
  src/run_job.cc
  src/scenario.cc
  src/simulator.cc
  src/toml_section.cc
  src/trajectory.cc
  src/world.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario.cc)
target_include_directories(safetrack_core PUBLIC src)
target_compile_options(safetrack_core PRIVATE ${SAFETRACK_WARNINGS})
target_compile_options(safetrack_core PUBLIC -ffp-contract=off)
target_link_libraries(safetrack_core PUBLIC
  Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

add_executable(safetrack src/cli/main.cc)
target_compile_definitions(safetrack PRIVATE
  SAFETRACK_VERSION="${PROJECT_VERSION}")
target_compile_options(safetrack PRIVATE ${SAFETRACK_WARNINGS})
target_link_libraries(safetrack PRIVATE safetrack_core CLI11::CLI11)

if(SAFETRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
