// The built `ukemi` binary end to end: exit codes (DESIGN.md §3), output files and their keys,
// diagnostics on stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tinyxml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/common/process_output.h"

namespace {
namespace fs = std::filesystem;

using Result = ukemi::test::ProcessResult;
using ukemi::test::ReadWholeFile;
using ukemi::test::ShellQuote;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / "ukemi_cli_e2e" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  Result Ukemi(const std::vector<std::string>& args) const {
    std::string command = ShellQuote(UKEMI_EXE);
    for (const std::string& a : args) command += " " + ShellQuote(a);
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    command += " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadWholeFile(out);
    r.err = ReadWholeFile(err);
    return r;
  }

  static std::string Scene(const std::string& name) {
    return (fs::path(UKEMI_TEST_SOURCE_DIR) / "scenes" / name).string();
  }

  /// drop_1m.fall without its expectations, plus `extra` lines, in the test's folder; relative
  /// `include "..."` paths are made absolute so that they still resolve.
  fs::path DropSceneWith(const std::string& extra) const {
    std::stringstream in(ReadWholeFile(Scene("drop_1m.fall")));
    std::string text;
    for (std::string line; std::getline(in, line);) {
      const size_t first = line.find_first_not_of(" \t");
      if (first != std::string::npos && line.compare(first, 6, "expect") == 0) continue;
      const size_t quote = line.find('"');
      if (first != std::string::npos && line.compare(first, 7, "include") == 0 &&
          quote != std::string::npos && line[quote + 1] != '/')
        line.insert(quote + 1, (fs::path(UKEMI_TEST_SOURCE_DIR) / "scenes").string() + "/");
      text += line + "\n";
    }
    const fs::path path = dir_ / "drop_modified.fall";
    std::ofstream(path) << text << extra;
    return path;
  }

  fs::path dir_;
};

