// The public API (include/ukemi/) on real scenes: loading with overrides, the controller
// registry, user hooks, external controllers from scenario files, failures as values, outputs,
// and two runs on two threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ukemi/ukemi.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;

/// A scene file name in the source tree's scenes/, so that the include resolves.
const std::string kName = UKEMI_SOURCE_DIR "/scenes/api_test.fall";

/// hrp4like standing for `duration`, with `controller` as its controller line.
std::string Standing(const std::string& controller, const std::string& duration = "0.2 s") {
  return "include \"common/hrp4like_standing.fall\"\nscenario \"api\"\n" + controller +
         "\nsimulate " + duration + "\nexpect no joint limit hit\n";
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Counts its ticks and checks what it is given; optionally throws after `throw_after_s`.
class CountingHook : public ControlHook {
 public:
  explicit CountingHook(double throw_after_s = -1) : throw_after_s_(throw_after_s) {}
  void Tick(const SensorReadings& sensors, const RobotModel& model, ServoCommand& cmd) override {
    EXPECT_EQ(sensors.q.size(), model.num_joints());
    EXPECT_EQ(cmd.q_ref.size(), model.num_joints());
    EXPECT_GE(sensors.t, last_t_);
    last_t_ = sensors.t;
    ++ticks;
    if (throw_after_s_ >= 0 && sensors.t > throw_after_s_) throw std::runtime_error("boom");
  }
  std::string phase() const override { return "counting"; }
  long long ticks = 0;

 private:
  double throw_after_s_;
  double last_t_ = -1;
};

TEST(ControllerRegistry, NamesAreWordsRegisteredOnce) {
  ControllerRegistry r;
  const auto factory = [](const RobotModel&, const ControllerSpec&) {
    return std::make_unique<CountingHook>();
  };
  r.Register("zeta", factory);
  r.Register("_alpha2", factory);
  EXPECT_EQ(r.names(), (std::vector<std::string>{"_alpha2", "zeta"}));
  EXPECT_TRUE(r.Contains("zeta"));
  EXPECT_FALSE(r.Contains("Zeta"));
  EXPECT_THROW(r.Register("zeta", factory), std::invalid_argument);
  for (const char* bad : {"", "9lives", "two words", "a-b", "\"q\""})
    EXPECT_THROW(r.Register(bad, factory), std::invalid_argument) << bad;
  EXPECT_THROW(r.Register("empty", ControllerRegistry::Factory{}), std::invalid_argument);
}

TEST(LoadScene, MalformedSetIsADiagnostic) {
  LoadOptions o;
  o.sets = {"duration=1 s", "noequals"};
  const LoadedScene s = LoadSceneText(Standing("controller stiff"), kName, o);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.FormatDiagnostics(),
            "--set:2:1: error: expected KEY=VALUE, got 'noequals'\n  noequals\n  ^~~~~~~~\n");
}

TEST(LoadScene, SetAndStrategyApply) {
  LoadOptions o;
  o.sets = {"duration=0.1 s", "controller.period=2 ms"};
  o.strategy = "none";
  const LoadedScene s = LoadSceneText(Standing("controller stiff"), kName, o);
  ASSERT_TRUE(s.ok()) << s.FormatDiagnostics();
  EXPECT_DOUBLE_EQ(s.scenario->world.sim.duration_s, 0.1);
  EXPECT_DOUBLE_EQ(s.scenario->controller.period_s, 0.002);
  EXPECT_EQ(s.scenario->controller.strategy, "none");
}

TEST(LoadScene, MissingFileAndSyntaxErrorsKeepTheirLocation) {
  const LoadedScene missing = LoadScene("/nonexistent/x.fall");
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.FormatDiagnostics().find("/nonexistent/x.fall"), std::string::npos);
  const LoadedScene bad = LoadSceneText("simulate fast\n", "bad.fall");
  EXPECT_FALSE(bad.ok());
  ASSERT_FALSE(bad.diagnostics.empty());
  EXPECT_EQ(bad.diagnostics.front().where.file, "bad.fall");
  EXPECT_EQ(bad.diagnostics.front().where.line, 1);
  EXPECT_EQ(Simulate(bad).code, ExitCode::kInvalidInput);
}

