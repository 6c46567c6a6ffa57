#include "dsl/builder.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "dsl/box_overlap.h"
#include "dsl/expectation_grammar.h"
#include "dsl/materials.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

namespace {

Eigen::Vector3d Vec3(const VectorValue& v, double z = 0) {
  Eigen::Vector3d out(0, 0, z);
  for (size_t i = 0; i < v.si.size() && i < 3; ++i) out[static_cast<Eigen::Index>(i)] = v.si[i];
  return out;
}

double Si(const Statement& s, std::string_view key, double fallback) {
  const Quantity* q = s.Get<Quantity>(key);
  return q ? q->si : fallback;
}

Eigen::Matrix3d Rotation(const Statement& s) {
  const Property* p = s.Find("rotated");
  if (!p) return Eigen::Matrix3d::Identity();
  if (const Quantity* yaw = std::get_if<Quantity>(&p->value.data))
    return RotationFromRpy(0, 0, yaw->si);
  const Eigen::Vector3d rpy = Vec3(std::get<VectorValue>(p->value.data));
  return RotationFromRpy(rpy.x(), rpy.y(), rpy.z());
}

std::string Number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

bool IsSurface(StatementKind k) {
  return k == StatementKind::kBox || k == StatementKind::kTable || k == StatementKind::kPlane ||
         k == StatementKind::kWall || k == StatementKind::kMattress;
}

}  // namespace

RobotNameRef ScenarioBuilder::Ref(RobotNameRef::Kind kind, const std::string& name,
                                  const SourceLocation& where) const {
  return RobotNameRef{kind, name, where, reporter_.sources().Line(where.file, where.line)};
}

Scenario ScenarioBuilder::Build(const std::string& file) {
  scenario_.file = file;
  scenario_.name = std::filesystem::path(file).stem().string();
  ground_.name = "ground";
  ground_.kind = SurfaceKind::kGround;
  ground_.where = SourceLocation{ast_.main_file, 0, 0, 1};
  const Statement* last_ground_material = nullptr;
  const Statement* last_robot_material = nullptr;
  // The ground first: boxes written `at (x, y) m` stand on its final height.
  for (const Statement& s : ast_.statements) {
    if (s.kind != StatementKind::kGround) continue;
    ApplyGround(s);
    if (ApplyMaterial(s, ground_.material, &ground_.rgba)) last_ground_material = &s;
  }
  if (last_ground_material) CheckFriction(ground_.material, last_ground_material->where);
  if (has_ground_) {
    scenario_.world.surfaces.push_back(ground_);
    surface_keywords_.push_back("ground");
  }
  for (const Statement& s : ast_.statements) {
    switch (s.kind) {
      case StatementKind::kScenario:
        if (const std::string* n = s.Get<std::string>("name")) scenario_.name = *n;
        break;
      case StatementKind::kRobot:
        ApplyRobot(s);
        if (ApplyMaterial(s, scenario_.world.robot.material, nullptr)) last_robot_material = &s;
        break;
      case StatementKind::kJoint:
        ApplyJoint(s);
        break;
      case StatementKind::kDrop:
        if (const Quantity* h = s.Get<Quantity>("height"))
          scenario_.world.robot.ground_clearance = h->si;
        break;
      case StatementKind::kPush:
        AddPush(s);
        break;
      case StatementKind::kImpulse:
        AddImpulse(s);
        break;
      case StatementKind::kController:
        ApplyController(s);
        break;
      case StatementKind::kSimulate:
        ApplySimulate(s);
        break;
      case StatementKind::kCamera:
        ApplyCamera(s);
        break;
      case StatementKind::kVideo:
        ApplyVideo(s);
        break;
      case StatementKind::kSnapshot:
        if (const Quantity* t = s.Get<Quantity>("time"))
          scenario_.video.snapshot_times_s.push_back(t->si);
        break;
      case StatementKind::kExpect:
        AddExpectation(s);
        break;
      default:
        if (IsSurface(s.kind)) AddSurface(s);
        break;
    }
  }
  if (last_robot_material)
    CheckFriction(scenario_.world.robot.material, last_robot_material->where);
  scenario_.world.name = scenario_.name;
  scenario_.world.sim.control_period_s = scenario_.controller.period_s;
  // `expect ... for S`: keep only the expectations that apply to the strategy that runs.
  std::erase_if(scenario_.expectations, [&](const ExpectationSpec& e) {
    return !e.strategies.empty() && std::find(e.strategies.begin(), e.strategies.end(),
                                              scenario_.controller.strategy) == e.strategies.end();
  });
  CheckOverlaps();
  return std::move(scenario_);
}

