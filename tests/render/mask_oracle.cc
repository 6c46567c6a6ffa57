#include "tests/render/mask_oracle.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace ukemi::test {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Ray p + s d (s > 0) against the axis-aligned box |x_i| ≤ h_i (slab method).
double HitBox(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& h) {
  double s0 = 0, s1 = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(p[i]) > h[i]) return kNoHit;
      continue;
    }
    double a = (-h[i] - p[i]) / d[i], b = (h[i] - p[i]) / d[i];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
    if (s0 > s1) return kNoHit;
  }
  return s0;
}

double HitSphere(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double r) {
  const double a = d.dot(d), b = p.dot(d), c = p.dot(p) - r * r;
  const double disc = b * b - a * c;
  if (disc < 0) return kNoHit;
  const double s = (-b - std::sqrt(disc)) / a;
  return s > 0 ? s : kNoHit;
}

// Capped cylinder of radius r along z, |z| ≤ half.
double HitCylinder(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double r, double half) {
  double best = kNoHit;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-15) {
    const double b = p.x() * d.x() + p.y() * d.y(), c = p.x() * p.x() + p.y() * p.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double s = (-b - std::sqrt(disc)) / a;
      if (s > 0 && std::abs(p.z() + s * d.z()) <= half) best = s;
    }
  }
  if (std::abs(d.z()) > 1e-15) {
    for (double zc : {-half, half}) {
      const double s = (zc - p.z()) / d.z();
      const Eigen::Vector3d q = p + s * d;
      if (s > 0 && q.x() * q.x() + q.y() * q.y() <= r * r) best = std::min(best, s);
    }
  }
  return best;
}

// Ray (world) against a shape posed at X_WG.
double HitShape(const Shape& shape, const Pose& X_WG, const Eigen::Vector3d& e,
                const Eigen::Vector3d& d) {
  const Eigen::Vector3d p = X_WG.R.transpose() * (e - X_WG.p), dir = X_WG.R.transpose() * d;
  switch (shape.kind) {
    case ShapeKind::kBox:
      return HitBox(p, dir, shape.size / 2);
    case ShapeKind::kSphere:
      return HitSphere(p, dir, shape.radius);
    case ShapeKind::kCylinder:
      return HitCylinder(p, dir, shape.radius, shape.length / 2);
    case ShapeKind::kMesh:
      return kNoHit;
  }
  return kNoHit;
}

}  // namespace

int Mask::Count() const {
  int n = 0;
  for (unsigned char b : bits) n += b;
  return n;
}

Mask ProjectRobotMask(const RobotDescription& robot, const std::vector<Pose>& X_WB,
                      const std::vector<SurfaceSpec>& surfaces, const CameraSpec& camera, int width,
                      int height) {
  Mask m;
  m.width = width;
  m.height = height;
  m.bits.assign(static_cast<size_t>(width * height), 0);
  const Eigen::Vector3d e = camera.position;
  const Eigen::Vector3d forward = (camera.target - e).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double tan_half = std::tan(camera.fov_y_rad / 2);
  const double aspect = static_cast<double>(width) / height;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const double x = (2 * (i + 0.5) / width - 1) * tan_half * aspect;
      const double y = (1 - 2 * (j + 0.5) / height) * tan_half;
      const Eigen::Vector3d d = (forward + x * right + y * up).normalized();
      double robot_hit = kNoHit;
      for (size_t b = 0; b < robot.bodies.size(); ++b) {
        for (const Visual& v : robot.bodies[b].visuals) {
          robot_hit = std::min(robot_hit, HitShape(v.shape, X_WB[b] * v.X_BG, e, d));
        }
      }
      double surface_hit = kNoHit;
      for (const SurfaceSpec& s : surfaces) {
        if (s.kind == SurfaceKind::kGround && d.z() < 0) {
          surface_hit = std::min(surface_hit, (s.height - e.z()) / d.z());
        } else if (s.kind == SurfaceKind::kBox) {
          Shape box;
          box.kind = ShapeKind::kBox;
          box.size = s.size;
          surface_hit = std::min(surface_hit, HitShape(box, Pose{s.position, s.R_WS}, e, d));
        }
      }
      m.bits[static_cast<size_t>(j * width + i)] = robot_hit < surface_hit ? 1 : 0;
    }
  }
  return m;
}

double MaskIou(const Mask& a, const Mask& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  int inter = 0, uni = 0;
  for (size_t k = 0; k < a.bits.size(); ++k) {
    inter += a.bits[k] & b.bits[k];
    uni += a.bits[k] | b.bits[k];
  }
  return uni == 0 ? 1.0 : static_cast<double>(inter) / uni;
}

bool WritePbm(const Mask& mask, const std::string& path, const std::string& comment) {
  std::ofstream out(path);
  if (!out) return false;
  out << "P1\n# " << comment << "\n" << mask.width << " " << mask.height << "\n";
  for (int j = 0; j < mask.height; ++j) {
    for (int i = 0; i < mask.width; ++i) {
      out << static_cast<int>(mask.bits[static_cast<size_t>(j * mask.width + i)]);
    }
    out << "\n";
  }
  return static_cast<bool>(out);
}

bool ReadPbm(const std::string& path, Mask* mask) {
  std::ifstream in(path);
  std::string magic;
  if (!(in >> magic) || magic != "P1") return false;
  auto skip_comments = [&] {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string line;
      std::getline(in, line);
      in >> std::ws;
    }
  };
  skip_comments();
  if (!(in >> mask->width)) return false;
  skip_comments();
  if (!(in >> mask->height) || mask->width <= 0 || mask->height <= 0) return false;
  mask->bits.assign(static_cast<size_t>(mask->width * mask->height), 0);
  for (auto& b : mask->bits) {
    char c = 0;
    do {
      if (!in.get(c)) return false;
    } while (c != '0' && c != '1');
    b = c == '1' ? 1 : 0;
  }
  return true;
}

}  // namespace ukemi::test