TEST(Simulate, UserHookRunsEveryControlPeriod) {
  const LoadedScene scene = LoadSceneText(Standing("controller stiff period 5 ms"), kName);
  ASSERT_TRUE(scene.ok()) << scene.FormatDiagnostics();
  CountingHook hook;
  RunOptions o;
  o.hook = &hook;
  o.hook_name = "counting";
  const RunResult r = Simulate(scene, o);
  EXPECT_EQ(r.code, ExitCode::kOk) << r.messages;
  EXPECT_TRUE(r.simulated);
  EXPECT_TRUE(r.report.complete);
  EXPECT_EQ(r.report.strategy, "external:counting");
  EXPECT_EQ(hook.ticks, r.recording.control_ticks);
  EXPECT_NEAR(static_cast<double>(hook.ticks), 0.2 / 0.005, 1.0);
  EXPECT_EQ(r.report.metrics.control_ticks, hook.ticks);
  ASSERT_FALSE(r.recording.phase.empty());
  EXPECT_EQ(r.recording.phase.back(), "counting");
  ASSERT_EQ(r.report.expectations.size(), 1u);
  EXPECT_TRUE(r.report.expectations[0].passed);
  ASSERT_TRUE(r.robot);
  EXPECT_EQ(r.robot->JointNames().size(), r.recording.joint_names.size());
}

TEST(Simulate, OwnHookReplacesTheScenariosController) {
  // The scenario names a controller nobody registered: RunOptions::hook takes its place.
  const LoadedScene scene = LoadSceneText(Standing("controller external nobody"), kName);
  ASSERT_TRUE(scene.ok()) << scene.FormatDiagnostics();
  EXPECT_EQ(Check(scene).code, ExitCode::kInvalidInput);
  CountingHook hook;
  RunOptions o;
  o.hook = &hook;
  o.hook_name = "mine";
  const RunResult r = Simulate(scene, o);
  EXPECT_EQ(r.code, ExitCode::kOk) << r.messages;
  EXPECT_EQ(r.report.strategy, "external:mine");
  EXPECT_GT(hook.ticks, 0);
}

TEST(Simulate, ExternalControllerFromTheScenarioGetsItsSpec) {
  ControllerRegistry registry;
  int made = 0;
  double period = 0;
  CountingHook* made_hook = nullptr;
  registry.Register("counting", [&](const RobotModel& model, const ControllerSpec& spec) {
    ++made;
    period = spec.period_s;
    EXPECT_GT(model.num_joints(), 0);
    auto hook = std::make_unique<CountingHook>();
    made_hook = hook.get();
    return hook;
  });
  const LoadedScene scene =
      LoadSceneText(Standing("controller external counting period 10 ms"), kName);
  ASSERT_TRUE(scene.ok()) << scene.FormatDiagnostics();
  RunOptions o;
  o.controllers = &registry;
  EXPECT_EQ(Check(scene, o).code, ExitCode::kOk);
  EXPECT_EQ(made, 1);
  const RunResult r = Simulate(scene, o);
  EXPECT_EQ(r.code, ExitCode::kOk) << r.messages;
  EXPECT_EQ(made, 2);
  EXPECT_DOUBLE_EQ(period, 0.01);
  EXPECT_EQ(r.report.strategy, "external:counting");
  EXPECT_NEAR(static_cast<double>(r.recording.control_ticks), 0.2 / 0.01, 1.0);
  EXPECT_NE(made_hook, nullptr);
}