bool ScenarioBuilder::ApplyMaterial(const Statement& s, Material& m, Eigen::Vector4d* rgba) {
  bool any = false;
  if (const std::string* name = s.Get<std::string>("material")) {
    if (const MaterialPreset* preset = FindMaterialPreset(*name)) {
      m = preset->material;
      if (rgba) *rgba = preset->rgba;
      any = true;
    }
  }
  for (const Property& p : s.props) {
    const double* x = std::get_if<double>(&p.value.data);
    const Quantity* q = std::get_if<Quantity>(&p.value.data);
    if (p.key == "friction" && x) {
      m.static_friction = m.dynamic_friction = *x;
    } else if (p.key == "static_friction" && x) {
      m.static_friction = *x;
    } else if (p.key == "dynamic_friction" && x) {
      m.dynamic_friction = *x;
    } else if (p.key == "viscous_friction" && q) {
      m.viscous_friction = q->si;
    } else if (p.key == "dissipation" && q) {
      m.dissipation_s_per_m = q->si;
    } else if (p.key == "stiffness" && q) {
      m.stiffness_pa =
          q->dim == Dimension::kLinearStiffness ? HertzStiffnessFromLinear(q->si) : q->si;
    } else {
      continue;
    }
    any = true;
  }
  return any;
}

void ScenarioBuilder::CheckFriction(const Material& m, const SourceLocation& where) {
  if (m.dynamic_friction <= m.static_friction) return;
  reporter_.Error(where,
                  "dynamic friction (" + Number(m.dynamic_friction) +
                      ") is above static friction (" + Number(m.static_friction) + ")",
                  "dynamic friction must not exceed static friction");
}

void ScenarioBuilder::ApplyRobot(const Statement& s) {
  RobotSpec& r = scenario_.world.robot;
  for (const Property& p : s.props) {
    const ValueData& d = p.value.data;
    if (p.key == "urdf") {
      r.urdf_path = std::get<std::string>(d);
      r.where = p.value.where;
    } else if (p.key == "posture") {
      const PostureValue& v = std::get<PostureValue>(d);
      scenario_.posture = Ref(RobotNameRef::Kind::kPosture, v.name.name, v.name.where);
      scenario_.posture_srdf = v.srdf;
      scenario_.posture_srdf_where = v.srdf_where;
      scenario_.posture_file = v.file;
    } else if (p.key == "repair") {
      r.repair_inertia = true;
    } else if (p.key == "fall_controller") {
      r.fall_controller_file = std::get<std::string>(d);
    } else if (p.key == "armature_from") {
      r.armature_file = std::get<std::string>(d);
      r.armature_file_where = p.value.where;
    } else if (p.key == "at") {
      const VectorValue& v = std::get<VectorValue>(d);
      r.base_position.x() = v.si[0];
      r.base_position.y() = v.si[1];
      if (v.si.size() == 3) {
        r.base_position.z() = v.si[2];
        r.ground_clearance.reset();
      }
    } else if (p.key == "rotated") {
      if (const Quantity* yaw = std::get_if<Quantity>(&d))
        r.base_rpy = Eigen::Vector3d(0, 0, yaw->si);
      else
        r.base_rpy = Vec3(std::get<VectorValue>(d));
    } else if (p.key == "velocity") {
      r.base_linear_velocity = Vec3(std::get<VectorValue>(d));
    } else if (p.key == "angular_velocity") {
      r.base_angular_velocity = Vec3(std::get<VectorValue>(d));
    } else if (p.key == "gain_scale") {
      r.gain_scale = std::get<double>(d);
    } else if (p.key == "effort_scale") {
      r.effort_scale = std::get<double>(d);
    } else if (p.key == "imu") {
      r.imu_frame = std::get<std::string>(d);
      scenario_.robot_names.push_back(Ref(RobotNameRef::Kind::kFrame, r.imu_frame, p.value.where));
    }
  }
}

