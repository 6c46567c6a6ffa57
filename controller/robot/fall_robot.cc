#include "controller/robot/fall_robot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/common/error.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

struct Token {
  std::string text;
  int column = 1;
};

std::vector<Token> Split(const std::string& line) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '#') break;
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != '#')
      ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

class Reader {
 public:
  Reader(std::string file, const RobotModel& model) : file_(std::move(file)), model_(model) {}

  [[noreturn]] void Fail(const Token& at, const std::string& message,
                         const std::string& hint = {}) const {
    SourceLocation where{file_, line_no_, at.column,
                         std::max<int>(1, static_cast<int>(at.text.size()))};
    throw InputError(where, message, hint, line_);
  }
  [[noreturn]] void FailEnd(const std::string& message) const {
    SourceLocation where{file_, line_no_, static_cast<int>(line_.size()) + 1, 1};
    throw InputError(where, message, {}, line_);
  }

  void SetLine(int no, std::string text) {
    line_no_ = no;
    line_ = std::move(text);
  }

  double Number(const std::vector<Token>& t, size_t i) const {
    if (i >= t.size()) FailEnd("expected a number");
    try {
      size_t used = 0;
      const double x = std::stod(t[i].text, &used);
      if (used != t[i].text.size()) throw std::invalid_argument("");
      return x;
    } catch (const std::exception&) {
      Fail(t[i], "expected a number, got '" + t[i].text + "'");
    }
  }
  Eigen::Vector3d Vector(const std::vector<Token>& t, size_t i) const {
    return {Number(t, i), Number(t, i + 1), Number(t, i + 2)};
  }
  const std::string& Frame(const std::vector<Token>& t, size_t i) const {
    if (i >= t.size()) FailEnd("expected a frame name");
    if (!model_.HasFrame(t[i].text))
      Fail(t[i], "the robot has no frame '" + t[i].text + "'",
           "a body, merged link or named frame of the URDF");
    return t[i].text;
  }
  const std::string& Joint(const std::vector<Token>& t, size_t i) const {
    if (i >= t.size()) FailEnd("expected a joint name");
    const auto& names = model_.joint_names();
    if (std::find(names.begin(), names.end(), t[i].text) == names.end())
      Fail(t[i], "the robot has no movable joint '" + t[i].text + "'");
    return t[i].text;
  }
  int Side(const std::vector<Token>& t, size_t i) const {
    if (i >= t.size()) FailEnd("expected 'left' or 'right'");
    if (t[i].text == "left") return 0;
    if (t[i].text == "right") return 1;
    Fail(t[i], "expected 'left' or 'right', got '" + t[i].text + "'");
  }
  void End(const std::vector<Token>& t, size_t n) const {
    if (t.size() > n) Fail(t[n], "unexpected '" + t[n].text + "' at the end of the line");
  }

 private:
  std::string file_;
  const RobotModel& model_;
  int line_no_ = 0;
  std::string line_;
};

const std::vector<std::string> kLimbs = {"left_hand",  "right_hand", "left_knee",
                                         "right_knee", "left_foot",  "right_foot"};

}  // namespace

std::vector<wbc::CollisionPair> FallRobot::CollisionPairs() const {
  std::vector<wbc::CollisionPair> out;
  for (const auto& [a, b] : avoid) out.push_back({capsules.at(a), capsules.at(b)});
  return out;
}