TEST(Check, UnregisteredExternalControllerHasAnExactDiagnostic) {
  ControllerRegistry registry;
  const auto factory = [](const RobotModel&, const ControllerSpec&) {
    return std::make_unique<CountingHook>();
  };
  registry.Register("crouch_on_tilt", factory);
  registry.Register("stand", factory);
  const LoadedScene scene = LoadSceneText(Standing("controller external crouch_on_tlt"), kName);
  ASSERT_TRUE(scene.ok()) << scene.FormatDiagnostics();
  RunOptions o;
  o.controllers = &registry;
  for (const RunResult& r : {Check(scene, o), Simulate(scene, o)}) {
    EXPECT_EQ(r.code, ExitCode::kInvalidInput);
    EXPECT_FALSE(r.simulated);
    EXPECT_EQ(r.messages, kName +
                              ":3:21: error: no external controller named 'crouch_on_tlt' is "
                              "registered\n"
                              "  controller external crouch_on_tlt\n"
                              "                      ^~~~~~~~~~~~~\n"
                              "  hint: did you mean 'crouch_on_tilt'? registered controllers: "
                              "crouch_on_tilt, stand\n");
    EXPECT_EQ(r.report.input_error, r.messages);
  }
  const RunResult none = Check(scene);  // No registry at all.
  EXPECT_EQ(none.code, ExitCode::kInvalidInput);
  EXPECT_NE(none.messages.find("this program registers no external controllers"), std::string::npos)
      << none.messages;
}

TEST(Simulate, AThrowingHookIsARuntimeFailureValue) {
  const LoadedScene scene = LoadSceneText(Standing("controller stiff"), kName);
  CountingHook hook(0.05);
  RunOptions o;
  o.hook = &hook;
  const RunResult r = Simulate(scene, o);
  EXPECT_EQ(r.code, ExitCode::kRuntimeFailure);
  EXPECT_TRUE(r.simulated);
  EXPECT_FALSE(r.report.complete);
  EXPECT_NE(r.report.failure.find("boom"), std::string::npos) << r.report.failure;
  EXPECT_NE(r.messages.find("error: simulation failed"), std::string::npos) << r.messages;
}

TEST(Simulate, ProgressCanStopTheRun) {
  const LoadedScene scene = LoadSceneText(Standing("controller stiff", "1 s"), kName);
  RunOptions o;
  double last = 0;
  o.progress = [&last](double t) {
    last = t;
    return t < 0.1;
  };
  const RunResult r = Simulate(scene, o);
  EXPECT_EQ(r.code, ExitCode::kInterrupted);
  EXPECT_FALSE(r.report.complete);
  EXPECT_GE(last, 0.1);
  EXPECT_LT(r.report.sim_time_s, 0.5);
}

TEST(WriteOutputs, WritesTheThreeFilesOfASimulatedRunOnly) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ukemi_api_outputs";
  fs::remove_all(dir);
  const LoadedScene scene = LoadSceneText(Standing("controller stiff"), kName);
  const RunResult r = Simulate(scene);
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  const OutputStatus s = WriteOutputs(r, {dir.string(), "", {}});
  EXPECT_TRUE(s.ok) << s.messages;
  EXPECT_EQ(s.out_dir, dir.string());
  const nlohmann::json summary = nlohmann::json::parse(Read(dir / "summary.json"));
  EXPECT_EQ(summary["scenario"], "api");
  EXPECT_EQ(summary["strategy"], "stiff");
  EXPECT_EQ(summary["passed"], true);
  EXPECT_EQ(summary["expectations"].size(), 1u);
  EXPECT_TRUE(fs::exists(dir / "timeseries.csv"));
  EXPECT_NE(Read(dir / "junit.xml").find("<testsuite"), std::string::npos);
  EXPECT_NE(FormatSummary(r).find("PASS  no joint limit hit"), std::string::npos)
      << FormatSummary(r);

  const fs::path none = dir / "not_simulated";
  const OutputStatus n = WriteOutputs(Check(scene), {none.string(), "", {}});
  EXPECT_FALSE(n.ok);
  EXPECT_FALSE(fs::exists(none));
  EXPECT_NE(n.messages.find("was not simulated"), std::string::npos) << n.messages;
}

