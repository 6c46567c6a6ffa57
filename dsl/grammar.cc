#include "dsl/grammar.h"

#include <set>

#include "dsl/expectation_grammar.h"
#include "dsl/materials.h"

namespace ukemi {

namespace {

constexpr Dimensions kLength = Dim(Dimension::kLength);
constexpr Dimensions kDuration = Dim(Dimension::kDuration);
constexpr Dimensions kAngle = Dim(Dimension::kAngle);

ValueSpec Quantity(Dimensions dims, Range range, std::string_view what) {
  ValueSpec v;
  v.type = ValueType::kQuantity;
  v.dims = dims;
  v.range = range;
  v.what = what;
  return v;
}

ValueSpec Vector(int min, int max, Dimensions dims, Range range, std::string_view what) {
  ValueSpec v;
  v.type = ValueType::kVector;
  v.min_components = min;
  v.max_components = max;
  v.dims = dims;
  v.range = range;
  v.what = what;
  return v;
}

ValueSpec Of(ValueType type, std::string_view what, Range range = Range::kAny) {
  ValueSpec v;
  v.type = type;
  v.what = what;
  v.range = range;
  return v;
}

ValueSpec Choice(std::vector<std::string_view> choices, std::string_view what) {
  ValueSpec v = Of(ValueType::kChoice, what);
  v.choices = std::move(choices);
  return v;
}

ClauseSpec Clause(std::string_view words, std::string_view key, ValueSpec value,
                  std::string_view syntax) {
  return ClauseSpec{words, key, std::move(value), syntax, false, {}};
}

std::vector<std::string_view> PresetNames() {
  std::vector<std::string_view> names;
  for (const MaterialPreset& p : MaterialPresets()) names.push_back(p.name);
  return names;
}

/// Contact-material clauses shared by the robot, the ground and every surface.
void AddMaterialClauses(std::vector<ClauseSpec>& clauses) {
  clauses.push_back(
      Clause("material", "material", Choice(PresetNames(), "material"), "material wood"));
  clauses.push_back(Clause("friction", "friction",
                           Of(ValueType::kNumber, "friction", Range::kNonNegative),
                           "friction 0.8"));
  clauses.push_back(Clause("static friction", "static_friction",
                           Of(ValueType::kNumber, "static friction", Range::kNonNegative),
                           "static friction 0.9"));
  clauses.push_back(Clause("dynamic friction", "dynamic_friction",
                           Of(ValueType::kNumber, "dynamic friction", Range::kNonNegative),
                           "dynamic friction 0.7"));
  clauses.push_back(
      Clause("viscous friction", "viscous_friction",
             Quantity(Dim(Dimension::kDissipation), Range::kNonNegative, "viscous friction"),
             "viscous friction 0 s/m"));
  clauses.push_back(Clause("stiffness", "stiffness",
                           Quantity(Dim(Dimension::kPressure) | Dim(Dimension::kLinearStiffness),
                                    Range::kPositive, "stiffness"),
                           "stiffness 1e7 Pa | stiffness 3000 N/m"));
  clauses.push_back(
      Clause("dissipation", "dissipation",
             Quantity(Dim(Dimension::kDissipation), Range::kNonNegative, "dissipation"),
             "dissipation 1 s/m"));
}

ClauseSpec Positional(std::string_view key, ValueSpec value, std::string_view syntax) {
  return ClauseSpec{"", key, std::move(value), syntax, false, {}};
}

ClauseSpec Color() {
  return Clause("color", "color", Vector(3, 4, 0, Range::kNonNegative, "a color"),
                "color (r, g, b[, a])");
}

ClauseSpec Rotated() {
  ValueSpec v = Of(ValueType::kAngleOrRpy, "a rotation");
  v.dims = kAngle;
  return Clause("rotated", "rotated", v, "rotated (roll, pitch, yaw) deg | rotated YAW deg");
}

ClauseSpec Name(std::string_view what) {
  return Positional("name", Of(ValueType::kName, what), "NAME");
}

StatementSpec Statement(StatementKind kind, std::string_view keyword, bool singular,
                        std::string_view syntax) {
  StatementSpec s{kind, keyword, singular, false, false, {}, {}, {}, syntax};
  return s;
}

void SetPositional(StatementSpec& s, ClauseSpec positional, bool required) {
  s.has_positional = true;
  s.positional_required = required;
  s.positional = std::move(positional);
}

std::vector<StatementSpec> MakeGrammar() {
  std::vector<StatementSpec> g;

  StatementSpec scenario =
      Statement(StatementKind::kScenario, "scenario", true, "scenario \"NAME\"");
  SetPositional(scenario,
                Positional("name", Of(ValueType::kString, "the scenario name"), "\"NAME\""), true);
  g.push_back(scenario);

  StatementSpec include =
      Statement(StatementKind::kInclude, "include", false, "include \"FILE.fall\"");
  SetPositional(include,
                Positional("path", Of(ValueType::kString, "the included file"), "\"FILE\""), true);
  g.push_back(include);

  StatementSpec robot = Statement(
      StatementKind::kRobot, "robot", true,
      "robot [\"FILE.urdf\"] [posture NAME | posture \"FILE.txt\" | posture \"FILE.srdf\" STATE] "
      "[at (x, y[, z]) m] [rotated (r, p, y) deg] "
      "[velocity (vx, vy, vz) m/s] [angular velocity (wx, wy, wz) rad/s] [gain scale F] "
      "[effort scale F] [imu FRAME] [repair inertia] [armature from \"FILE.xml\"] [fall controller "
      "\"FILE\"] "
      "[material ...]");
  SetPositional(robot, Positional("urdf", Of(ValueType::kString, "the URDF file"), "\"FILE.urdf\""),
                false);
  robot.clauses = {
      Clause("posture", "posture", Of(ValueType::kPosture, "the posture"),
             "posture half_sitting | posture \"FILE.srdf\" half_sitting"),
      Clause("at", "at", Vector(2, 3, kLength, Range::kAny, "the base position"),
             "at (x, y[, z]) m"),
      Rotated(),
      Clause("velocity", "velocity",
             Vector(3, 3, Dim(Dimension::kVelocity), Range::kAny, "the base velocity"),
             "velocity (vx, vy, vz) m/s"),
      Clause(
          "angular velocity", "angular_velocity",
          Vector(3, 3, Dim(Dimension::kAngularVelocity), Range::kAny, "the base angular velocity"),
          "angular velocity (wx, wy, wz) rad/s"),
      Clause("gain scale", "gain_scale",
             Of(ValueType::kNumber, "the gain scale", Range::kNonNegative), "gain scale 0.5"),
      Clause("effort scale", "effort_scale",
             Of(ValueType::kNumber, "the effort scale", Range::kPositive), "effort scale 3"),
      Clause("imu", "imu", Of(ValueType::kName, "the IMU frame"), "imu FRAME"),
      Clause("repair", "repair", Choice({"inertia"}, "what to repair"), "repair inertia"),
      Clause("armature from", "armature_from", Of(ValueType::kString, "the MJCF file"),
             "armature from \"FILE.xml\""),
      Clause("fall controller", "fall_controller",
             Of(ValueType::kString, "the fall-controller robot file"),
             "fall controller \"fall_controller.txt\""),
  };
  AddMaterialClauses(robot.clauses);
  g.push_back(robot);

  StatementSpec joint = Statement(StatementKind::kJoint, "joint", false,
                                  "joint NAME [= 30 deg] [velocity 1 rad/s] [gains K 400 B 20] "
                                  "[armature 0.1 kg*m^2]");
  SetPositional(joint, Name("the joint name"), true);
  joint.clauses = {
      Clause("=", "angle", Quantity(kAngle | kLength, Range::kAny, "the joint position"),
             "= 30 deg"),
      Clause("velocity", "velocity",
             Quantity(Dim(Dimension::kAngularVelocity) | Dim(Dimension::kVelocity), Range::kAny,
                      "the joint velocity"),
             "velocity 1 rad/s"),
      Clause("gains", "gains", Of(ValueType::kGains, "the joint gains", Range::kNonNegative),
             "gains K 400 B 20"),
      Clause("armature", "armature",
             Quantity(Dim(Dimension::kInertia) | Dim(Dimension::kMass), Range::kNonNegative,
                      "the joint armature"),
             "armature 0.1 kg*m^2"),
  };
  g.push_back(joint);

  StatementSpec drop = Statement(StatementKind::kDrop, "drop", true, "drop from 1 m");
  drop.clauses = {Clause("from", "height",
                         Quantity(kLength, Range::kNonNegative, "the drop height"), "from 1 m")};
  drop.required = {"height"};
  g.push_back(drop);

  StatementSpec ground = Statement(StatementKind::kGround, "ground", true,
                                   "ground [none] [height 0 m] [material ...]");
  ground.clauses = {
      Clause("none", "none", Of(ValueType::kFlag, "none"), "none"),
      Clause("height", "height", Quantity(kLength, Range::kAny, "the ground height"), "height 0 m"),
  };
  AddMaterialClauses(ground.clauses);
  ground.clauses.push_back(Color());
  g.push_back(ground);

  auto surface = [&](StatementKind kind, std::string_view keyword, std::string_view syntax) {
    StatementSpec s = Statement(kind, keyword, false, syntax);
    SetPositional(s, Name("the surface name"), true);
    return s;
  };

  StatementSpec box = surface(StatementKind::kBox, "box",
                              "box NAME size (sx, sy, sz) m at (x, y[, z]) m "
                              "[rotated (r, p, y) deg] [color (r, g, b)] [material ...]");
  box.clauses = {
      Clause("size", "size", Vector(3, 3, kLength, Range::kPositive, "a box size"),
             "size (sx, sy, sz) m"),
      Clause("at", "at", Vector(2, 3, kLength, Range::kAny, "the box position"),
             "at (x, y[, z]) m"),
      Rotated(),
      Color(),
  };
  AddMaterialClauses(box.clauses);
  box.required = {"size", "at"};
  g.push_back(box);

  StatementSpec table = surface(StatementKind::kTable, "table",
                                "table NAME size (sx, sy) m height H m at (x, y) m "
                                "[rotated YAW deg] [color (r, g, b)] [material ...]");
  table.clauses = {
      Clause("size", "size", Vector(2, 2, kLength, Range::kPositive, "a table size"),
             "size (sx, sy) m"),
      Clause("height", "height", Quantity(kLength, Range::kPositive, "a table height"),
             "height 0.72 m"),
      Clause("at", "at", Vector(2, 2, kLength, Range::kAny, "the table position"), "at (x, y) m"),
      Rotated(),
      Color(),
  };
  AddMaterialClauses(table.clauses);
  table.required = {"size", "height", "at"};
  g.push_back(table);

  StatementSpec plane = surface(StatementKind::kPlane, "plane",
                                "plane NAME point (x, y, z) m normal (nx, ny, nz) "
                                "[color (r, g, b)] [material ...]");
  plane.clauses = {
      Clause("point", "point", Vector(3, 3, kLength, Range::kAny, "the plane point"),
             "point (x, y, z) m"),
      Clause("normal", "normal", Vector(3, 3, 0, Range::kNonZero, "a normal"),
             "normal (nx, ny, nz)"),
      Color(),
  };
  AddMaterialClauses(plane.clauses);
  plane.required = {"point", "normal"};
  g.push_back(plane);

  StatementSpec wall = surface(StatementKind::kWall, "wall",
                               "wall NAME at (x, y[, z]) m normal (nx, ny, nz) [tilt 10 deg] "
                               "[size (width, height, thickness) m] [material ...]");
  wall.clauses = {
      Clause("at", "at", Vector(2, 3, kLength, Range::kAny, "the wall position"),
             "at (x, y[, z]) m"),
      Clause("normal", "normal", Vector(3, 3, 0, Range::kNonZero, "a normal"),
             "normal (nx, ny, nz)"),
      Clause("tilt", "tilt", Quantity(kAngle, Range::kAny, "the wall tilt"), "tilt 10 deg"),
      Clause("size", "size", Vector(3, 3, kLength, Range::kPositive, "a wall size"),
             "size (width, height, thickness) m"),
      Color(),
  };
  AddMaterialClauses(wall.clauses);
  wall.required = {"at", "normal"};
  g.push_back(wall);

  StatementSpec mattress = surface(StatementKind::kMattress, "mattress",
                                   "mattress NAME size (sx, sy, sz) m at (x, y[, z]) m "
                                   "[rotated (r, p, y) deg] [stiffness 3000 N/m] [material ...]");
  mattress.clauses = {
      Clause("size", "size", Vector(3, 3, kLength, Range::kPositive, "a mattress size"),
             "size (sx, sy, sz) m"),
      Clause("at", "at", Vector(2, 3, kLength, Range::kAny, "the mattress position"),
             "at (x, y[, z]) m"),
      Rotated(),
      Color(),
  };
  AddMaterialClauses(mattress.clauses);
  mattress.required = {"size", "at"};
  g.push_back(mattress);

  StatementSpec push = Statement(StatementKind::kPush, "push", false,
                                 "push BODY [at (x, y, z) m] force (fx, fy, fz) N "
                                 "[in body|world] at T s for D s");
  SetPositional(push, Positional("body", Of(ValueType::kName, "the pushed body"), "BODY"), true);
  push.clauses = {
      Clause("at", "point", Vector(3, 3, kLength, Range::kAny, "the push point"), "at (x, y, z) m"),
      Clause("force", "force", Vector(3, 3, Dim(Dimension::kForce), Range::kAny, "the push force"),
             "force (fx, fy, fz) N"),
      Clause("in", "frame", Choice({"world", "body"}, "force frame"), "in body|world"),
      Clause("at", "start", Quantity(kDuration, Range::kNonNegative, "the push start"), "at T s"),
      Clause("for", "duration", Quantity(kDuration, Range::kPositive, "the push duration"),
             "for D s"),
  };
  push.required = {"force", "start", "duration"};
  g.push_back(push);

  StatementSpec impulse = Statement(StatementKind::kImpulse, "impulse", false,
                                    "impulse BODY [at (x, y, z) m] velocity (vx, vy, vz) m/s "
                                    "at T s");
  SetPositional(impulse, Positional("body", Of(ValueType::kName, "the body"), "BODY"), true);
  impulse.clauses = {
      Clause("at", "point", Vector(3, 3, kLength, Range::kAny, "the impulse point"),
             "at (x, y, z) m"),
      Clause("velocity", "velocity",
             Vector(3, 3, Dim(Dimension::kVelocity), Range::kAny, "the velocity change"),
             "velocity (vx, vy, vz) m/s"),
      Clause("at", "time", Quantity(kDuration, Range::kNonNegative, "the impulse time"), "at T s"),
  };
  impulse.required = {"velocity", "time"};
  g.push_back(impulse);

  StatementSpec controller =
      Statement(StatementKind::kController, "controller", true,
                "controller STRATEGY|external NAME [period 5 ms] "
                "[detect tilt > 15 deg | com > 0.05 m | capture > 0.02 m | freefall [< 0.3 g]] "
                "[landing on|off] [weight TASK W] [stiffness TASK K] [qp goldfarb_idnani|alglib] "
                "[mpc horizon 15 step 15 ms] [mpc replan 1] [mpc threads 4] [anticipation on|off]");
  SetPositional(controller,
                Positional("strategy", Of(ValueType::kName, "the strategy"), "STRATEGY"), false);
  ClauseSpec weight =
      Clause("weight", "weight", Of(ValueType::kWeight, "a task weight", Range::kNonNegative),
             "weight TASK 10");
  weight.repeatable = true;
  ClauseSpec stiffness =
      Clause("stiffness", "stiffness", Of(ValueType::kWeight, "a task stiffness", Range::kPositive),
             "stiffness TASK 80");
  stiffness.repeatable = true;
  ValueSpec horizon = Of(ValueType::kInteger, "the MPC horizon", Range::kPositive);
  controller.clauses = {
      Clause("external", "external", Of(ValueType::kName, "the external controller's name"),
             "external NAME"),
      Clause("period", "period", Quantity(kDuration, Range::kPositive, "the control period"),
             "period 5 ms"),
      Clause("detect", "detect",
             Of(ValueType::kDetect, "the detection threshold", Range::kPositive),
             "detect tilt > 15 deg"),
      Clause("landing", "landing", Of(ValueType::kSwitch, "landing"), "landing on|off"),
      weight,
      stiffness,
      // The backends of controller/qp (qp::QpBackends(); tests/controller/fall checks the lists
      // agree).
      Clause("qp", "qp", Choice({"goldfarb_idnani", "alglib"}, "QP backend"), "qp goldfarb_idnani"),
      Clause("mpc horizon", "mpc_horizon", horizon, "mpc horizon 15"),
      Clause("mpc step", "mpc_step", Quantity(kDuration, Range::kPositive, "the MPC step"),
             "mpc step 15 ms"),
      Clause("step", "mpc_step", Quantity(kDuration, Range::kPositive, "the MPC step"),
             "step 15 ms"),
      Clause("mpc replan", "mpc_replan",
             Of(ValueType::kInteger, "the ticks between two previews", Range::kPositive),
             "mpc replan 1"),
      Clause("mpc threads", "mpc_threads",
             Of(ValueType::kInteger, "the preview's threads", Range::kPositive), "mpc threads 4"),
      Clause("anticipation", "anticipation", Of(ValueType::kSwitch, "anticipation"),
             "anticipation on|off"),
      Clause("limits horizon", "limit_horizon",
             Quantity(kDuration, Range::kNonNegative, "the joint-limit horizon"),
             "limits horizon 50 ms"),
      Clause("limits brake", "limit_brake", Of(ValueType::kSwitch, "braking before a limit"),
             "limits brake on|off"),
      Clause("limits stiff", "limit_stiff", Of(ValueType::kSwitch, "stiff near a limit"),
             "limits stiff on|off"),
      Clause("contacts relax", "contacts_relax",
             Of(ValueType::kSwitch, "relaxing the no-sliding rows of an infeasible QP"),
             "contacts relax on|off"),
      Clause("gains monotone", "gains_monotone",
             Of(ValueType::kSwitch, "stiffness that never drops after an impact"),
             "gains monotone on|off"),
      Clause("gains servo", "gains_servo",
             Of(ValueType::kSwitch, "gain bounds a sampled servo keeps stable"),
             "gains servo on|off"),
      Clause("pull up", "pull_up",
             Quantity(kLength, Range::kNonNegative, "the hands' pull-up height"), "pull up 0.2 m"),
      Clause("gain rate", "gain_rate",
             Of(ValueType::kNumber, "the gain-rate weight", Range::kNonNegative), "gain rate 1e-3"),
  };
  g.push_back(controller);

  StatementSpec simulate = Statement(
      StatementKind::kSimulate, "simulate", true,
      "simulate 3 s [accuracy 1e-3] [integrator "
      "semi_explicit_euler2|rk_merson|rk3|verlet|semi_explicit_euler] "
      "[max step 1 ms] [record every 1 ms] [friction transition 0.05 m/s] [gravity 9.81 m/s^2]");
  SetPositional(simulate,
                Positional("duration",
                           Quantity(kDuration, Range::kPositive, "the simulation duration"), "3 s"),
                false);
  simulate.clauses = {
      Clause("accuracy", "accuracy", Of(ValueType::kNumber, "the accuracy", Range::kPositive),
             "accuracy 1e-3"),
      Clause("integrator", "integrator",
             Choice({"semi_explicit_euler2", "rk_merson", "rk3", "verlet", "semi_explicit_euler"},
                    "integrator"),
             "integrator rk_merson"),
      Clause("max step", "max_step", Quantity(kDuration, Range::kPositive, "the maximum step"),
             "max step 1 ms"),
      Clause("record every", "record_every",
             Quantity(kDuration, Range::kPositive, "the record period"), "record every 1 ms"),
      Clause(
          "friction transition", "friction_transition",
          Quantity(Dim(Dimension::kVelocity), Range::kPositive, "the friction transition velocity"),
          "friction transition 0.05 m/s"),
      Clause("gravity", "gravity",
             Quantity(Dim(Dimension::kAcceleration), Range::kNonNegative, "gravity"),
             "gravity 9.81 m/s^2"),
  };
  g.push_back(simulate);

  StatementSpec camera =
      Statement(StatementKind::kCamera, "camera", true,
                "camera follow [distance 3 m] [azimuth 30 deg] [elevation 15 deg] | "
                "camera at (x, y, z) m looking at (x, y, z) m; [fov 45 deg]");
  camera.clauses = {
      Clause("follow", "follow", Of(ValueType::kFlag, "follow"), "follow"),
      Clause("distance", "distance", Quantity(kLength, Range::kPositive, "the camera distance"),
             "distance 3 m"),
      Clause("azimuth", "azimuth", Quantity(kAngle, Range::kAny, "the azimuth"), "azimuth 30 deg"),
      Clause("elevation", "elevation", Quantity(kAngle, Range::kAny, "the elevation"),
             "elevation 15 deg"),
      Clause("fov", "fov", Quantity(kAngle, Range::kPositive, "the field of view"), "fov 45 deg"),
      Clause("at", "at", Vector(3, 3, kLength, Range::kAny, "the camera position"),
             "at (x, y, z) m"),
      Clause("looking at", "looking_at", Vector(3, 3, kLength, Range::kAny, "the camera target"),
             "looking at (x, y, z) m"),
  };
  g.push_back(camera);

  StatementSpec video = Statement(StatementKind::kVideo, "video", true,
                                  "video 1280x720 [at 30 fps] [forces on|off] [overlay on|off]");
  SetPositional(video,
                Positional("size", Of(ValueType::kResolution, "the video size", Range::kPositive),
                           "1280x720"),
                false);
  video.clauses = {
      Clause("at", "fps", Quantity(Dim(Dimension::kFrequency), Range::kPositive, "the frame rate"),
             "at 30 fps"),
      Clause("forces", "forces", Of(ValueType::kSwitch, "contact force arrows"), "forces on|off"),
      Clause("overlay", "overlay", Of(ValueType::kSwitch, "the text overlay"), "overlay on|off"),
  };
  g.push_back(video);

  StatementSpec snapshot =
      Statement(StatementKind::kSnapshot, "snapshot", false, "snapshot at 0.8 s");
  snapshot.clauses = {Clause(
      "at", "time", Quantity(kDuration, Range::kNonNegative, "the snapshot time"), "at 0.8 s")};
  snapshot.required = {"time"};
  g.push_back(snapshot);

  g.push_back(Statement(StatementKind::kExpect, "expect", false, "expect EXPECTATION"));
  g.push_back(Statement(StatementKind::kVary, "vary", false,
                        "vary KEY from A to B step S | vary KEY in {v1, v2, ...} | "
                        "vary KEY uniform A .. B samples N seed S"));
  return g;
}

}  // namespace

std::vector<std::string_view> SplitWords(std::string_view words) {
  std::vector<std::string_view> out;
  while (!words.empty()) {
    const size_t sp = words.find(' ');
    out.push_back(words.substr(0, sp));
    if (sp == std::string_view::npos) break;
    words.remove_prefix(sp + 1);
  }
  return out;
}

const std::vector<StatementSpec>& Grammar() {
  static const std::vector<StatementSpec> kGrammar = [] {
    std::vector<StatementSpec> g = MakeGrammar();
    for (StatementSpec& s : g)
      for (ClauseSpec& c : s.clauses) c.word_list = SplitWords(c.words);
    return g;
  }();
  return kGrammar;
}

const StatementSpec* FindStatement(std::string_view keyword) {
  for (const StatementSpec& s : Grammar())
    if (s.keyword == keyword) return &s;
  return nullptr;
}

const StatementSpec& SpecOf(StatementKind kind) {
  for (const StatementSpec& s : Grammar())
    if (s.kind == kind) return s;
  return Grammar().front();
}

const ClauseSpec* FindClause(const StatementSpec& spec, std::string_view key) {
  if (spec.has_positional && spec.positional.key == key) return &spec.positional;
  for (const ClauseSpec& c : spec.clauses)
    if (c.key == key) return &c;
  return nullptr;
}

bool IsKeyword(std::string_view word) {
  static const std::set<std::string_view, std::less<>> kKeywords = [] {
    std::set<std::string_view, std::less<>> k;
    for (const StatementSpec& s : Grammar()) {
      k.insert(s.keyword);
      for (const ClauseSpec& c : s.clauses) k.insert(c.word_list.begin(), c.word_list.end());
    }
    return k;
  }();
  return kKeywords.count(word) > 0 || IsExpectationWord(word);
}

}  // namespace ukemi
