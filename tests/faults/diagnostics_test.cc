// Faults (issue "Outputs that never lie"): diagnostics stay readable. A NUL, an ESC or a byte
// that is not UTF-8 in a scenario, an included file or a URDF is echoed escaped with the caret
// under it, and every later diagnostic still comes; the numeric flags of every command say
// what they accept; the URDF errors urdfdom reports without a position get one. Runs the built
// binary on crafted files and checks stderr exactly and the exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/faults/fault_fixture.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;
using test::ProcessResult;
using test::ReadWholeFile;

const std::string kScene = UKEMI_TEST_SOURCE_DIR "/scenes/drop_1m.fall";
const std::string kHelp = "Run with --help for more information.\n";

class DiagnosticsTest : public test::FaultFolderTest {
 protected:
  /// `ukemi ARGS` must fail with exit 2 and exactly `err` on stderr.
  void ExpectInvalid(const std::vector<std::string>& args, const std::string& err) const {
    const ProcessResult r = Ukemi(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err, err);
  }
};

// --- Bytes in the user's files ---------------------------------------------------------------

TEST_F(DiagnosticsTest, NulDoesNotCutOffTheCaretOrTheLaterErrors) {
  Write("nul_then_errors.fall",
        "scenario \"nul then errors\"\n"
        "ground frict\0ion 0.8\n"s
        "simulate 3 q\n"
        "mattress mat size (1, 1, 0.1) m at (0, 0, 0) s\n");
  ExpectInvalid({"check", "nul_then_errors.fall"},
                "nul_then_errors.fall:2:13: error: unexpected byte 0x00\n"
                "  ground frict\\x00ion 0.8\n"
                "              ^~~~\n"
                "nul_then_errors.fall:3:12: error: expected a duration (ms, s), got 'q'\n"
                "  simulate 3 q\n"
                "             ^\n"
                "nul_then_errors.fall:4:46: error: expected a length (mm, cm, m), got 's'\n"
                "  mattress mat size (1, 1, 0.1) m at (0, 0, 0) s\n"
                "                                               ^\n"
                "  hint: 's' is a duration\n");
}