TEST(WriteOutputs, ReplacesARunsFolderWholeAndNothingElse) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ukemi_api_outputs_replace";
  fs::remove_all(dir);
  const RunResult r = Simulate(LoadSceneText(Standing("controller stiff"), kName));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "plot_old.png") << "an earlier run's plot";
  EXPECT_EQ(RunFolderProblem((dir / "run").string()), "");
  ASSERT_TRUE(WriteOutputs(r, {(dir / "run").string(), "", {}}).ok);
  EXPECT_FALSE(fs::exists(dir / "run" / "plot_old.png"));
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));

  // A folder that holds something no run writes is not replaced.
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "mine";
  const std::string problem = RunFolderProblem((dir / "mine").string());
  EXPECT_NE(problem.find("notes.txt"), std::string::npos) << problem;
  const OutputStatus refused = WriteOutputs(r, {(dir / "mine").string(), "", {}});
  EXPECT_FALSE(refused.ok);
  EXPECT_EQ(refused.error, problem);
  EXPECT_TRUE(fs::exists(dir / "mine" / "notes.txt"));
  EXPECT_FALSE(fs::exists(dir / "mine" / "summary.json"));
  EXPECT_NE(RunFolderProblem(".").find("name a folder"), std::string::npos);
  fs::remove_all(dir);
}

TEST(WriteRunOutputs, AFailureMakesTheRunAnIncompleteRuntimeFailure) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ukemi_api_outputs_fail";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  RunResult r = Simulate(LoadSceneText(Standing("controller stiff"), kName));
  ASSERT_EQ(r.code, ExitCode::kOk) << r.messages;
  const OutputStatus s = WriteRunOutputs(r, {(dir / "file" / "run").string(), "", {}});
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.error.find("Not a directory"), std::string::npos) << s.error;
  EXPECT_EQ(r.code, ExitCode::kRuntimeFailure);
  EXPECT_FALSE(r.report.complete);
  EXPECT_FALSE(r.report.passed());
  EXPECT_EQ(r.report.failure, "outputs not written: " + s.error);
  EXPECT_NE(r.messages.find("error: cannot write the outputs: "), std::string::npos);
  EXPECT_EQ(FormatSummary(r).find("PASSED"), std::string::npos) << FormatSummary(r);

  std::string error;
  EXPECT_FALSE(ClaimRunFolder((dir / "file" / "run").string(), error));
  EXPECT_NE(error.find("Not a directory"), std::string::npos) << error;
  EXPECT_FALSE(CheckOutputFile((dir / "file" / "junit.xml").string(), error));
  EXPECT_FALSE(CheckOutputFile(dir.string(), error));
  EXPECT_NE(error.find("is a folder"), std::string::npos) << error;
  const std::shared_ptr<OutputClaim> claim = ClaimRunFolder((dir / "run").string(), error);
  EXPECT_TRUE(claim) << error;
  EXPECT_TRUE(fs::exists(dir / "run.lock"));
  fs::remove_all(dir);
}

TEST(Simulate, TwoThreadsTwoWorldsSameResult) {
  const LoadedScene scene = LoadSceneText(Standing("controller stiff"), kName);
  RunResult a, b;
  std::thread ta([&] { a = Simulate(scene); });
  std::thread tb([&] { b = Simulate(scene); });
  ta.join();
  tb.join();
  ASSERT_EQ(a.code, ExitCode::kOk) << a.messages;
  ASSERT_EQ(b.code, ExitCode::kOk) << b.messages;
  EXPECT_EQ(a.recording.q, b.recording.q);  // Deterministic and independent.
  EXPECT_EQ(a.report.metrics.imu_peak_mps2, b.report.metrics.imu_peak_mps2);
}

TEST(DataDirs, TheSourceTreeIsFoundFromTheBuildTree) {
  const std::vector<std::string> dirs = DataDirs();
  ASSERT_FALSE(dirs.empty());
  EXPECT_TRUE(fs::is_directory(fs::path(dirs.front()) / "robots")) << dirs.front();
  const std::vector<std::string> robots = StandardRobotDirs();
  EXPECT_NE(std::find(robots.begin(), robots.end(),
                      (fs::path(UKEMI_SOURCE_DIR) / "robots").lexically_normal().string()),
            robots.end());
  EXPECT_STREQ(LibraryVersion(), UKEMI_VERSION_STRING);
}

}  // namespace
}  // namespace ukemi
