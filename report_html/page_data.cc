#include "report_html/page_data.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "engine/robot/mesh_loader.h"
#include "report/summary_json.h"

namespace ukemi {
namespace {

using json = nlohmann::ordered_json;

/// `v` rounded to 4 significant digits (shapes, colours, limits; keeps the JSON short).
double Short(double v) {
  if (!std::isfinite(v) || v == 0) return 0;
  const double scale = std::pow(10.0, 3 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}

json Optional(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

long Quantize(double v, double quantum) { return std::lround(v / quantum); }

/// [x, y, z, w] of R, w ≥ 0.
Eigen::Vector4d Quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;
  return q.coeffs();
}

json Vec(const Eigen::Vector3d& v) {
  return json::array({Short(v.x()), Short(v.y()), Short(v.z())});
}
json Quat(const Eigen::Matrix3d& R) {
  const Eigen::Vector4d q = Quaternion(R);
  return json::array({Short(q.x()), Short(q.y()), Short(q.z()), Short(q.w())});
}
json Rgba(const Eigen::Vector4d& c) {
  return json::array({Short(c[0]), Short(c[1]), Short(c[2]), Short(c[3])});
}

/// `y` quantized (page.js decodes it): {"e": E, "d": [...]} where value i is an integer × 10^E and
/// d[i] its difference to the last finite value before it (0 before the first); null for a
/// non-finite value, which leaves the running integer as it was. E = floor(log10(max |y|)) - 3:
/// the largest magnitude keeps 4 significant digits, every value the same absolute quantum
/// (10^E), and a smooth series' differences are short integers. Every sample stays (spikes too).
json Quantized(const std::vector<double>& y, std::optional<int> exponent = std::nullopt) {
  double peak = 0;
  for (double v : y)
    if (std::isfinite(v)) peak = std::max(peak, std::abs(v));
  const int e = exponent   ? *exponent
                : peak > 0 ? static_cast<int>(std::floor(std::log10(peak))) - 3
                           : 0;
  const double scale = std::pow(10.0, std::abs(e));
  json d = json::array();
  long last = 0;
  for (double v : y) {
    if (!std::isfinite(v)) {
      d.push_back(nullptr);
      continue;
    }
    const long q = std::lround(e < 0 ? v * scale : v / scale);
    d.push_back(q - last);
    last = q;
  }
  return json{{"e", e}, {"d", std::move(d)}};
}

json Series(const std::string& name, const std::vector<double>& y) {
  json s = Quantized(y);
  s["name"] = name;
  return s;
}

/// One joint's column of a flattened [sample * nj + j] series.
std::vector<double> JointColumn(const Recording& rec, const std::vector<double>& series, size_t j) {
  std::vector<double> y;
  const size_t nj = rec.nj();
  for (size_t s = 0; s < rec.num_samples() && s * nj + j < series.size(); ++s)
    y.push_back(series[s * nj + j]);
  return y;
}

/// The joints the plots show: the roles' (JointRoles::plotted), else the 8 that moved most.
std::vector<size_t> PlottedJoints(const Recording& rec, const JointRoles& roles) {
  std::vector<size_t> joints;
  const size_t nj = rec.nj();
  if (roles.known()) {
    for (size_t j = 0; j < nj; ++j)
      if (std::find(roles.plotted.begin(), roles.plotted.end(), rec.joint_names[j]) !=
          roles.plotted.end())
        joints.push_back(j);
    return joints;
  }
  std::vector<double> excursion(nj, 0);
  for (size_t j = 0; j < nj; ++j) {
    const std::vector<double> q = JointColumn(rec, rec.q, j);
    if (!q.empty())
      excursion[j] = *std::max_element(q.begin(), q.end()) - *std::min_element(q.begin(), q.end());
    joints.push_back(j);
  }
  std::stable_sort(joints.begin(), joints.end(),
                   [&](size_t a, size_t b) { return excursion[a] > excursion[b]; });
  if (joints.size() > 8) joints.resize(8);
  std::sort(joints.begin(), joints.end());
  return joints;
}

/// The plots being built: {"id", "title", "unit", "series": [indices into `series`],
/// "limits": [{"name", "y"}]}, and the series they draw ({"name", "e", "d"}: Quantized, one value
/// per sample).
struct PlotSet {
  json series = json::array(), plots = json::array();
  size_t Add(const std::string& name, const std::vector<double>& y) {
    series.push_back(Series(name, y));
    return series.size() - 1;
  }
};

/// Each plotted joint's angle against its limits and torque against ±τ_max; then K and B of the
/// plotted joints whose gains changed during the run (the complying joints).
void AddJointPlots(const PageRun& run, PlotSet& set) {
  const Recording& rec = run.recording;
  json k_ids = json::array(), b_ids = json::array();
  for (size_t j : PlottedJoints(rec, run.roles)) {
    const std::string& name = rec.joint_names[j];
    const int body = run.robot.FindJoint(name);
    const JointDescription* d =
        body >= 0 ? &run.robot.bodies[static_cast<size_t>(body)].joint : nullptr;
    const bool prismatic = d != nullptr && d->type == JointType::kPrismatic;
    json q{{"id", "q_" + name},
           {"title", name + " position"},
           {"unit", prismatic ? "m" : "rad"},
           {"series", {set.Add(name + " q", JointColumn(rec, rec.q, j))}},
           {"limits", json::array()}};
    if (d != nullptr && d->has_limits)
      q["limits"] = {{{"name", "lower"}, {"y", Short(d->lower)}},
                     {{"name", "upper"}, {"y", Short(d->upper)}}};
    set.plots.push_back(q);
    json tau{{"id", "tau_" + name},
             {"title", name + " torque"},
             {"unit", prismatic ? "N" : "N*m"},
             {"series", {set.Add(name + " tau", JointColumn(rec, rec.tau, j))}},
             {"limits", json::array()}};
    const double effort = j < rec.joint_effort.size() ? rec.joint_effort[j] : 0;
    if (effort > 0)
      tau["limits"] = {{{"name", "-max"}, {"y", Short(-effort)}},
                       {{"name", "+max"}, {"y", Short(effort)}}};
    set.plots.push_back(tau);
    const std::vector<double> K = JointColumn(rec, rec.K, j), B = JointColumn(rec, rec.B, j);
    auto changes = [](const std::vector<double>& v) {
      return std::any_of(v.begin(), v.end(), [&](double x) { return x != v.front(); });
    };
    if (!K.empty() && (changes(K) || changes(B))) {
      k_ids.push_back(set.Add(name + " K", K));
      b_ids.push_back(set.Add(name + " B", B));
    }
  }
  if (k_ids.empty()) return;
  set.plots.push_back({{"id", "K"},
                       {"title", "Stiffness K of the complying joints"},
                       {"unit", "N*m/rad"},
                       {"series", k_ids}});
  set.plots.push_back({{"id", "B"},
                       {"title", "Damping B of the complying joints"},
                       {"unit", "N*m*s/rad"},
                       {"series", b_ids}});
}

/// The plots: IMU, CoM speed and height, then the joints' (AddJointPlots).
void AddPlots(const PageRun& run, json& data) {
  const Recording& rec = run.recording;
  PlotSet set;
  auto vector_series = [&](const std::vector<Eigen::Vector3d>& v, int axis) {
    std::vector<double> y;
    for (const Eigen::Vector3d& x : v) y.push_back(axis < 0 ? x.norm() : x[axis]);
    return y;
  };
  const char* axes[] = {"x", "y", "z"};
  json ids = json::array({set.Add("|f|", vector_series(rec.imu_specific_force, -1))});
  for (int a = 0; a < 3; ++a)
    ids.push_back(set.Add(std::string("f_") + axes[a], vector_series(rec.imu_specific_force, a)));
  set.plots.push_back(
      {{"id", "imu"}, {"title", "IMU specific force"}, {"unit", "m/s^2"}, {"series", ids}});
  ids = json::array();
  for (int a = 0; a < 3; ++a)
    ids.push_back(set.Add(std::string("w_") + axes[a], vector_series(rec.imu_angular_velocity, a)));
  set.plots.push_back(
      {{"id", "gyro"}, {"title", "IMU angular velocity"}, {"unit", "rad/s"}, {"series", ids}});
  set.plots.push_back({{"id", "com_speed"},
                       {"title", "CoM speed"},
                       {"unit", "m/s"},
                       {"series", {set.Add("|v_com|", vector_series(rec.com_velocity, -1))}}});
  set.plots.push_back({{"id", "com_height"},
                       {"title", "CoM height"},
                       {"unit", "m"},
                       {"series", {set.Add("z_com", vector_series(rec.com, 2))}}});
  AddJointPlots(run, set);
  data["series"] = std::move(set.series);
  data["plots"] = std::move(set.plots);
}

/// A visual as {"k": "box"|"sphere"|"cylinder"|"mesh", "s" (size, radius, [radius, length] or
/// scale), "p", "q" (X_BG), "c" (rgba), "m" (mesh index)}.
json VisualJson(const Visual& vis, std::map<std::string, size_t>& mesh_ids, json& meshes) {
  json v{{"p", Vec(vis.X_BG.p)}, {"q", Quat(vis.X_BG.R)}, {"c", Rgba(vis.rgba)}};
  const Shape& s = vis.shape;
  switch (s.kind) {
    case ShapeKind::kBox:
      v["k"] = "box";
      v["s"] = Vec(s.size);
      break;
    case ShapeKind::kSphere:
      v["k"] = "sphere";
      v["s"] = Short(s.radius);
      break;
    case ShapeKind::kCylinder:
      v["k"] = "cylinder";
      v["s"] = json::array({Short(s.radius), Short(s.length)});
      break;
    case ShapeKind::kMesh: {
      auto it = mesh_ids.find(s.mesh_path);
      if (it == mesh_ids.end()) {
        std::string error;
        const std::optional<TriangleMesh> mesh = ReadMeshFile(s.mesh_path, &error);
        if (!mesh) throw std::runtime_error("visual '" + vis.name + "': " + error);
        // Vertices quantized on the mesh's bounding box, 16 bits per axis.
        Eigen::Vector3f lo = Eigen::Vector3f::Constant(0), hi = Eigen::Vector3f::Constant(0);
        if (!mesh->vertices.empty()) lo = hi = mesh->vertices.front();
        for (const Eigen::Vector3f& p : mesh->vertices) {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        const Eigen::Vector3f step = ((hi - lo) / 65535.0f).cwiseMax(1e-9f);
        std::vector<long> q;
        for (const Eigen::Vector3f& p : mesh->vertices)
          for (int a = 0; a < 3; ++a) q.push_back(std::lround((p[a] - lo[a]) / step[a]));
        meshes.push_back({{"lo", {lo.x(), lo.y(), lo.z()}},
                          {"step", {step.x(), step.y(), step.z()}},
                          {"v", std::move(q)},
                          {"i", mesh->indices}});
        it = mesh_ids.emplace(s.mesh_path, meshes.size() - 1).first;
      }
      v["k"] = "mesh";
      v["m"] = it->second;
      v["s"] = Vec(s.scale);
      break;
    }
  }
  return v;
}

json SurfaceJson(const SurfaceSpec& s) {
  json j{{"name", s.name}, {"c", Rgba(s.rgba)}};
  switch (s.kind) {
    case SurfaceKind::kGround:
      j["k"] = "ground";
      j["h"] = Short(s.height);
      break;
    case SurfaceKind::kPlane:
      j["k"] = "plane";
      j["p"] = Vec(s.position);
      j["n"] = Vec(s.normal);
      break;
    case SurfaceKind::kBox:
      j["k"] = "box";
      j["p"] = Vec(s.position);
      j["s"] = Vec(s.size);
      j["q"] = Quat(s.R_WS);
      break;
    default:
      j["k"] = "none";
      break;
  }
  return j;
}

/// The replay: {"frames": sample index of each frame, "bodies": [{"name", "visuals", "pose"}],
/// "meshes", "surfaces", "contacts"}. A body's "pose" is, per frame, [x, y, z] in units of
/// kPagePositionQuantum then [qx, qy, qz, qw] × kPageQuaternionScale, every value the difference
/// to the previous frame's (the first frame's to 0). "contacts" per frame: flat
/// [x, y, z (mm), nx, ny, nz (× 1000), normal force (N)] per active contact.
void AddReplay(const PageRun& run, json& data) {
  const Recording& rec = run.recording;
  const size_t n = rec.num_samples();
  const size_t nb = rec.body_names.size();
  size_t stride = 1;
  if (n >= 2 && rec.t[1] > rec.t[0])
    stride = std::max<size_t>(
        1, static_cast<size_t>(std::floor(1.0 / (kPageReplayRate * (rec.t[1] - rec.t[0])) + 1e-6)));
  std::vector<size_t> frames;
  for (size_t s = 0; s < n; s += stride) frames.push_back(s);
  if (n > 0 && frames.back() != n - 1) frames.push_back(n - 1);
  json replay{{"frames", frames}};
  json bodies = json::array(), meshes = json::array();
  std::map<std::string, size_t> mesh_ids;
  for (size_t b = 0; b < nb; ++b) {
    json body{{"name", rec.body_names[b]}, {"visuals", json::array()}};
    const int index = run.robot.FindBody(rec.body_names[b]);
    if (index >= 0)
      for (const Visual& vis : run.robot.bodies[static_cast<size_t>(index)].visuals)
        body["visuals"].push_back(VisualJson(vis, mesh_ids, meshes));
    std::vector<long> pose;
    std::array<long, 7> last{};
    for (size_t s : frames) {
      if (s * nb + b >= rec.body_poses.size()) break;
      const Pose& X = rec.body_poses[s * nb + b];
      const Eigen::Vector4d q = Quaternion(X.R);
      const std::array<long, 7> now{
          Quantize(X.p.x(), kPagePositionQuantum),  Quantize(X.p.y(), kPagePositionQuantum),
          Quantize(X.p.z(), kPagePositionQuantum),  std::lround(q[0] * kPageQuaternionScale),
          std::lround(q[1] * kPageQuaternionScale), std::lround(q[2] * kPageQuaternionScale),
          std::lround(q[3] * kPageQuaternionScale)};
      for (size_t k = 0; k < 7; ++k) pose.push_back(now[k] - last[k]);
      last = now;
    }
    body["pose"] = std::move(pose);
    bodies.push_back(std::move(body));
  }
  replay["bodies"] = std::move(bodies);
  replay["meshes"] = std::move(meshes);
  json surfaces = json::array();
  for (const SurfaceSpec& s : run.surfaces) surfaces.push_back(SurfaceJson(s));
  replay["surfaces"] = std::move(surfaces);
  json contacts = json::array();
  for (size_t s : frames) {
    std::vector<long> c;
    if (s + 1 < rec.contacts_begin.size())
      for (size_t k = rec.contacts_begin[s]; k < rec.contacts_begin[s + 1]; ++k) {
        const ContactSample& x = rec.contacts[k];
        for (int a = 0; a < 3; ++a) c.push_back(std::lround(x.point_W[a] * 1000));
        for (int a = 0; a < 3; ++a) c.push_back(std::lround(x.normal_W[a] * 1000));
        c.push_back(std::lround(x.normal_force));
      }
    contacts.push_back(std::move(c));
  }
  replay["contacts"] = std::move(contacts);
  data["replay"] = std::move(replay);
}

/// The video camera as engine/render's follow or fixed camera computes it: {"mode", "distance",
/// "azimuth", "elevation" [rad], "position", "target", "fov_y" [rad], "width", "height",
/// "follow_z" (the middle of the base's height range over the run, frame_composer.cc's)}.
json CameraJson(const VideoSpec& video, const Recording& rec) {
  const CameraSpec& c = video.camera;
  double z_min = 0, z_max = 0;
  for (size_t s = 0; s < rec.base.size(); ++s) {
    z_min = s == 0 ? rec.base[s].p.z() : std::min(z_min, rec.base[s].p.z());
    z_max = s == 0 ? rec.base[s].p.z() : std::max(z_max, rec.base[s].p.z());
  }
  return {{"mode", c.mode == CameraSpec::Mode::kFollow ? "follow" : "fixed"},
          {"distance", c.distance_m},
          {"azimuth", c.azimuth_rad},
          {"elevation", c.elevation_rad},
          {"position", {c.position.x(), c.position.y(), c.position.z()}},
          {"target", {c.target.x(), c.target.y(), c.target.z()}},
          {"fov_y", c.fov_y_rad},
          {"width", video.width},
          {"height", video.height},
          {"follow_z", 0.5 * (z_min + z_max)}};
}

}  // namespace

json RunPageData(const PageRun& run) {
  const Recording& rec = run.recording;
  json data;
  data["summary"] = SummaryJson(run.report);
  json expectations = json::array();
  for (const ExpectationResult& r : run.report.expectations) {
    json e = ExpectationJson(r);
    e["file"] = r.file;
    e["detail"] = r.detail;
    e["time"] = Optional(r.time_s);
    expectations.push_back(std::move(e));
  }
  data["expectations"] = std::move(expectations);
  data["t"] = Quantized(rec.t, -6);  // [µs], the steps as differences
  // Phases as runs: [[first sample, name], ...].
  json phases = json::array();
  for (size_t s = 0; s < rec.phase.size(); ++s)
    if (s == 0 || rec.phase[s] != rec.phase[s - 1])
      phases.push_back(json::array({s, rec.phase[s]}));
  data["phases"] = std::move(phases);
  json events = json::array();
  for (const RunReport::ControllerEvent& e : run.report.controller_events)
    events.push_back({{"t", e.time_s}, {"what", e.what}});
  data["events"] = std::move(events);
  AddPlots(run, data);
  AddReplay(run, data);
  data["camera"] = run.video ? CameraJson(*run.video, rec) : json(nullptr);
  return data;
}

}  // namespace ukemi
