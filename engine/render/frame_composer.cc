#include "engine/render/frame_composer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "engine/render/camera_view.h"
#include "engine/render/frame_schedule.h"
#include "engine/render/mesh_cache.h"
#include "engine/render/scene_renderer.h"
#include "image/bitmap_font.h"

namespace ukemi {
namespace {

constexpr double kArrowLengthPerWeight = 0.5;  // [m] of arrow per robot weight (m·g) of force.
constexpr double kArrowMaxLength = 1.5;        // [m]
constexpr double kArrowMinForce = 1.0;         // [N]: below this no arrow.
constexpr double kGravity = 9.81;              // [m/s²]: only scales the arrows.
constexpr Rgb kTextColor{255, 255, 255};
constexpr Rgb kTextOutline{20, 20, 20};  // Legible on the sky, the floor and the robot.

// Meshes stay loaded for the process: a video and its snapshots read each file once.
MeshCache& SharedMeshCache() {
  static MeshCache cache;
  return cache;
}
std::mutex& SharedMeshCacheMutex() {
  static std::mutex m;
  return m;
}

// The grid (cols × rows) for n tiles whose tile aspect is closest to the frame's; on a tie the
// one with more columns (two runs: side by side).
std::pair<int, int> ChooseGrid(int n, int width, int height) {
  std::pair<int, int> best{n, 1};
  double best_score = 1e300;
  for (int cols = n; cols >= 1; --cols) {
    const int rows = (n + cols - 1) / cols;
    const double tile_aspect =
        (static_cast<double>(width) / cols) / (static_cast<double>(height) / rows);
    const double frame_aspect = static_cast<double>(width) / height;
    const double score = std::abs(std::log(tile_aspect / frame_aspect)) + 0.1 * (cols * rows - n);
    if (score < best_score - 1e-12) {
      best_score = score;
      best = {cols, rows};
    }
  }
  return best;
}

std::string FormatTime(double t, double end) {
  char buf[64];
  if (t > end + 1e-9) {
    std::snprintf(buf, sizeof buf, "t = %.3f s (ended at %.3f s)", t, end);
  } else {
    std::snprintf(buf, sizeof buf, "t = %.3f s", t);
  }
  return buf;
}

}  // namespace

struct FrameComposer::Tile {
  explicit Tile(const RenderInputs& run) : in(run) {}
  RenderInputs in;  // A copy: the caller's vector may be a temporary.
  std::unique_ptr<SceneRenderer> scene;
  std::vector<int> column;        // Robot body → recording body column.
  std::vector<int> contact_body;  // Recording contact body → robot body (−1: unknown).
  bool per_contact = false;       // Recording::contacts available: arrows at contact points.
  double follow_z = 0;            // Height the follow camera looks at [m].
  double weight = 0;              // [N]
  PixelRect rect;
  std::vector<Pose> X_WB;          // Scratch.
  std::vector<ForceArrow> arrows;  // Scratch.
};

// Arrows for sample s: one per active contact at its point along its normal when the recording
// has them, else one per contact body at the body's origin, upward.
void FrameComposer::AddArrows(Tile& tile, size_t s) {
  const Recording& rec = tile.in.rec;
  auto length = [&](double f) {
    return std::min(kArrowMaxLength, kArrowLengthPerWeight * f / std::max(tile.weight, 1e-9));
  };
  if (tile.per_contact) {
    const size_t begin = rec.contacts_begin[s];
    const size_t end =
        s + 1 < rec.contacts_begin.size() ? rec.contacts_begin[s + 1] : rec.contacts.size();
    for (size_t c = begin; c < end && c < rec.contacts.size(); ++c) {
      const ContactSample& contact = rec.contacts[c];
      if (!(contact.normal_force > kArrowMinForce)) continue;
      tile.arrows.push_back(
          {contact.point_W, contact.normal_W.normalized(), length(contact.normal_force)});
    }
    return;
  }
  for (size_t k = 0; k < tile.contact_body.size(); ++k) {
    const double f = rec.contact_normal_force[s * rec.contact_bodies.size() + k];
    if (tile.contact_body[k] < 0 || !(f > kArrowMinForce)) continue;
    tile.arrows.push_back({tile.X_WB[static_cast<size_t>(tile.contact_body[k])].p,
                           Eigen::Vector3d::UnitZ(), length(f)});
  }
}

FrameComposer::FrameComposer() = default;
FrameComposer::~FrameComposer() {
  tiles_.clear();  // GL objects go before the context.
  gl_.reset();
}

const std::string& FrameComposer::renderer() const { return gl_->renderer(); }

size_t FrameComposer::num_triangles() const {
  size_t n = 0;
  for (const auto& tile : tiles_) n += tile->scene->num_triangles();
  return n;
}

namespace {

RenderStatus BadInput(const std::string& m) {
  return RenderStatus::Failure(RenderError::kBadInput, m);
}

}  // namespace

RenderStatus FrameComposer::Create(const std::vector<RenderInputs>& runs, const VideoSpec& spec,
                                   std::unique_ptr<FrameComposer>* out) {
  if (runs.empty()) return BadInput("nothing to render: no recording given");
  if (spec.width < 16 || spec.height < 16 || spec.width > 8192 || spec.height > 8192) {
    return BadInput("video size must be between 16 and 8192 pixels a side, got " +
                    std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
  if (!(spec.fps > 0 && spec.fps <= 1000)) {
    return BadInput("video frame rate must be in (0, 1000] fps, got " + std::to_string(spec.fps));
  }
  std::unique_ptr<FrameComposer> c(new FrameComposer());
  c->spec_ = spec;
  for (const RenderInputs& in : runs) {
    std::unique_ptr<Tile> tile;
    if (RenderStatus st = MakeTile(in, spec, &tile); !st.ok()) return st;
    c->end_time_ = std::max(c->end_time_, in.rec.t.back());
    c->tiles_.push_back(std::move(tile));
  }
  c->LayOutTiles();
  RenderStatus st = EglContext::Open(spec.width, spec.height, &c->gl_);
  if (!st.ok()) return st;
  {
    std::lock_guard<std::mutex> lock(SharedMeshCacheMutex());
    for (auto& tile : c->tiles_) {
      st = SceneRenderer::Create(tile->in.robot, tile->in.surfaces, &SharedMeshCache(),
                                 &tile->scene);
      if (!st.ok()) return st;
    }
  }
  *out = std::move(c);
  return {};
}

RenderStatus FrameComposer::MakeTile(const RenderInputs& in, const VideoSpec& spec,
                                     std::unique_ptr<Tile>* out) {
  const Recording& rec = in.rec;
  const std::string which =
      in.strategy.empty() ? "the recording" : "the '" + in.strategy + "' recording";
  if (rec.t.empty()) return BadInput(which + " is empty (no samples)");
  if (rec.body_poses.size() != rec.t.size() * rec.body_names.size() || rec.body_names.empty()) {
    return BadInput(which + " has no body poses (" + std::to_string(rec.body_poses.size()) +
                    " poses for " + std::to_string(rec.t.size()) + " samples of " +
                    std::to_string(rec.body_names.size()) + " bodies)");
  }
  auto tile = std::make_unique<Tile>(in);
  std::map<std::string, int> column_of;
  for (size_t b = 0; b < rec.body_names.size(); ++b)
    column_of[rec.body_names[b]] = static_cast<int>(b);
  std::map<std::string, int> robot_body_of;
  for (size_t b = 0; b < in.robot.bodies.size(); ++b) {
    const std::string& name = in.robot.bodies[b].name;
    robot_body_of[name] = static_cast<int>(b);
    const auto it = column_of.find(name);
    if (it == column_of.end()) return BadInput(which + " has no pose for body '" + name + "'");
    tile->column.push_back(it->second);
    tile->weight += in.robot.bodies[b].mass * kGravity;
  }
  if (spec.contact_force_arrows) {
    tile->per_contact = rec.contacts_begin.size() >= rec.t.size() && !rec.t.empty();
    if (!tile->per_contact &&
        rec.contact_normal_force.size() != rec.t.size() * rec.contact_bodies.size()) {
      return BadInput(which + " has no contact forces for the arrows");
    }
    for (const std::string& name : rec.contact_bodies) {
      const auto it = robot_body_of.find(name);
      tile->contact_body.push_back(it == robot_body_of.end() ? -1 : it->second);
    }
  }
  // The follow camera looks at the middle of the base's height range over the whole run, so
  // a drop or a fall stays in frame without the ground bobbing.
  double z_min = 1e300, z_max = -1e300;
  const size_t nb = rec.body_names.size();
  for (size_t s = 0; s < rec.t.size(); ++s) {
    const Eigen::Vector3d p_base = s < rec.base.size() ? rec.base[s].p : rec.body_poses[s * nb].p;
    z_min = std::min(z_min, p_base.z());
    z_max = std::max(z_max, p_base.z());
  }
  tile->follow_z = 0.5 * (z_min + z_max);
  *out = std::move(tile);
  return {};
}

void FrameComposer::LayOutTiles() {
  const auto [cols, rows] = ChooseGrid(static_cast<int>(tiles_.size()), spec_.width, spec_.height);
  for (size_t i = 0; i < tiles_.size(); ++i) {
    const int col = static_cast<int>(i) % cols, row = static_cast<int>(i) / cols;
    PixelRect& r = tiles_[i]->rect;
    r.x = col * spec_.width / cols;
    r.y = row * spec_.height / rows;
    r.width = (col + 1) * spec_.width / cols - r.x;
    r.height = (row + 1) * spec_.height / rows - r.y;
  }
}

void FrameComposer::Compose(double t, Image* image) {
  gl_->BindFramebuffer();
  if (tiles_.size() > 1) gl_->Clear(0.15f, 0.15f, 0.15f);  // Grid cells left empty.
  for (auto& tile : tiles_) {
    const Recording& rec = tile->in.rec;
    const size_t s = SampleAtOrBefore(rec.t, t);
    const size_t nb = rec.body_names.size();
    tile->X_WB.resize(tile->column.size());
    for (size_t b = 0; b < tile->column.size(); ++b) {
      tile->X_WB[b] = rec.body_poses[s * nb + static_cast<size_t>(tile->column[b])];
    }
    const Eigen::Vector3d p_base = s < rec.base.size() ? rec.base[s].p : tile->X_WB[0].p;
    tile->arrows.clear();
    if (spec_.contact_force_arrows) AddArrows(*tile, s);
    const PixelRect& r = tile->rect;
    const CameraView view =
        CalcCameraView(spec_.camera, Eigen::Vector3d(p_base.x(), p_base.y(), tile->follow_z),
                       static_cast<double>(r.width) / r.height);
    tile->scene->Draw(tile->X_WB, tile->arrows, view, r, spec_.height);
  }
  gl_->ReadRgb(image);
  if (!spec_.overlay) return;
  for (auto& tile : tiles_) {
    const Recording& rec = tile->in.rec;
    const size_t s = SampleAtOrBefore(rec.t, t);
    std::vector<std::string> lines;
    if (!tile->in.title.empty()) lines.push_back(tile->in.title);
    lines.push_back(FormatTime(t, rec.t.back()));
    if (s < rec.phase.size() && !rec.phase[s].empty()) lines.push_back("phase: " + rec.phase[s]);
    if (!tile->in.strategy.empty()) lines.push_back("strategy: " + tile->in.strategy);
    const PixelRect& r = tile->rect;
    const int scale = std::max(1, (r.height + 120) / 240);
    const int margin = 2 * scale;
    for (size_t i = 0; i < lines.size(); ++i) {
      DrawText(*image, r.x + margin + scale,
               r.y + margin + scale + static_cast<int>(i) * kGlyphCellHeight * scale, lines[i],
               kTextColor, scale, kTextOutline);
    }
  }
}

}  // namespace ukemi
