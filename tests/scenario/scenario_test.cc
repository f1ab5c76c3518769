#include "src/scenario/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/scenario/toml_section.h"

namespace safetrack {
namespace {

Scenario Apply(const std::string& text) {
  Scenario scenario = DefaultScenario();
  ApplyScenarioToml(text, "test.toml", "", &scenario);
  return scenario;
}

std::string ErrorOf(const std::string& text) {
  try {
    Apply(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

std::string OverrideErrorOf(const std::string& assignment) {
  Scenario scenario = DefaultScenario();
  try {
    ApplyOverride(assignment, &scenario);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ScenarioTest, DefaultIsTheProjectProblem) {
  const Scenario s = DefaultScenario();
  EXPECT_EQ(s.name, "pr3");
  EXPECT_EQ(s.dt_seconds, 0.5);
  EXPECT_EQ(s.steps(), 240);
  EXPECT_EQ(s.start.x, 1.5);
  EXPECT_EQ(s.start.theta_radians, 1.5707963267948966);
  EXPECT_EQ(s.limits.v.lower, 0.0);
  EXPECT_EQ(s.limits.w.lower, -1.0);
  EXPECT_EQ(s.sigma, (std::array<double, 3>{0.04, 0.04, 0.004}));
  EXPECT_EQ(s.seed, 10u);
  ASSERT_EQ(s.world.obstacles.size(), 2u);
  EXPECT_EQ(s.world.obstacles[0].center_x, -2.0);
  EXPECT_EQ(s.world.obstacles[1].center_y, 2.0);
  EXPECT_EQ(s.world.obstacles[1].radius, 0.5);
  EXPECT_EQ(s.reference.kind, ReferenceKind::kLissajous);
  EXPECT_EQ(s.p.k_v, PControllerOptions{}.k_v);
  EXPECT_EQ(s.p.k_w, PControllerOptions{}.k_w);
}

TEST(ScenarioTest, EmbeddedDefaultEqualsTheAssetFile) {
  EXPECT_EQ(DefaultScenarioText(),
            ReadFile(SAFETRACK_SOURCE_DIR "/assets/scenarios/pr3.toml"));
}

TEST(ScenarioTest, ResolvedTomlReadsBackToTheSameScenario) {
  Scenario s = Apply(
      "name = \"x\"\n[cost]\nQ = [[2.0, 0.5], [0.5, 1.0]]\n"
      "[reference]\nkind = \"circle\"\nradius = 1.25\ndirection = -1\n");
  const std::string text = FormatScenarioToml(s);
  Scenario back;
  ApplyScenarioToml(text, "resolved.toml", "", &back);
  EXPECT_EQ(FormatScenarioToml(back), text);
  EXPECT_EQ(back.cost.Q(0, 1), 0.5);
  EXPECT_EQ(back.reference.radius, 1.25);
  // The default resolves to itself as well.
  Scenario fresh;
  ApplyScenarioToml(FormatScenarioToml(DefaultScenario()), "r", "", &fresh);
  EXPECT_EQ(FormatScenarioToml(fresh), FormatScenarioToml(DefaultScenario()));
}

// Found by tests/fuzz/scenario_fuzzer: `obstacle = []` was written after
// the [arena] header, so it read back as the unknown key arena.obstacle.
TEST(ScenarioTest, ResolvedTomlWithoutObstaclesReadsBack) {
  const Scenario s = Apply("obstacle = []\n");
  const std::string text = FormatScenarioToml(s);
  Scenario back = DefaultScenario();
  ApplyScenarioToml(text, "resolved.toml", "", &back);
  EXPECT_TRUE(back.world.obstacles.empty());
  EXPECT_EQ(FormatScenarioToml(back), text);
}

TEST(ScenarioTest, PartialFileKeepsTheRest) {
  const Scenario s = Apply(
      "[noise]\nseed = 3\n[[obstacle]]\ncenter = [0, 0]\n"
      "radius = 1\n");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.sigma[0], 0.04);
  ASSERT_EQ(s.world.obstacles.size(), 1u);  // a list replaces the default
  EXPECT_EQ(s.world.obstacles[0].radius, 1.0);
  EXPECT_EQ(Apply("obstacle = []\n").world.obstacles.size(), 0u);
}

TEST(ScenarioTest, ChangingTheReferenceKindStartsFromItsDefaults) {
  const Scenario s = Apply("[reference]\nkind = \"figure8\"\n");
  EXPECT_EQ(s.reference.kind, ReferenceKind::kFigure8);
  EXPECT_EQ(s.reference.frequency_ratio, 2.0);
  EXPECT_EQ(s.reference.phase_radians, 0.0);
}

// The CEC's step-counted defaults cover the same time at another step; keys
// a scenario gives are kept, whatever the order.
TEST(ScenarioTest, CecStepDefaultsFollowTheStep) {
  const Scenario base = DefaultScenario();
  EXPECT_EQ(base.cec.horizon, 10);
  EXPECT_EQ(base.cec.margin_growth_steps, 1);
  EXPECT_EQ(base.cec.obstacle_lookahead_m, 0.05);
  Scenario fine = DefaultScenario();
  ApplyOverride("time.dt=0.1", &fine);
  EXPECT_EQ(fine.cec.horizon, 50);
  EXPECT_EQ(fine.cec.margin_growth_steps, 5);
  EXPECT_DOUBLE_EQ(fine.cec.obstacle_lookahead_m, 0.25);
  // Back at the default's step: the default's values to the bit.
  ApplyOverride("time.dt=0.5", &fine);
  EXPECT_EQ(FormatScenarioToml(fine), FormatScenarioToml(base));
  // Coarser: at least one step of margin growth.
  const Scenario coarse = Apply("[time]\ndt = 2.0\n");
  EXPECT_EQ(coarse.cec.horizon, 3);  // 2.5 rounds away from zero
  EXPECT_EQ(coarse.cec.margin_growth_steps, 1);
  EXPECT_DOUBLE_EQ(coarse.cec.obstacle_lookahead_m, 0.0125);
  // Given keys stay as given, before or after the step changes.
  const Scenario file = Apply(
      "[time]\ndt = 0.1\n[cec]\nhorizon = 12\nobstacle_lookahead = 0.1\n");
  EXPECT_EQ(file.cec.horizon, 12);
  EXPECT_EQ(file.cec.margin_growth_steps, 5);
  EXPECT_EQ(file.cec.obstacle_lookahead_m, 0.1);
  Scenario set_first = DefaultScenario();
  ApplyOverride("cec.margin_growth_steps=2", &set_first);
  ApplyOverride("time.dt=0.1", &set_first);
  EXPECT_EQ(set_first.cec.margin_growth_steps, 2);
  EXPECT_EQ(set_first.cec.horizon, 50);
  // The resolved file holds the scaled values and reads back to them.
  Scenario back = DefaultScenario();
  ApplyScenarioToml(FormatScenarioToml(fine), "resolved.toml", "", &back);
  ApplyScenarioToml(FormatScenarioToml(file), "resolved.toml", "", &back);
  EXPECT_EQ(FormatScenarioToml(back), FormatScenarioToml(file));
}

TEST(ScenarioTest, StepsCountLikeTheStarterLoop) {
  Scenario s = DefaultScenario();
  s.duration_seconds = 120.2;
  EXPECT_EQ(s.steps(), 241);
  s.duration_seconds = 0.1;
  EXPECT_EQ(s.steps(), 1);
  SetSteps(17, &s);
  EXPECT_EQ(s.steps(), 17);
  EXPECT_THROW(SetSteps(0, &s), InputError);
}

TEST(ScenarioTest, WaypointReferenceLoadsRelativeToTheFile) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "safetrack_scenario_test";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "path.csv") << "x,y,theta\n0,0,0\n1,0.5,0.25\n";
  std::ofstream(folder / "s.toml")
      << "[reference]\nkind = \"csv\"\npath = \"path.csv\"\nloop = false\n";
  const Scenario s = LoadScenario((folder / "s.toml").string());
  ASSERT_EQ(s.reference.waypoints.size(), 2u);
  EXPECT_EQ(s.reference.waypoints[1].y, 0.5);
  EXPECT_FALSE(s.reference.loop);
  std::ofstream(folder / "bad.csv") << "x,y,theta\n0,zero,0\n";
  std::ofstream(folder / "t.toml")
      << "[reference]\nkind = \"csv\"\npath = \"bad.csv\"\n";
  try {
    LoadScenario((folder / "t.toml").string());
    ADD_FAILURE();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("bad.csv:2: column 2"),
              std::string::npos)
        << error.what();
  }
  std::filesystem::remove_all(folder);
}

// A waypoint file without a size (a device or pipe) was read to its end,
// and /dev/zero has none: this 60-byte file timed out scenario_fuzzer.
TEST(ScenarioTest, WaypointFileWithoutAnEndIsRefusedAtTheLimit) {
  const std::string error =
      ErrorOf("[reference]\nkind = \"csv\"\npath = \"/dev/zero\"\n");
  EXPECT_NE(error.find("/dev/zero: more than the limit of 268435456 bytes"),
            std::string::npos)
      << error;
}

// Every message names the file, the line and column, the key, and what was
// expected.
TEST(ScenarioValidationTest, ReportsFileLineKeyAndExpectation) {
  EXPECT_EQ(ErrorOf("[noise]\nsigma = [0.04, -0.1, 0.004]\n"),
            "test.toml:2:9: noise.sigma: expected standard deviations >= 0, "
            "found -0.1");
  EXPECT_EQ(ErrorOf("[time]\ndt = 0\n"),
            "test.toml:2:6: time.dt: expected a positive number, found 0");
  EXPECT_EQ(ErrorOf("[time]\ndt = -0.5\n"),
            "test.toml:2:6: time.dt: expected a positive number, found -0.5");
  EXPECT_EQ(ErrorOf("[robot]\nv_limits = [1.0, 0.0]\n"),
            "test.toml:2:12: robot.v_limits: expected [lower, upper] with "
            "lower <= upper, found [1, 0]");
  EXPECT_EQ(ErrorOf("[[obstacle]]\ncenter = [0, 0]\nradius = -0.5\n"),
            "test.toml:3:10: obstacle[1].radius: expected a positive number, "
            "found -0.5");
  EXPECT_EQ(ErrorOf("[robot]\nstart = [nan, 0, 0]\n"),
            "test.toml:2:10: robot.start: expected an array of 3 numbers "
            "(finite), found nan");
  EXPECT_EQ(ErrorOf("[time]\ndt = \"fast\"\n"),
            "test.toml:2:6: time.dt: expected a number, found the string "
            "\"fast\"");
  EXPECT_EQ(ErrorOf("[robot]\nstart = [1, 2]\n"),
            "test.toml:2:9: robot.start: expected an array of 3 numbers, "
            "found an array of 2 elements");
}

// The [cec] and [safety] ranges are checked in one place, the options'
// IsValid: a file and options built in code are held to the same range.
TEST(ScenarioValidationTest, OptionRangesAreCheckedOnce) {
  EXPECT_EQ(ErrorOf("[cec]\nmax_iterations = 2000\n"),
            "test.toml:2:18: cec.max_iterations: expected an integer from 1 "
            "to 1000, found 2000");
  CecOptions cec;
  cec.max_iterations = 2000;
  std::string error;
  EXPECT_FALSE(cec.IsValid(&error));
  EXPECT_EQ(error, "max_iterations: expected an integer from 1 to 1000");
  EXPECT_EQ(ErrorOf("[cec]\ngamma = 1.5\n"),
            "test.toml:2:9: cec.gamma: expected a discount in (0, 1], found "
            "1.5");
  EXPECT_EQ(ErrorOf("[cec]\nhorizon = 99999999999\n"),
            "test.toml:2:11: cec.horizon: expected an integer from 1 to 500, "
            "found 99999999999");
  EXPECT_EQ(ErrorOf("[safety]\ndecay = 0\n"),
            "test.toml:2:9: safety.decay: expected a fraction in (0, 1], "
            "found 0");
  SafetyOptions safety;
  safety.decay = 0;
  EXPECT_FALSE(safety.IsValid(&error));
  EXPECT_EQ(error, "decay: expected a fraction in (0, 1]");
  // [gpi] too: the reader checks types, GpiOptions::IsValid the ranges.
  EXPECT_EQ(ErrorOf("[gpi]\nv_points = 0\n"),
            "test.toml:2:12: gpi.v_points: expected an integer from 1 to 255, "
            "found 0");
  EXPECT_EQ(ErrorOf("[gpi]\nerror_points = [41, 5000]\n"),
            "test.toml:2:16: gpi.error_points: expected two whole numbers from "
            "1 to 2001, found [41, 5000]");
  EXPECT_EQ(ErrorOf("[gpi]\nerror_points = [41.5, 3]\n"),
            "test.toml:2:16: gpi.error_points: expected two whole numbers, "
            "found 41.5");
  EXPECT_EQ(ErrorOf("[gpi]\nmax_iterations = 99999999999\n"),
            "test.toml:2:18: gpi.max_iterations: expected an integer from 1 to "
            "1000000, found 99999999999");
  GpiOptions gpi;
  gpi.gamma = 1.0;
  EXPECT_FALSE(gpi.IsValid(&error));
  EXPECT_EQ(error,
            "gamma: expected a discount in (0, 1) (the horizon is infinite)");
}

// Found by a probe: a 100 KB file with a 50,000-level [a.a.a...] header
// or dotted key overflowed the TOML parser's stack. Such nesting is refused
// before the parser sees it; what real files hold is not.
TEST(ScenarioValidationTest, DeepNestingIsRefusedBeforeTheParser) {
  std::string key = "a";
  for (int i = 0; i < 50000; ++i) key += ".a";
  EXPECT_EQ(ErrorOf("name = \"x\"\n[" + key + "]\n"),
            "test.toml:2: keys nested more than 64 levels deep");
  EXPECT_EQ(ErrorOf(key + " = 1\n"),
            "test.toml:1: keys nested more than 64 levels deep");
  EXPECT_EQ(ErrorOf("x = " + std::string(50000, '[') + std::string(50000, ']') +
                    "\n"),
            "test.toml:1: arrays or tables nested more than 64 levels deep");
  std::string inline_tables = "x = ";
  for (int i = 0; i < 50000; ++i) inline_tables += "{a = ";
  EXPECT_EQ(ErrorOf(inline_tables),
            "test.toml:1: arrays or tables nested more than 64 levels deep");
  EXPECT_EQ(OverrideErrorOf("robot.start=" + std::string(100, '[')),
            "--set robot.start: arrays or tables nested more than 64 levels "
            "deep");
  // At the limit, floats in values, dots in strings and comments: parsed.
  EXPECT_NO_THROW(CheckTomlNesting(DefaultScenarioText(), "pr3.toml"));
  std::string deepest = "a";
  for (int i = 1; i < 64; ++i) deepest += ".a";
  EXPECT_NO_THROW(CheckTomlNesting(deepest + " = 1\n", "t"));
  EXPECT_THROW(CheckTomlNesting(deepest + ".a = 1\n", "t"), InputError);
  std::string floats = "x = [";
  for (int i = 0; i < 1000; ++i) floats += "1.5, ";
  EXPECT_NO_THROW(CheckTomlNesting(floats + "2.5]\ny = \"a.b.c.d\" # e.f.g\n"
                                            "z = \"\"\"\n[[[[\n\"\"\"\n",
                                   "t"));
  EXPECT_NO_THROW(CheckTomlNesting(
      "p = {q = [1.5, 2.5], r = {s = 3.5}}\n[[obstacle]]\nc = [0.5, 1.5]\n",
      "t"));
}

TEST(ScenarioValidationTest, UnknownKeysSuggestTheClosest) {
  EXPECT_EQ(ErrorOf("[noise]\nsigm = [1, 1, 1]\n"),
            "test.toml:2:1: noise.sigm: unknown key (did you mean "
            "'noise.sigma'?)");
  EXPECT_EQ(ErrorOf("[robots]\nstart = [0, 0, 0]\n"),
            "test.toml:1:2: robots: unknown key (did you mean 'robot'?)");
  EXPECT_EQ(ErrorOf("[time]\nbananas = 1\n"),
            "test.toml:2:1: time.bananas: unknown key");
  // Keys of another reference kind are unknown for this one.
  EXPECT_NE(ErrorOf("[reference]\nradius = 1\n")
                .find("reference.radius: "
                      "unknown key"),
            std::string::npos);
}

TEST(ScenarioValidationTest, RejectsOutOfRangeValues) {
  EXPECT_NE(ErrorOf("[cost]\ngamma = 1.5\n")
                .find("cost.gamma: expected a "
                      "discount in (0, 1]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[cost]\nQ = [[1, 2], [2, 1]]\n").find("eigenvalue -1"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[cost]\nR = [[1, 2], [0, 1]]\n").find("unsymmetric"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[cost]\nR = 0\n").find("cost.R: expected a positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[arena]\nx_limits = [1, 1]\n").find("lower < upper"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[noise]\nstream = \"gauss\"\n")
                .find("expected one of \"default\", \"numpy-legacy\", "
                      "\"off\", found \"gauss\""),
            std::string::npos);
  EXPECT_NE(ErrorOf("[noise]\nstream = \"numpy-legacy\"\nseed = 4294967296\n")
                .find("seeds from 0 to 4294967295"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[noise]\nseed = -1\n").find("expected an integer from 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[time]\nduration = 1e9\n").find("more than the limit"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name = \"../etc\"\n").find("name: expected 1 to 64"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[reference]\nkind = \"csv\"\n")
                .find("a csv reference needs reference.path"),
            std::string::npos);
}

TEST(ScenarioTest, SafetySectionReadsValidatesAndResolves) {
  const SafetyOptions defaults;
  const Scenario embedded = DefaultScenario();
  EXPECT_EQ(embedded.safety.mode, defaults.mode);
  EXPECT_EQ(embedded.safety.margin_m, defaults.margin_m);
  EXPECT_EQ(embedded.safety.margin_sigma_multiple,
            defaults.margin_sigma_multiple);
  EXPECT_EQ(embedded.safety.decay, defaults.decay);
  EXPECT_EQ(embedded.cec.detour_trigger, CecOptions{}.detour_trigger);
  EXPECT_EQ(embedded.cec.penalty_distance_m, CecOptions{}.penalty_distance_m);
  // "auto" filters the planning controllers, not the starter's.
  Scenario s = embedded;
  EXPECT_TRUE(SafetyFilterOn(s));
  s.controller = ControllerKind::kP;
  EXPECT_FALSE(SafetyFilterOn(s));
  ApplyOverride("safety.mode=on", &s);
  EXPECT_TRUE(SafetyFilterOn(s));
  ApplyOverride("safety.decay=0.25", &s);
  ApplyOverride("cec.penalty_distance=2", &s);
  Scenario back;
  ApplyScenarioToml(FormatScenarioToml(s), "resolved.toml", "", &back);
  EXPECT_EQ(back.safety.mode, SafetyMode::kOn);
  EXPECT_EQ(back.safety.decay, 0.25);
  EXPECT_EQ(back.cec.penalty_distance_m, 2.0);
  EXPECT_EQ(ErrorOf("[safety]\nmode = \"always\"\n"),
            "test.toml:2:8: safety.mode: expected one of \"auto\", \"on\", "
            "\"off\", found \"always\"");
  EXPECT_EQ(
      ErrorOf("[safety]\ndecay = 0\n"),
      "test.toml:2:9: safety.decay: expected a fraction in (0, 1], found 0");
  EXPECT_NE(ErrorOf("[safety]\nmargin = -0.1\n")
                .find("safety.margin: expected a number >= 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[cec]\npenalty_distance = 0\n")
                .find("cec.penalty_distance: expected a distance > 0"),
            std::string::npos);
}

TEST(ScenarioValidationTest, SyntaxErrorsNameTheLine) {
  EXPECT_NE(ErrorOf("[time]\ndt = = 3\n").find("test.toml:2:"),
            std::string::npos);
}

TEST(ScenarioOverrideTest, SetsAnyKey) {
  Scenario s = DefaultScenario();
  ApplyOverride("robot.start=[2,0,0]", &s);
  ApplyOverride("noise.seed=99", &s);
  ApplyOverride("reference.kind=circle", &s);  // bare word as a string
  ApplyOverride("name=other", &s);
  ApplyOverride("obstacle=[]", &s);
  EXPECT_EQ(s.start.x, 2.0);
  EXPECT_EQ(s.seed, 99u);
  EXPECT_EQ(s.reference.kind, ReferenceKind::kCircle);
  EXPECT_EQ(s.name, "other");
  EXPECT_TRUE(s.world.obstacles.empty());
}

// --set assignments are read together, as one document: keys that depend
// on each other come in any order, and the last of a key wins.
TEST(ScenarioOverrideTest, AssignmentsAreReadTogether) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "safetrack_override_test";
  std::filesystem::create_directories(folder);
  const std::string csv = (folder / "ref.csv").string();
  std::ofstream(csv) << "x,y,theta\n0,0,0\n1,0.5,0.25\n";
  for (const std::vector<std::string>& order :
       {std::vector<std::string>{"reference.kind=csv", "reference.path=" + csv},
        std::vector<std::string>{"reference.path=" + csv,
                                 "reference.kind=csv"}}) {
    Scenario s = DefaultScenario();
    ApplyOverrides(order, &s);
    EXPECT_EQ(s.reference.kind, ReferenceKind::kCsv);
    ASSERT_EQ(s.reference.waypoints.size(), 2u);
    EXPECT_EQ(s.reference.waypoints[1].theta_radians, 0.25);
  }
  Scenario s = DefaultScenario();
  ApplyOverrides({"noise.seed=3", "time.dt=0.25", "noise.seed=7"}, &s);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.dt_seconds, 0.25);
  // Alone, kind = csv still needs its path.
  EXPECT_EQ(OverrideErrorOf("reference.kind=csv"),
            "--set reference.kind: a csv reference needs reference.path");
  std::filesystem::remove_all(folder);
}