void ScenarioBuilder::ApplyJoint(const Statement& s) {
  const Property* name_prop = s.Find("name");
  if (!name_prop) return;
  const std::string& name = std::get<std::string>(name_prop->value.data);
  RobotSpec& r = scenario_.world.robot;
  RobotNameRef::Kind kind = RobotNameRef::Kind::kJoint;
  if (const Property* angle = s.Find("angle")) {
    if (const Quantity* q = std::get_if<Quantity>(&angle->value.data)) {
      scenario_.joint_overrides[name] = q->si;
      r.posture[name] = q->si;
      kind = q->dim == Dimension::kLength ? RobotNameRef::Kind::kPrismaticJoint
                                          : RobotNameRef::Kind::kRevoluteJoint;
      scenario_.joint_override_refs[name] = Ref(kind, name, angle->value.where);
    }
  }
  if (const Quantity* v = s.Get<Quantity>("velocity")) {
    r.joint_velocity[name] = v->si;
    if (kind == RobotNameRef::Kind::kJoint)
      kind = v->dim == Dimension::kVelocity ? RobotNameRef::Kind::kPrismaticJoint
                                            : RobotNameRef::Kind::kRevoluteJoint;
  }
  if (const GainsValue* g = s.Get<GainsValue>("gains")) r.gains[name] = Gains{g->K, g->B};
  if (const Quantity* a = s.Get<Quantity>("armature")) {
    r.armature[name] = a->si;
    if (kind == RobotNameRef::Kind::kJoint)
      kind = a->dim == Dimension::kMass ? RobotNameRef::Kind::kPrismaticJoint
                                        : RobotNameRef::Kind::kRevoluteJoint;
  }
  scenario_.robot_names.push_back(Ref(kind, name, name_prop->value.where));
}

void ScenarioBuilder::ApplyGround(const Statement& s) {
  if (s.Find("none")) has_ground_ = false;
  ground_.height = Si(s, "height", ground_.height);
  ground_.where = s.where;
  if (const VectorValue* c = s.Get<VectorValue>("color"))
    for (size_t i = 0; i < c->si.size(); ++i) ground_.rgba[static_cast<Eigen::Index>(i)] = c->si[i];
}

