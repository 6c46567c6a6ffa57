#include "controller/fall/contacts.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

constexpr double kContactForce = 1.0;  // [N]: a contact that carries less is not counted.

/// Up to three of `points` spanning the largest triangle (a rigid body's contact patch: three
/// non-collinear points fix it; more would make the QP's contact rows dependent).
std::vector<Eigen::Vector3d> Representatives(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() <= 2) return points;
  size_t a = 0, b = 1;
  double best = -1;
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j)
      if (const double d = (points[i] - points[j]).squaredNorm(); d > best) {
        best = d;
        a = i;
        b = j;
      }
  if (best < 1e-6) return {points[a]};  // All within 1 mm: one point.
  size_t c = a;
  double area = 0;
  for (size_t k = 0; k < points.size(); ++k)
    if (const double s = (points[b] - points[a]).cross(points[k] - points[a]).norm(); s > area) {
      area = s;
      c = k;
    }
  // Nearly collinear (a line contact, a foot on its edge): two points.
  if (area < 1e-3 * std::sqrt(best)) return {points[a], points[b]};
  return {points[a], points[b], points[c]};
}

}  // namespace

bool Loaded(const ContactSample& c) { return c.normal_force > kContactForce; }

const std::string* ContactBody(const SensorReadings& s, const ContactSample& c) {
  return s.contact_bodies && c.contact_body >= 0 &&
                 static_cast<size_t>(c.contact_body) < s.contact_bodies->size()
             ? &(*s.contact_bodies)[static_cast<size_t>(c.contact_body)]
             : nullptr;
}

std::vector<wbc::SupportContact> SupportContacts(const SensorReadings& s, const RobotModel& model,
                                                 double friction) {
  std::vector<wbc::SupportContact> out;
  if (!s.contact_bodies) return out;
  std::vector<std::vector<Eigen::Vector3d>> points(s.contact_bodies->size());
  std::vector<Eigen::Vector3d> normals(s.contact_bodies->size(), Eigen::Vector3d::Zero());
  for (const ContactSample& c : s.contacts) {
    if (!Loaded(c) || c.contact_body < 0) continue;
    points[static_cast<size_t>(c.contact_body)].push_back(c.point_W);
    normals[static_cast<size_t>(c.contact_body)] += c.normal_W;
  }
  for (size_t b = 0; b < points.size(); ++b) {
    if (points[b].empty() || !model.HasFrame((*s.contact_bodies)[b])) continue;
    wbc::SupportContact sc;
    sc.frame = (*s.contact_bodies)[b];
    sc.points_W = Representatives(points[b]);
    sc.normal_W = normals[b].normalized();
    sc.friction = friction;
    out.push_back(std::move(sc));
  }
  return out;
}

}  // namespace ukemi::fall