TEST_F(CliTest, CheckTalosAsPublishedPrintsWhereItsArmatureComesFrom) {
  // Refused before: six link errors (four 0 kg frames, two gripper parts on fixed joints).
  const Result r = Ukemi({"check", Scene("talos_stand.fall")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // The one warning, at the robot line of the file robot init drafted: the grippers' joints
  // have no rotor_params (check's light-link rule).
  EXPECT_EQ(r.err.rfind(std::string(UKEMI_TEST_SOURCE_DIR) +
                            "/robots/talos_reduced/robot.fall:3:7: warning: 2 light links have no "
                            "armature (the mass the joint "
                            "moves is below 1 % of the robot's 90.3 kg): gripper_left_joint "
                            "(0.169 kg), gripper_right_joint (0.169 kg)\n",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(r.out,
            "ok: " + Scene("talos_stand.fall") +
                " (Talos standing 5 s, strategy none)\n"
                "  armature: 30 of 32 joints from talos.srdf <rotor_params>; none for 2 of 32: "
                "gripper_left_joint, gripper_right_joint\n");
}

TEST_F(CliTest, RobotInitWritesSevenFilesThatCheckAndPrintsItsGuesses) {
  const fs::path out = dir_ / "talos";
  const std::string urdf = std::string(UKEMI_TEST_SHARED_DIR) +
                           "/robots/example-robot-data/robots/talos_data/robots/talos_reduced.urdf";
  const Result r = Ukemi({"robot", "init", urdf, "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("note: left elbow arm_left_4_joint: straight at q = -0.187 rad, flexes "
                       "toward q -"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("note: servo gains: 32 joints;"), std::string::npos) << r.out;
  for (const char* f : {"fall_controller.txt", "standing.txt", "robot.fall", "stand.fall",
                        "front_fall.fall", "back_fall.fall", "side_fall.fall"}) {
    EXPECT_NE(r.out.find("wrote " + (out / f).string() + "\n"), std::string::npos) << f;
    if (std::string(f).ends_with(".fall") && std::string(f) != "robot.fall") {
      const Result check = Ukemi({"check", (out / f).string(), "--quiet"});
      EXPECT_EQ(check.code, 0) << f << "\n" << check.err;
    }
  }
  // A second time: the files are there, nothing is written (2), unless --force.
  const Result again = Ukemi({"robot", "init", urdf, "--out", out.string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("ukemi robot init: error: these files exist and were left as they "
                           "are (--force replaces them):"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(Ukemi({"robot", "init", urdf, "--out", out.string(), "--force"}).code, 0);
}

TEST_F(CliTest, RobotInitUsageErrors) {
  const Result repair = Ukemi({"robot", "init", "x.urdf", "--repair", "mass"});
  EXPECT_EQ(repair.code, 2);
  EXPECT_NE(repair.err.find("ukemi: error: --repair expects 'inertia', got 'mass'\n"),
            std::string::npos)
      << repair.err;
  const Result missing = Ukemi({"robot", "init", (dir_ / "none.urdf").string()});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find((dir_ / "none.urdf").string()), std::string::npos) << missing.err;
  EXPECT_EQ(Ukemi({"robot"}).code, 2);
}

TEST_F(CliTest, RunDropWritesTheThreeFilesAndExitsZero) {
  const fs::path out = dir_ / "drop";
  const Result r = Ukemi({"run", Scene("drop_1m.fall"), "--quiet", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  ASSERT_TRUE(fs::exists(out / "timeseries.csv"));
  ASSERT_TRUE(fs::exists(out / "junit.xml"));
  const nlohmann::ordered_json summary = nlohmann::ordered_json::parse(ReadWholeFile(out / "summary.json"));
  std::vector<std::string> keys;
  for (auto it = summary.begin(); it != summary.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"scenario", "file", "strategy", "passed", "complete",
                                            "sim_time_s", "wall_time_s", "expectations", "metrics",
                                            "controller_events", "robot"}));
  // hrp4like's armature: every joint from its rotor_inertia.txt.
  ASSERT_EQ(summary["robot"]["armature"].size(), 30u);
  for (const auto& a : summary["robot"]["armature"])
    EXPECT_TRUE(a["source"].get<std::string>().ends_with("robots/hrp4like/rotor_inertia.txt")) << a;
  EXPECT_TRUE(summary["robot"]["joints_without_armature"].empty());
  EXPECT_TRUE(summary["robot"]["inertia_repairs"].empty());
  EXPECT_EQ(summary["passed"], true);
  EXPECT_EQ(summary["complete"], true);
  EXPECT_GT(summary["sim_time_s"].get<double>(), 0.5);
  for (const char* metric : {"imu_peak_mps2", "joint_limit_hits", "first_impact_s",
                             "first_impact_bodies", "max_torque_ratio", "realtime_factor"})
    EXPECT_TRUE(summary["metrics"].contains(metric)) << metric;
  // A drop: the first impact is on the feet at ≈0.45 s (DESIGN.md §6).
  ASSERT_TRUE(summary["metrics"]["first_impact_s"].is_number());
  EXPECT_NEAR(summary["metrics"]["first_impact_s"].get<double>(), 0.45, 0.05);
  for (const auto& e : summary["expectations"]) {
    std::vector<std::string> ek;
    for (auto it = e.begin(); it != e.end(); ++it) ek.push_back(it.key());
    EXPECT_EQ(ek, (std::vector<std::string>{"text", "line", "passed", "measured", "limit", "unit"}));
  }
  std::stringstream csv(ReadWholeFile(out / "timeseries.csv"));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,phase,", 0), 0u) << header;
  const auto columns = std::count(header.begin(), header.end(), ',');
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    ASSERT_EQ(std::count(row.begin(), row.end(), ','), columns) << "row " << rows;
  }
  EXPECT_GT(rows, 100);
  TiXmlDocument junit;
  ASSERT_TRUE(junit.LoadFile((out / "junit.xml").string().c_str())) << junit.ErrorDesc();
  EXPECT_EQ(std::string(junit.RootElement()->FirstChildElement("testsuite")->Attribute("tests")),
            std::to_string(summary["expectations"].size()));
}

TEST_F(CliTest, FailingExpectationExitsOneAndPointsAtItsLine) {
  const fs::path scene = DropSceneWith("expect imu peak < 0.01 g\n");
  const fs::path out = dir_ / "out";
  const Result r = Ukemi({"run", scene.string(), "--out", out.string()});
  ASSERT_EQ(r.code, 1) << r.out << r.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadWholeFile(out / "summary.json"));
  EXPECT_EQ(summary["passed"], false);
  ASSERT_EQ(summary["expectations"].size(), 1u);
  EXPECT_EQ(summary["expectations"][0]["passed"], false);
  EXPECT_EQ(summary["expectations"][0]["unit"], "m/s^2");
  EXPECT_GT(summary["expectations"][0]["measured"].get<double>(), 9.0);
  EXPECT_NE(r.out.find("imu peak < 0.01 g"), std::string::npos) << r.out;
  const std::string junit = ReadWholeFile(out / "junit.xml");
  EXPECT_NE(junit.find("<failure"), std::string::npos);
  EXPECT_NE(junit.find(scene.string() + ":"), std::string::npos) << junit;
}

TEST_F(CliTest, BrokenFileExitsTwoWithTheDiagnosticOnStderr) {
  const fs::path scene = dir_ / "broken.fall";
  std::ofstream(scene) << "this is not a scenario\n";
  const Result r = Ukemi({"run", scene.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(scene.string() + ":1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(CliTest, MissingFileExitsTwo) {
  const Result r = Ukemi({"run", (dir_ / "nowhere.fall").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("nowhere.fall"), std::string::npos) << r.err;
}

TEST_F(CliTest, CheckGoodSceneExitsZeroAndBrokenTwo) {
  Result r = Ukemi({"check", Scene("drop_1m.fall")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ok: "), std::string::npos) << r.out;
  const fs::path scene = dir_ / "broken.fall";
  std::ofstream(scene) << "scenario \"x\"\nrobot\n";
  r = Ukemi({"check", Scene("drop_1m.fall"), scene.string()});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("broken.fall:"), std::string::npos) << r.err;
}

TEST_F(CliTest, CheckStrictMakesWarningsExitTwo) {
  // JVRC-1's thumbs: servo gains a PD sampled at 5 ms cannot hold (docs/cli.md "Warnings").
  Result r = Ukemi({"check", Scene("jvrc1_front_fall.fall")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("warning: joint 'L_UTHUMB': its servo gains"), std::string::npos) << r.err;
  r = Ukemi({"check", "--strict", Scene("jvrc1_front_fall.fall")});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("error: 2 warnings, and --strict makes warnings errors"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("ok: "), std::string::npos) << r.out;
  // A scene without warnings passes --strict.
  r = Ukemi({"check", "--strict", Scene("drop_1m.fall")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST_F(CliTest, ExternalControllerIsUnknownToTheToolWithAnExactDiagnostic) {
  const fs::path scene = dir_ / "mine.fall";
  std::ofstream(scene) << "scenario \"mine\"\nrobot \"hrp4like/hrp4like.urdf\"\n"
                          "controller external crouch\nsimulate 0.1 s\n";
  for (const char* command : {"check", "run"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, scene.string()};
    if (std::string(command) == "run") args.insert(args.end(), {"--out", (dir_ / "out").string()});
    const Result r = Ukemi(args);
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_EQ(r.err, scene.string() +
                         ":3:21: error: no external controller named 'crouch' is registered\n"
                         "  controller external crouch\n"
                         "                      ^~~~~~\n"
                         "  hint: this program registers no external controllers: 'controller "
                         "external' names a controller registered by a program that embeds ukemi "
                         "(docs/library.md)\n");
    EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
  }
}

TEST_F(CliTest, UnknownTaskOfAWeightOrAStiffnessExitsTwoAtTheClause) {
  struct Case {
    std::string clause, error, tasks;
  };
  const std::string tasks =
      "posture, torso_orientation, hand_position, hands_distance, knees_distance, com, "
      "arm_direction, raised_hand_position";
  for (const Case& c :
       {Case{"weight elbow 3", "no task named 'elbow'", tasks + ", lambda"},
        Case{"stiffness lambda 3", "no task named 'lambda' with a stiffness", tasks}}) {
    SCOPED_TRACE(c.clause);
    const std::string line = "controller stiff " + c.clause;
    const fs::path scene = DropSceneWith(line + "\n");
    const std::string text = ReadWholeFile(scene);
    const long number = std::count(text.begin(), text.end(), '\n');  // The last line's.
    const Result r = Ukemi({"run", scene.string(), "--out", (dir_ / "out").string()});
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    // At the clause's TASK, its line, a caret under TASK and its value, the accepted tasks.
    const size_t task = line.find(' ', line.find(c.clause)) + 1;
    EXPECT_EQ(r.err, scene.string() + ":" + std::to_string(number) + ":" +
                         std::to_string(task + 1) + ": error: " + c.error +
                         " in the fall controller\n  " + line + "\n  " + std::string(task, ' ') +
                         "^" + std::string(line.size() - task - 1, '~') +
                         "\n  hint: tasks: " + c.tasks + "\n");
    EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
  }
}

TEST_F(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(Ukemi({}).code, 2);
  EXPECT_EQ(Ukemi({"frobnicate"}).code, 2);
  EXPECT_EQ(Ukemi({"run"}).code, 2);
  EXPECT_EQ(Ukemi({"run", Scene("drop_1m.fall"), "--no-such-flag"}).code, 2);
  EXPECT_EQ(Ukemi({"run", Scene("drop_1m.fall"), "--set", "novalue"}).code, 2);
  EXPECT_EQ(Ukemi({"run", Scene("drop_1m.fall"), "--snapshot", "soon"}).code, 2);
  EXPECT_EQ(Ukemi({"compare", Scene("drop_1m.fall")}).code, 2);  // --strategies missing
  EXPECT_EQ(Ukemi({"--help"}).code, 0);
}

TEST_F(CliTest, SeveralScenesInParallelWorstExitCodeAndOneJunitFile) {
  const fs::path failing = DropSceneWith("expect imu peak < 0.01 g\n");
  const fs::path junit = dir_ / "all.xml";
  const Result r = Ukemi({"run", Scene("drop_1m.fall"), failing.string(), "--jobs", "2",
                          "--quiet", "--out", (dir_ / "out").string(), "--junit",
                          junit.string()});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  TiXmlDocument doc;
  ASSERT_TRUE(doc.LoadFile(junit.string().c_str())) << doc.ErrorDesc();
  int suites = 0;
  for (auto* s = doc.RootElement()->FirstChildElement("testsuite"); s; s = s->NextSiblingElement())
    ++suites;
  EXPECT_EQ(suites, 2);
  int summaries = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir_ / "out"))
    summaries += entry.path().filename() == "summary.json" ? 1 : 0;
  EXPECT_EQ(summaries, 2);
}

TEST_F(CliTest, CompareWritesOneFolderPerStrategyAndCompareJson) {
  const fs::path out = dir_ / "cmp";
  const Result r = Ukemi({"compare", Scene("drop_1m.fall"), "--strategies", "none,stiff",
                          "--jobs", "2", "--out", out.string()});
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out << r.err;
  EXPECT_TRUE(fs::exists(out / "none" / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "stiff" / "summary.json"));
  const nlohmann::json cmp = nlohmann::json::parse(ReadWholeFile(out / "compare.json"));
  ASSERT_EQ(cmp["runs"].size(), 2u);
  EXPECT_EQ(cmp["runs"][0]["strategy"], "none");
  EXPECT_EQ(cmp["runs"][1]["strategy"], "stiff");
  for (const char* row : {"IMU peak", "joint limit hits", "max torque ratio", "first impact",
                          "rest time", "passed"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
}

}  // namespace