TEST_F(DiagnosticsTest, NulInAStringIsEscapedInTheMessageToo) {
  Write("nul_path.fall", "scenario \"x\"\nrobot \"a\0b.urdf\"\nsimulate 3 q\n"s);
  const ProcessResult r = Ukemi({"check", "nul_path.fall"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nul_path.fall:2:7: error: cannot find robot file 'a\\x00b.urdf'\n"
                       "  robot \"a\\x00b.urdf\"\n"
                       "        ^~~~~~~~~~~~~\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("nul_path.fall:3:12: error: expected a duration (ms, s), got 'q'\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\0'), std::string::npos);
}

TEST_F(DiagnosticsTest, EscapeSequencesAreNotSentToTheTerminal) {
  Write("esc.fall",
        "scenario \"esc\"\n"
        "ground friction 0.8 \x1b[2J\n"
        "simulate 3 q  # \x1b[31mred\n");
  ExpectInvalid({"check", "esc.fall"},
                "esc.fall:2:21: error: unexpected byte 0x1B\n"
                "  ground friction 0.8 \\x1b[2J\n"
                "                      ^~~~\n"
                "esc.fall:3:12: error: expected a duration (ms, s), got 'q'\n"
                "  simulate 3 q  # \\x1b[31mred\n"
                "             ^\n");
}

TEST_F(DiagnosticsTest, IncludedFileWithABadByte) {
  Write("main.fall", "scenario \"inc\"\ninclude \"part.fall\"\nsimulate 3 s\n");
  Write("part.fall", "# part\nground friction \xff 0.8\nground frction 0.8\n");
  ExpectInvalid({"check", "main.fall"},
                "part.fall:2:17: error: unexpected byte 0xFF\n"
                "  ground friction \\xff 0.8\n"
                "                  ^~~~\n"
                "part.fall:3:8: error: unknown property 'frction' for 'ground'\n"
                "  ground frction 0.8\n"
                "         ^~~~~~~\n"
                "  hint: did you mean 'friction'?\n");
}

TEST_F(DiagnosticsTest, ControlByteInAUrdfLine) {
  Write("robot.fall", "scenario \"u\"\nrobot \"ctl.urdf\"\nsimulate 1 s\n");
  Write("ctl.urdf",
        "<?xml version=\"1.0\"?>\n"
        "<robot name=\"ctl\">\n"
        "  <link name=\"base\"/>\n"
        "  <joint name=\"j\x1b[1m\" type=\"hinge\"><parent link=\"base\"/><child "
        "link=\"base\"/></joint>\n"
        "</robot>\n");
  ExpectInvalid({"check", "robot.fall"},
                "ctl.urdf:4:28: error: unknown joint type 'hinge' for joint 'j\\x1b[1m'\n"
                "    <joint name=\"j\\x1b[1m\" type=\"hinge\"><parent link=\"base\"/><child "
                "link=\"base\"/></joint>\n"
                "                                ^~~~~~~\n"
                "  hint: expected revolute, continuous, prismatic or fixed\n");
}

// --- URDF errors with a position -------------------------------------------------------------

const char* kUrdfHead =
    "<?xml version=\"1.0\"?>\n"
    "<robot name=\"bad\">\n"
    "  <link name=\"base\"><inertial><mass value=\"1\"/>"
    "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n"
    "  <link name=\"thigh\"><inertial><mass value=\"1\"/>"
    "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n";

TEST_F(DiagnosticsTest, RevoluteJointWithoutLimit) {
  Write("robot.fall", "scenario \"u\"\nrobot \"nolimit.urdf\"\nsimulate 1 s\n");
  Write("nolimit.urdf", std::string(kUrdfHead) +
                            "  <joint name=\"hip\" type=\"revolute\">\n"
                            "    <parent link=\"base\"/>\n"
                            "    <child link=\"thigh\"/>\n"
                            "    <axis xyz=\"0 1 0\"/>\n"
                            "  </joint>\n"
                            "</robot>\n");
  ExpectInvalid({"check", "robot.fall"},
                "nolimit.urdf:5:3: error: revolute joint 'hip' has no <limit>\n"
                "    <joint name=\"hip\" type=\"revolute\">\n"
                "    ^~~~~~\n"
                "  hint: expected <limit lower=\"-1.57\" upper=\"1.57\" effort=\"50\" "
                "velocity=\"5\"/> (rad, N*m, rad/s) inside <joint>\n");
}

TEST_F(DiagnosticsTest, JointWhoseChildLinkDoesNotExist) {
  Write("robot.fall", "scenario \"u\"\nrobot \"nochild.urdf\"\nsimulate 1 s\n");
  Write("nochild.urdf", std::string(kUrdfHead) +
                            "  <joint name=\"hip\" type=\"fixed\">\n"
                            "    <parent link=\"base\"/>\n"
                            "    <child link=\"thigh_link\"/>\n"
                            "  </joint>\n"
                            "</robot>\n");
  ExpectInvalid({"check", "robot.fall"},
                "nochild.urdf:7:17: error: joint 'hip': child link 'thigh_link' does not exist\n"
                "      <child link=\"thigh_link\"/>\n"
                "                  ^~~~~~~~~~~~\n"
                "  hint: expected one of the file's links: base, thigh\n");
}

// --- Numeric flags ---------------------------------------------------------------------------

TEST_F(DiagnosticsTest, JobsMustBeAtLeastOneInEveryCommand) {
  const std::vector<std::vector<std::string>> commands = {
      {"run", kScene},
      {"check", kScene},
      {"compare", kScene, "--strategies", "stiff,zero"},
      {"sweep", kScene}};
  for (std::vector<std::string> args : commands) {
    SCOPED_TRACE(args[0]);
    args.insert(args.end(), {"--jobs", "0"});
    ExpectInvalid(args, "ukemi: error: --jobs must be >= 1, got 0\n" + kHelp);
    args.back() = "-3";
    ExpectInvalid(args, "ukemi: error: --jobs must be >= 1, got -3\n" + kHelp);
    args.back() = "two";
    ExpectInvalid(args, "ukemi: error: --jobs must be a whole number >= 1, got 'two'\n" + kHelp);
    args.back() = "1.5";
    ExpectInvalid(args, "ukemi: error: --jobs must be a whole number >= 1, got '1.5'\n" + kHelp);
    args.back() = "99999999999";
    ExpectInvalid(args, "ukemi: error: --jobs must be <= 2147483647, got 99999999999\n" + kHelp);
  }
  // The short form names the flag the same way.
  ExpectInvalid({"check", kScene, "-j", "0"}, "ukemi: error: --jobs must be >= 1, got 0\n" + kHelp);
}

TEST_F(DiagnosticsTest, MaxRunsMustBeAtLeastOneInEveryCommand) {
  for (const std::string command : {"run", "check", "compare", "sweep"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, kScene, "--max-runs", "0"};
    if (command == "compare") args.insert(args.end(), {"--strategies", "stiff,zero"});
    ExpectInvalid(args, "ukemi: error: --max-runs must be >= 1, got 0\n" + kHelp);
  }
  ExpectInvalid({"sweep", kScene, "--max-runs", "lots"},
                "ukemi: error: --max-runs must be a whole number >= 1, got 'lots'\n" + kHelp);
  ExpectInvalid({"sweep", kScene, "--max-runs", "99999999999999999999"},
                "ukemi: error: --max-runs must be <= 18446744073709551615, got "
                "99999999999999999999\n" +
                    kHelp);
}

TEST_F(DiagnosticsTest, Gains1dNumbers) {
  const std::vector<std::string> good = {"gains1d", "--mass", "1",      "--v0", "-5",
                                         "--zmin",  "-0.5",   "--fmax", "60"};
  const auto with = [&](const std::string& flag, const std::string& value) {
    std::vector<std::string> args = good;
    bool replaced = false;
    for (size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == flag) args[i + 1] = value, replaced = true;
    if (!replaced) args.insert(args.end(), {flag, value});
    return args;
  };
  ExpectInvalid(with("--mass", "0"), "ukemi: error: --mass must be > 0, got 0\n" + kHelp);
  ExpectInvalid(with("--mass", "-1"), "ukemi: error: --mass must be > 0, got -1\n" + kHelp);
  ExpectInvalid(with("--mass", "one"),
                "ukemi: error: --mass must be a number, got 'one'\n" + kHelp);
  ExpectInvalid(with("--mass", "inf"),
                "ukemi: error: --mass must be a finite number, got 'inf'\n" + kHelp);
  ExpectInvalid(with("--fmax", "0"), "ukemi: error: --fmax must be > 0, got 0\n" + kHelp);
  ExpectInvalid(with("--v0", "nan"),
                "ukemi: error: --v0 must be a finite number, got 'nan'\n" + kHelp);
  ExpectInvalid(with("--zmin", "low"),
                "ukemi: error: --zmin must be a number, got 'low'\n" + kHelp);
  ExpectInvalid(with("--zmax", "1e999"),
                "ukemi: error: --zmax must be a finite number, got '1e999'\n" + kHelp);
}

}  // namespace
}  // namespace ukemi