// A run folder keeps its own copy of a CSV reference: scenario.toml names
// reference.csv beside it, which holds the same waypoints to the bit.
TEST(ScenarioTest, RunFolderFilesCarryTheirReference) {
  Scenario s = DefaultScenario();
  EXPECT_EQ(RunScenarioFiles(s).size(), 1u);
  s.reference.kind = ReferenceKind::kCsv;
  s.reference.csv_path = "/somewhere/else/my ref.csv";
  s.reference.waypoints = {{0.1, 1.0 / 3.0, -2.5}, {1e-17, 2.0, 3.14159}};
  const std::vector<ScenarioFile> files = RunScenarioFiles(s);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].name, "scenario.toml");
  EXPECT_NE(files[0].bytes.find("path = 'reference.csv'"), std::string::npos)
      << files[0].bytes;
  EXPECT_EQ(files[1].name, "reference.csv");
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "safetrack_run_files_test";
  std::filesystem::create_directories(folder);
  for (const ScenarioFile& file : files) {
    std::ofstream(folder / file.name) << file.bytes;
  }
  const Scenario loaded = LoadScenario((folder / "scenario.toml").string());
  ASSERT_EQ(loaded.reference.waypoints.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(loaded.reference.waypoints[i].x, s.reference.waypoints[i].x);
    EXPECT_EQ(loaded.reference.waypoints[i].y, s.reference.waypoints[i].y);
    EXPECT_EQ(loaded.reference.waypoints[i].theta_radians,
              s.reference.waypoints[i].theta_radians);
  }
  std::filesystem::remove_all(folder);
}