void ScenarioBuilder::AddSurface(const Statement& s) {
  SurfaceSpec out;
  const Property* name = s.Find("name");
  if (!name) return;
  out.name = std::get<std::string>(name->value.data);
  out.where = name->value.where;
  out.kind = SurfaceKind::kBox;
  if (s.kind == StatementKind::kMattress) {
    const MaterialPreset* m = FindMaterialPreset("mattress");
    out.material = m->material;
    out.rgba = m->rgba;
  }
  ApplyMaterial(s, out.material, &out.rgba);
  if (const VectorValue* c = s.Get<VectorValue>("color"))
    for (size_t i = 0; i < c->si.size(); ++i) out.rgba[static_cast<Eigen::Index>(i)] = c->si[i];
  CheckFriction(out.material, s.where);
  const double floor = ground_.height;
  const VectorValue* at = s.Get<VectorValue>("at");
  const VectorValue* size = s.Get<VectorValue>("size");
  out.R_WS = Rotation(s);
  switch (s.kind) {
    case StatementKind::kBox:
    case StatementKind::kMattress:
      if (!at || !size) return;
      out.size = Vec3(*size);
      out.position = Vec3(*at, floor + out.size.z() / 2);
      break;
    case StatementKind::kTable: {
      const double h = Si(s, "height", 0);
      if (!at || !size) return;
      out.size = Eigen::Vector3d(size->si[0], size->si[1], h);
      out.position = Vec3(*at, floor + h / 2);
      break;
    }
    case StatementKind::kPlane: {
      const VectorValue* point = s.Get<VectorValue>("point");
      const VectorValue* normal = s.Get<VectorValue>("normal");
      if (!point || !normal || Vec3(*normal).norm() == 0) return;
      out.kind = SurfaceKind::kPlane;
      out.position = Vec3(*point);
      out.normal = Vec3(*normal).normalized();
      break;
    }
    case StatementKind::kWall:
      if (!at) return;
      out.position = Vec3(*at, floor);
      AddWall(s, out);
      return;
    default:
      return;
  }
  scenario_.world.surfaces.push_back(out);
  surface_keywords_.push_back(SpecOf(s.kind).keyword);
}

void ScenarioBuilder::AddWall(const Statement& s, SurfaceSpec& out) {
  // `at` is a point of the wall's front face (the middle of its bottom edge when it has a
  // size); a positive tilt turns the normal upward, leaning the top away from the front side.
  const Property* normal_prop = s.Find("normal");
  if (!normal_prop) return;
  const Eigen::Vector3d n = Vec3(std::get<VectorValue>(normal_prop->value.data));
  if (n.norm() == 0) return;
  const Eigen::Vector3d n0 = n.normalized();
  const Eigen::Vector3d side = n0.cross(Eigen::Vector3d::UnitZ());
  if (side.norm() < 1e-9) {
    reporter_.Error(normal_prop->value.where,
                    "a wall's normal must not be vertical, got '" +
                        reporter_.sources().Text(normal_prop->value.where) + "'",
                    "use 'plane' or 'box' for a floor or a ceiling");
    return;
  }
  const Eigen::Vector3d axis = side.normalized();
  const double tilt = Si(s, "tilt", 0);
  const Eigen::Vector3d normal = Eigen::AngleAxisd(tilt, axis) * n0;
  const Eigen::Vector3d up = axis.cross(normal);
  out.normal = normal;
  if (const VectorValue* size = s.Get<VectorValue>("size")) {
    const double width = size->si[0], height = size->si[1], thickness = size->si[2];
    out.kind = SurfaceKind::kBox;
    out.size = Eigen::Vector3d(thickness, width, height);
    out.R_WS.col(0) = normal;
    out.R_WS.col(1) = up.cross(normal);
    out.R_WS.col(2) = up;
    out.position = out.position + height / 2 * up - thickness / 2 * normal;
  } else {
    out.kind = SurfaceKind::kPlane;
  }
  scenario_.world.surfaces.push_back(out);
  surface_keywords_.push_back("wall");
}

void ScenarioBuilder::AddPush(const Statement& s) {
  PushSpec p;
  p.where = s.where;
  if (const Property* body = s.Find("body")) {
    p.body = std::get<std::string>(body->value.data);
    scenario_.robot_names.push_back(
        Ref(RobotNameRef::Kind::kBodyOrFrame, p.body, body->value.where));
  }
  if (const VectorValue* v = s.Get<VectorValue>("point")) p.point = Vec3(*v);
  if (const VectorValue* v = s.Get<VectorValue>("force")) p.force = Vec3(*v);
  if (const std::string* frame = s.Get<std::string>("frame")) p.force_in_world = *frame != "body";
  p.start_s = Si(s, "start", 0);
  p.duration_s = Si(s, "duration", 0);
  scenario_.world.pushes.push_back(p);
}

