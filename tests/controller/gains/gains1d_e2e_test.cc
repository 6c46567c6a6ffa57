// `ukemi gains1d` end to end (docs/cli.md): the thesis's two cases (exit 0 with K and B, exit 1
// naming the constraint that cannot be met), invalid arguments (exit 2), the --plot PNG.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "tests/common/process_output.h"

namespace {

namespace fs = std::filesystem;
using ukemi::test::ProcessResult;
using ukemi::test::ReadWholeFile;
using ukemi::test::ShellQuote;

class Gains1dTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / "ukemi_gains1d_e2e" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  ProcessResult Ukemi(const std::vector<std::string>& args) const {
    std::string command = ShellQuote(UKEMI_EXE);
    for (const std::string& a : args) command += " " + ShellQuote(a);
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    command += " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    ProcessResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadWholeFile(out);
    r.err = ReadWholeFile(err);
    return r;
  }

  /// The value on the line `NAME = <value> UNIT`, NaN if there is no such line.
  static double Value(const std::string& out, const std::string& name, const std::string& unit) {
    const std::regex line("(^|\n)" + name + " = ([-+0-9.eE]+) " + unit + "(\n|$)");
    std::smatch m;
    if (!std::regex_search(out, m, line)) return std::nan("");
    return std::stod(m[2]);
  }

  fs::path dir_;
};

const std::vector<std::string> kThesis{"gains1d", "--mass", "1",      "--v0", "-5",
                                       "--zmin",  "-0.5",   "--fmax", "60"};

TEST_F(Gains1dTest, ThesisCasePrintsKAndBAndExitsZero) {
  const ProcessResult r = Ukemi(kThesis);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NEAR(Value(r.out, "K", "N/m"), 19.6258, 1e-3) << r.out;
  EXPECT_NEAR(Value(r.out, "B", "N\\*s/m"), 11.9494, 1e-3) << r.out;
  EXPECT_EQ(r.out.rfind("K = ", 0), 0u) << r.out;  // K first, on its own line
}

TEST_F(Gains1dTest, CloserJointLimitHasNoSolutionAndSaysWhichConstraint) {
  const ProcessResult r =
      Ukemi({"gains1d", "--mass", "1", "--v0", "-5", "--zmin", "-0.3", "--fmax", "60"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("no feasible (K, B)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joint limit z >= -0.3 m (Eq. 3.17) cannot be met"), std::string::npos)
      << r.out;
  EXPECT_TRUE(std::isnan(Value(r.out, "K", "N/m")));
}

TEST_F(Gains1dTest, TooHeavyAMassNamesTheForceLimit) {
  const ProcessResult r =
      Ukemi({"gains1d", "--mass", "10", "--v0", "-1", "--zmin", "-0.5", "--fmax", "60"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("force limit"), std::string::npos) << r.out;
}

TEST_F(Gains1dTest, BadArgumentsExitTwoWithAMessage) {
  const std::vector<std::vector<std::string>> bad{
      {"gains1d", "--mass", "1", "--v0", "-5", "--zmin", "-0.5"},                    // no --fmax
      {"gains1d", "--mass", "abc", "--v0", "-5", "--zmin", "-0.5", "--fmax", "60"},  // not a number
      {"gains1d", "--mass", "0", "--v0", "-5", "--zmin", "-0.5", "--fmax", "60"},    // m = 0
      {"gains1d", "--mass", "-2", "--v0", "-5", "--zmin", "-0.5", "--fmax", "60"},   // m < 0
      {"gains1d", "--mass", "1", "--v0", "-5", "--zmin", "-0.5", "--fmax", "-60"},   // f_max < 0
      {"gains1d", "--mass", "1", "--v0", "-5", "--zmin", "-0.5", "--fmax", "60", "--zmax", "-1"},
      {"gains1d", "--mass", "1", "--v0", "-5", "--zmin", "-0.5", "--fmax", "60", "extra"},
  };
  for (const auto& args : bad) {
    const ProcessResult r = Ukemi(args);
    EXPECT_EQ(r.code, 2) << args[2] << " " << r.out << r.err;
    EXPECT_FALSE(r.err.empty()) << args[2];
    EXPECT_EQ(r.out.find("K = "), std::string::npos);
  }
  EXPECT_NE(Ukemi(bad[2]).err.find("mass"), std::string::npos);
}

TEST_F(Gains1dTest, PlotWritesAPngOfTheKbPlane) {
  const fs::path png = dir_ / "figs" / "kb.png";
  std::vector<std::string> args = kThesis;
  args.insert(args.end(), {"--plot", png.string()});
  const ProcessResult r = Ukemi(args);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::string bytes = ReadWholeFile(png);
  ASSERT_GE(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(bytes.substr(16, 8), std::string("\0\0\x03\x20\0\0\x02\x58", 8));  // 800 x 600
  int files = 0;
  for (const auto& e : fs::directory_iterator(png.parent_path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // written atomically: no temporary left
  // An infeasible case still draws the plane, and still exits 1.
  const fs::path png2 = dir_ / "kb_03.png";
  EXPECT_EQ(Ukemi({"gains1d", "--mass", "1", "--v0", "-5", "--zmin", "-0.3", "--fmax", "60",
                   "--plot", png2.string()})
                .code,
            1);
  EXPECT_TRUE(fs::exists(png2));
}

TEST_F(Gains1dTest, UnwritablePlotIsARuntimeFailure) {
  std::vector<std::string> args = kThesis;
  args.insert(args.end(), {"--plot", "/proc/no/such/dir/kb.png"});
  const ProcessResult r = Ukemi(args);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("kb.png"), std::string::npos) << r.err;
}

}  // namespace