TEST(ScenarioOverrideTest, ValidatesLikeTheFile) {
  EXPECT_EQ(OverrideErrorOf("noise.sigma=[1,-1,1]"),
            "--set noise.sigma: expected standard deviations "
            ">= 0, found -1");
  EXPECT_EQ(OverrideErrorOf("time.dtt=1"),
            "--set time.dtt: unknown key (did you mean "
            "'time.dt'?)");
  EXPECT_NE(OverrideErrorOf("robot.start").find("expected section.key=value"),
            std::string::npos);
  EXPECT_NE(OverrideErrorOf("controller.kind=bogus").find("expected one of"),
            std::string::npos);
}

TEST(ScenarioTest, WorkLimitsAreWrittenOnlyWhenChanged) {
  Scenario scenario = DefaultScenario();
  const std::string text = FormatScenarioToml(scenario);
  EXPECT_EQ(text.find("max_step_seconds"), std::string::npos);
  EXPECT_EQ(text.find("max_pixels"), std::string::npos);
  ApplyOverride("cec.max_step_seconds=30", &scenario);
  ApplyOverride("render.max_pixels=1e10", &scenario);
  Scenario back = DefaultScenario();
  ApplyScenarioToml(FormatScenarioToml(scenario), "back.toml", "", &back);
  EXPECT_EQ(back.cec.max_step_seconds, 30.0);
  EXPECT_EQ(back.render.max_pixels, 1e10);
  EXPECT_THROW(ApplyOverride("cec.max_step_seconds=-1", &scenario), InputError);
  EXPECT_THROW(ApplyOverride("render.max_pixels=0", &scenario), InputError);
}