void ScenarioBuilder::AddImpulse(const Statement& s) {
  ImpulseSpec i;
  i.where = s.where;
  if (const Property* body = s.Find("body")) {
    i.body = std::get<std::string>(body->value.data);
    scenario_.robot_names.push_back(
        Ref(RobotNameRef::Kind::kBodyOrFrame, i.body, body->value.where));
  }
  if (const VectorValue* v = s.Get<VectorValue>("point")) i.point = Vec3(*v);
  if (const VectorValue* v = s.Get<VectorValue>("velocity")) i.delta_v = Vec3(*v);
  i.time_s = Si(s, "time", 0);
  scenario_.world.impulses.push_back(i);
}

void ScenarioBuilder::ApplyController(const Statement& s) {
  ControllerSpec& c = scenario_.controller;
  if (const Property* p = s.Find("strategy")) {
    c.strategy = std::get<std::string>(p->value.data);
    c.where = p->value.where;
    c.external.clear();
  } else if (const Property* e = s.Find("external")) {
    c.strategy = "external";
    c.where = e->value.where;
    c.external = std::get<std::string>(e->value.data);
    c.external_where = e->value.where;
    c.external_source_line = reporter_.sources().Line(e->value.where.file, e->value.where.line);
  } else if (c.where.line == 0 && c.where.file.empty()) {
    c.where = s.where;
  }
  c.period_s = Si(s, "period", c.period_s);
  if (const DetectValue* d = s.Get<DetectValue>("detect")) {
    c.detect_rule = d->rule;
    c.detect_threshold = d->threshold.si;
  }
  if (const bool* on = s.Get<bool>("landing")) c.landing_search = *on;
  if (const std::string* qp = s.Get<std::string>("qp")) c.qp_backend = *qp;
  if (const bool* on = s.Get<bool>("anticipation")) c.impact_anticipation = *on;
  for (const Property& p : s.props)
    if (const WeightValue* w = std::get_if<WeightValue>(&p.value.data)) {
      const bool stiffness = p.key == "stiffness";
      (stiffness ? c.task_stiffness : c.task_weights)[w->task] = w->weight;
      (stiffness ? c.stiffness_clauses : c.weight_clauses)[w->task] = {
          p.value.where, reporter_.sources().Line(p.value.where.file, p.value.where.line)};
    }
  if (const double* n = s.Get<double>("mpc_horizon")) c.mpc_horizon = static_cast<int>(*n);
  c.mpc_step_s = Si(s, "mpc_step", c.mpc_step_s);
  if (const double* n = s.Get<double>("mpc_replan")) c.mpc_replan_ticks = static_cast<int>(*n);
  if (const double* n = s.Get<double>("mpc_threads")) c.mpc_threads = static_cast<int>(*n);
  c.limit_horizon_s = Si(s, "limit_horizon", c.limit_horizon_s);
  if (const double* w = s.Get<double>("gain_rate")) c.gain_rate_weight = *w;
  if (const bool* on = s.Get<bool>("limit_stiff")) c.limit_stiff = *on;
  if (const bool* on = s.Get<bool>("limit_brake")) c.limit_brake = *on;
  if (const bool* on = s.Get<bool>("contacts_relax")) c.contacts_relax = *on;
  if (const bool* on = s.Get<bool>("gains_monotone")) c.gains_monotone = *on;
  if (const bool* on = s.Get<bool>("gains_servo")) c.gains_servo = *on;
  c.pull_up_m = Si(s, "pull_up", c.pull_up_m);
}