FallRobot ReadFallRobot(const std::string& path, const RobotModel& model) {
  std::ifstream in(path);
  if (!in)
    throw InputError(SourceLocation{path, 0, 0, 1}, "cannot read the fall-controller robot file");
  FallRobot r;
  r.file = path;
  Reader rd(path, model);
  std::string line;
  int no = 0;
  std::vector<std::pair<Token, std::pair<std::string, std::string>>> pairs;
  while (std::getline(in, line)) {
    ++no;
    rd.SetLine(no, line);
    const std::vector<Token> t = Split(line);
    if (t.empty()) continue;
    const std::string& key = t[0].text;
    if (key == "torso") {
      r.torso = rd.Frame(t, 1);
      rd.End(t, 2);
    } else if (key == "torso_forward" || key == "torso_up") {
      const Eigen::Vector3d v = rd.Vector(t, 1);
      if (v.norm() < 1e-9) rd.Fail(t[1], "expected a non-zero vector");
      (key == "torso_up" ? r.torso_up : r.torso_forward) = v.normalized();
      rd.End(t, 4);
    } else if (key == "shoulder") {
      r.shoulder[rd.Side(t, 1)] = rd.Frame(t, 2);
      rd.End(t, 3);
    } else if (key == "limb") {
      if (t.size() < 2) rd.FailEnd("expected a limb name");
      if (std::find(kLimbs.begin(), kLimbs.end(), t[1].text) == kLimbs.end())
        rd.Fail(t[1], "unknown limb '" + t[1].text + "'",
                "limbs: left_hand right_hand left_knee right_knee left_foot right_foot");
      Limb l;
      l.name = t[1].text;
      l.frame = rd.Frame(t, 2);
      l.point = rd.Vector(t, 3);
      size_t i = 6;
      if (i < t.size()) {
        if (t[i].text != "chain")
          rd.Fail(t[i], "expected 'chain' and the frames of the limb's joints");
        for (++i; i < t.size() && t[i].text != "comply"; ++i) l.chain.push_back(rd.Frame(t, i));
        if (i < t.size()) {
          if (i + 1 >= t.size()) rd.FailEnd("expected the joints that comply when this limb lands");
          for (++i; i < t.size(); ++i) l.comply.push_back(rd.Joint(t, i));
        }
      }
      r.limbs[l.name] = l;
    } else if (key == "arm") {
      const int side = rd.Side(t, 1);
      if (t.size() < 3) rd.FailEnd("expected the arm's joints, shoulder first");
      for (size_t i = 2; i < t.size(); ++i) r.arm_joints[side].push_back(rd.Joint(t, i));
    } else if (key == "fall_posture") {
      const std::string joint = rd.Joint(t, 1);
      r.fall_posture[joint] = rd.Number(t, 2);
      rd.End(t, 3);
    } else if (key == "elbow") {
      const int side = rd.Side(t, 1);
      r.elbow[side] = rd.Joint(t, 2);
      // Clauses, in any order: ground_flexion F, flexes + | -, straight Q.
      for (size_t i = 3; i < t.size(); i += 2) {
        const std::string& clause = t[i].text;
        if (clause != "ground_flexion" && clause != "flexes" && clause != "straight")
          rd.Fail(t[i],
                  "expected 'ground_flexion F', 'flexes +' or 'flexes -', 'straight Q', or "
                  "the end of the line");
        if (i + 1 >= t.size())
          rd.FailEnd(clause == "ground_flexion" ? "expected the elbow's flexion on the ground [rad]"
                     : clause == "flexes"       ? "expected + or -: the sign of q that flexes"
                                          : "expected the joint's q where the arm is straight "
                                            "[rad]");
        if (clause == "ground_flexion") {
          const double f = rd.Number(t, i + 1);
          if (!(f > 0 && f <= M_PI / 2))
            rd.Fail(t[i + 1], "expected a flexion in (0, pi/2] rad (pi/2 is Yoshikawa's optimum)");
          r.ground_elbow_flexion[side] = f;
        } else if (clause == "flexes") {
          if (t[i + 1].text != "+" && t[i + 1].text != "-")
            rd.Fail(t[i + 1], "expected + or -: the sign of q that flexes the elbow");
          r.elbow_flexes[side] = t[i + 1].text == "+" ? 1 : -1;
        } else {
          r.elbow_straight[side] = rd.Number(t, i + 1);
        }
      }
    } else if (key == "buttock") {
      r.buttock_frame = rd.Frame(t, 1);
      r.buttock_point = rd.Vector(t, 2);
      rd.End(t, 5);
    } else if (key == "capsule") {
      if (t.size() < 2) rd.FailEnd("expected a capsule name");
      wbc::Capsule c;
      c.frame = rd.Frame(t, 2);
      c.a = rd.Vector(t, 3);
      c.b = rd.Vector(t, 6);
      c.radius = rd.Number(t, 9);
      if (c.radius <= 0) rd.Fail(t[9], "expected a positive radius [m]");
      rd.End(t, 10);
      r.capsules[t[1].text] = c;
    } else if (key == "avoid") {
      if (t.size() != 3) rd.FailEnd("expected two capsule names");
      for (size_t i = 1; i < 3; ++i)
        if (!r.capsules.count(t[i].text))
          rd.Fail(t[i], "no capsule '" + t[i].text + "' defined above");
      r.avoid.emplace_back(t[1].text, t[2].text);
    } else {
      rd.Fail(
          t[0], "unknown key '" + key + "'",
          "keys: torso torso_forward torso_up shoulder limb arm fall_posture elbow buttock capsule "
          "avoid");
    }
  }
  rd.SetLine(0, "");
  auto missing = [&](const std::string& what) {
    throw InputError(SourceLocation{path, 0, 0, 1},
                     "the fall-controller robot file does not give " + what);
  };
  if (r.torso.empty()) missing("the torso frame ('torso FRAME')");
  for (int s = 0; s < 2; ++s) {
    if (r.shoulder[s].empty()) missing(std::string("the ") + (s ? "right" : "left") + " shoulder");
    if (r.arm_joints[s].empty())
      missing(std::string("the ") + (s ? "right" : "left") + " arm joints");
  }
  for (const auto& l : kLimbs)
    if (!r.limbs.count(l)) missing("the limb '" + l + "'");
  return r;
}

std::string FindFallRobotFile(const std::string& urdf_path,
                              const std::vector<std::string>& robot_dirs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path urdf(urdf_path);
  std::vector<fs::path> candidates = {urdf.parent_path() / kFallRobotFile,
                                      urdf.parent_path().parent_path() / kFallRobotFile};
  for (const auto& dir : robot_dirs) {
    candidates.push_back(fs::path(dir) / urdf.stem() / kFallRobotFile);
  }
  for (const auto& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.string();
  return "";
}

int JointIndex(const RobotModel& model, const std::string& joint) {
  const std::vector<std::string>& names = model.joint_names();
  const auto it = std::find(names.begin(), names.end(), joint);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace ukemi::fall