TEST(RenderSettingsTest, AnimationCostCountsFramesPixelsAndSamples) {
  // Every stride-th sample and the last.
  EXPECT_EQ(AnimationFrameCount(241, 1), 241);
  EXPECT_EQ(AnimationFrameCount(241, 2), 121);
  EXPECT_EQ(AnimationFrameCount(241, 7), 36);  // 0, 7, ..., 238, and 240
  EXPECT_EQ(AnimationFrameCount(1, 5), 1);
  EXPECT_EQ(AnimationFrameCount(0, 1), 0);
  RenderSettings settings;
  EXPECT_DOUBLE_EQ(AnimationPixels(settings, 241), 800.0 * 800 * 241);
  settings.view = RenderView::k3d;
  EXPECT_DOUBLE_EQ(AnimationPixels(settings, 241), 4 * 800.0 * 800 * 241);
  settings.view = RenderView::kTop;
  EXPECT_NO_THROW(CheckAnimationCost(settings, 241, "animation.gif"));
  try {
    CheckAnimationCost(settings, 1'000'001, "animation.gif");
    FAIL() << "a million frames were allowed";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "animation.gif: 1000001 frames of 800 x 800 px are 6.4e+11 "
              "pixels (about 43 min to draw), more than render.max_pixels "
              "= 4e+09; draw every n-th step (render.stride), a smaller "
              "--size, or raise render.max_pixels");
  }
  settings.stride = 1000;
  EXPECT_NO_THROW(CheckAnimationCost(settings, 1'000'001, "animation.gif"));
}