void ScenarioBuilder::ApplySimulate(const Statement& s) {
  SimulationSettings& sim = scenario_.world.sim;
  sim.duration_s = Si(s, "duration", sim.duration_s);
  if (const double* a = s.Get<double>("accuracy")) sim.accuracy = *a;
  if (const std::string* name = s.Get<std::string>("integrator")) {
    if (*name == "rk_merson") sim.integrator = IntegratorKind::kRungeKuttaMerson;
    if (*name == "semi_explicit_euler2") sim.integrator = IntegratorKind::kSemiExplicitEuler2;
    if (*name == "rk3") sim.integrator = IntegratorKind::kRungeKutta3;
    if (*name == "verlet") sim.integrator = IntegratorKind::kVerlet;
    if (*name == "semi_explicit_euler") sim.integrator = IntegratorKind::kSemiExplicitEuler;
  }
  sim.max_step_s = Si(s, "max_step", sim.max_step_s);
  sim.record_period_s = Si(s, "record_every", sim.record_period_s);
  sim.friction_transition_velocity = Si(s, "friction_transition", sim.friction_transition_velocity);
  sim.gravity = Si(s, "gravity", sim.gravity);
}

void ScenarioBuilder::ApplyCamera(const Statement& s) {
  CameraSpec& c = scenario_.video.camera;
  if (s.Find("follow")) c.mode = CameraSpec::Mode::kFollow;
  c.distance_m = Si(s, "distance", c.distance_m);
  c.azimuth_rad = Si(s, "azimuth", c.azimuth_rad);
  c.elevation_rad = Si(s, "elevation", c.elevation_rad);
  c.fov_y_rad = Si(s, "fov", c.fov_y_rad);
  if (const VectorValue* at = s.Get<VectorValue>("at")) {
    c.mode = CameraSpec::Mode::kFixed;
    c.position = Vec3(*at);
  }
  if (const VectorValue* target = s.Get<VectorValue>("looking_at")) {
    c.mode = CameraSpec::Mode::kFixed;
    c.target = Vec3(*target);
  }
}

void ScenarioBuilder::ApplyVideo(const Statement& s) {
  VideoSpec& v = scenario_.video;
  if (const Resolution* r = s.Get<Resolution>("size")) {
    v.width = r->width;
    v.height = r->height;
  }
  v.fps = Si(s, "fps", v.fps);
  if (const bool* on = s.Get<bool>("forces")) v.contact_force_arrows = *on;
  if (const bool* on = s.Get<bool>("overlay")) v.overlay = *on;
}

void ScenarioBuilder::AddExpectation(const Statement& s) {
  const ExpectNode& e = *s.expect;
  ExpectationSpec out;
  out.kind = e.kind;
  out.text = e.text;
  out.where = e.where;
  for (const ExpectationForm& f : ExpectationForms())
    if (f.kind == e.kind) out.unit = std::string(SiUnit(f.unit));
  if (e.limit) out.limit = std::get<Quantity>(e.limit->data).si;
  if (e.limit2) out.limit2 = std::get<Quantity>(e.limit2->data).si;
  for (const NameValue& b : e.bodies) {
    out.bodies.push_back(b.name);
    scenario_.robot_names.push_back(Ref(RobotNameRef::Kind::kContactBody, b.name, b.where));
  }
  for (const NameValue& n : e.strategies) out.strategies.push_back(n.name);
  scenario_.expectations.push_back(std::move(out));
}

void ScenarioBuilder::CheckOverlaps() {
  const std::vector<SurfaceSpec>& all = scenario_.world.surfaces;
  for (size_t j = 0; j < all.size(); ++j) {
    if (all[j].kind != SurfaceKind::kBox) continue;
    for (size_t i = 0; i < j; ++i) {
      if (all[i].kind != SurfaceKind::kBox) continue;
      const double depth = BoxOverlapDepth(all[i], all[j]);
      if (depth <= 1e-3) continue;
      reporter_.Warning(all[j].where,
                        std::string(surface_keywords_[j]) + " '" + all[j].name + "' overlaps " +
                            std::string(surface_keywords_[i]) + " '" + all[i].name + "' by " +
                            Number(depth) + " m",
                        "surfaces welded to the world do not push each other apart; check "
                        "'at' and 'size'");
    }
  }
}

}  // namespace ukemi
