#include "report/timeseries_csv.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "report/atomic_write.h"

namespace ukemi {
namespace {

bool IsPrismatic(const std::string& joint, const RobotDescription* robot) {
  if (robot == nullptr) return false;
  const int b = robot->FindJoint(joint);
  return b >= 0 && b < static_cast<int>(robot->bodies.size()) &&
         robot->bodies[static_cast<size_t>(b)].joint.type == JointType::kPrismatic;
}

std::string Quoted(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

void AppendNumber(std::string& row, double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  row += ',';
  row += buffer;
}

void AppendVector(std::string& row, const std::vector<Eigen::Vector3d>& series, size_t s) {
  const Eigen::Vector3d v = s < series.size() ? series[s] : Eigen::Vector3d::Constant(NAN);
  for (int i = 0; i < 3; ++i) AppendNumber(row, v[i]);
}

double At(const std::vector<double>& series, size_t index) {
  return index < series.size() ? series[index] : NAN;
}

}  // namespace

std::vector<std::string> TimeseriesColumns(const Recording& rec, const RobotDescription* robot) {
  std::vector<std::string> c = {"t_s",     "phase",   "base_x_m", "base_y_m", "base_z_m",
                                "base_qw", "base_qx", "base_qy",  "base_qz",  "com_x_m",
                                "com_y_m", "com_z_m", "com_vx_mps", "com_vy_mps", "com_vz_mps",
                                "imu_ax_mps2", "imu_ay_mps2", "imu_az_mps2",
                                "imu_wx_radps", "imu_wy_radps", "imu_wz_radps"};
  for (const std::string& j : rec.joint_names) {
    const bool prismatic = IsPrismatic(j, robot);
    c.push_back(j + (prismatic ? "_q_m" : "_q_rad"));
    c.push_back(j + (prismatic ? "_qd_mps" : "_qd_radps"));
    c.push_back(j + (prismatic ? "_tau_N" : "_tau_Nm"));
    c.push_back(j + (prismatic ? "_K_N_per_m" : "_K_Nm_per_rad"));
    c.push_back(j + (prismatic ? "_B_Ns_per_m" : "_B_Nms_per_rad"));
  }
  for (const std::string& b : rec.contact_bodies) c.push_back(b + "_fn_N");
  // The controller's own per-tick series (ControllerLog), held from one tick to the next.
  for (const std::string& name : rec.controller.series_names) c.push_back("controller_" + name);
  return c;
}

void WriteTimeseriesCsv(std::ostream& out, const Recording& rec, const RobotDescription* robot) {
  const std::vector<std::string> columns = TimeseriesColumns(rec, robot);
  std::string row;
  for (size_t i = 0; i < columns.size(); ++i) row += (i ? "," : "") + Quoted(columns[i]);
  out << row << '\n';
  const size_t nj = rec.nj();
  const size_t nc = rec.contact_bodies.size();
  size_t tick = 0;  // Ticks up to the current sample.
  for (size_t s = 0; s < rec.num_samples(); ++s) {
    char t[32];
    std::snprintf(t, sizeof t, "%.9g", rec.t[s]);
    row = t;
    row += ',';
    row += Quoted(s < rec.phase.size() ? rec.phase[s] : std::string());
    const Pose base = s < rec.base.size() ? rec.base[s] : Pose{};
    for (int i = 0; i < 3; ++i) AppendNumber(row, base.p[i]);
    Eigen::Quaterniond quat(base.R);
    quat.normalize();
    if (quat.w() < 0) quat.coeffs() = -quat.coeffs();  // One sign for one rotation.
    AppendNumber(row, quat.w());
    AppendNumber(row, quat.x());
    AppendNumber(row, quat.y());
    AppendNumber(row, quat.z());
    AppendVector(row, rec.com, s);
    AppendVector(row, rec.com_velocity, s);
    AppendVector(row, rec.imu_specific_force, s);
    AppendVector(row, rec.imu_angular_velocity, s);
    for (size_t j = 0; j < nj; ++j) {
      const size_t i = s * nj + j;
      AppendNumber(row, At(rec.q, i));
      AppendNumber(row, At(rec.qd, i));
      AppendNumber(row, At(rec.tau, i));
      AppendNumber(row, At(rec.K, i));
      AppendNumber(row, At(rec.B, i));
    }
    for (size_t k = 0; k < nc; ++k) AppendNumber(row, At(rec.contact_normal_force, s * nc + k));
    // Last control tick at or before this sample (NaN before the first).
    const ControllerLog& log = rec.controller;
    const size_t ns = log.series_names.size();
    while (tick < log.tick_t.size() && log.tick_t[tick] <= rec.t[s] + 1e-12) ++tick;
    for (size_t k = 0; k < ns; ++k) AppendNumber(row, tick == 0 ? NAN : At(log.values, (tick - 1) * ns + k));
    out << row << '\n';
  }
}

void WriteTimeseriesCsv(const std::string& path, const Recording& rec,
                        const RobotDescription* robot) {
  WriteFileAtomically(path, [&](std::ostream& out) { WriteTimeseriesCsv(out, rec, robot); });
}

}  // namespace ukemi