// Polygon obstacles: read among the circles, written back exactly, and
// refused with the key's line when they are not simple polygons or reach a
// controller that keeps clear of circles only.
TEST(ScenarioTest, PolygonObstacles) {
  const std::string text =
      "[[obstacle]]\ncenter = [0, 0]\nradius = 0.5\n\n"
      "[[obstacle]]\npolygon = [[1, 1], [2, 1], [2, 2.5], [1, 2]]\n";
  const Scenario s = Apply(text);
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  ASSERT_EQ(s.world.polygons.size(), 1u);
  EXPECT_EQ(s.world.polygons[0].vertices.size(), 4u);
  EXPECT_EQ(s.world.polygons[0].vertices[2].y, 2.5);
  Scenario back = DefaultScenario();
  ApplyScenarioToml(FormatScenarioToml(s), "resolved.toml", "", &back);
  EXPECT_EQ(FormatScenarioToml(back), FormatScenarioToml(s));
  ASSERT_EQ(back.world.polygons.size(), 1u);
  EXPECT_EQ(back.world.Clearance(1.5, 1.5), s.world.Clearance(1.5, 1.5));

  EXPECT_EQ(
      ErrorOf("[[obstacle]]\npolygon = [[0, 0], [1, 1], [1, 0], [0, 1]]\n"),
      "test.toml:2:11: obstacle[1].polygon: edges 1 and 3 cross (a "
      "polygon must be simple)");
  EXPECT_EQ(ErrorOf("[[obstacle]]\npolygon = [[0, 0], [1]]\n"),
            "test.toml:2:20: obstacle[1].polygon: expected an array of [x, y] "
            "points, found an array of 1 element");
  EXPECT_EQ(ErrorOf("[[obstacle]]\npolygon = [[0, 0], [1, 0], [0, 1]]\n"
                    "radius = 1\n"),
            "test.toml:3:10: obstacle[1].radius: a polygon obstacle takes no "
            "center or radius");

  // The controllers that keep clear of obstacles take circles only; the P
  // controller (which ignores them) runs among polygons with the safety
  // filter off, its default.
  Scenario cec = s;
  cec.controller = ControllerKind::kCec;
  try {
    MakeSimulationOptions(cec);
    ADD_FAILURE() << "the safety filter took a polygon";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("keeps clear of circles only"),
              std::string::npos);
  }
  Scenario p = s;
  p.controller = ControllerKind::kP;
  EXPECT_NO_THROW(MakeSimulationOptions(p));
}

}  // namespace
}  // namespace safetrack
