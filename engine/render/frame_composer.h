#pragma once
// Turns one or more recorded runs into frames: opens the EGL context, uploads each run's scene,
// and for a simulated time t draws every run into its tile (one tile: the whole frame), reads
// the frame back and draws the text overlays. Internal to ukemi_render (see video.h).
#include <memory>
#include <string>
#include <vector>

#include "engine/render/egl_context.h"
#include "engine/render/render_inputs.h"
#include "engine/render/render_status.h"
#include "engine/render/video_spec.h"
#include "image/image.h"

namespace ukemi {

class FrameComposer {
 public:
  /// Validates the inputs and the spec, opens the context and uploads the scenes. The tiles are
  /// laid out in the grid whose tile shape is closest to the frame's (2 runs: side by side).
  static RenderStatus Create(const std::vector<RenderInputs>& runs, const VideoSpec& spec,
                             std::unique_ptr<FrameComposer>* out);
  ~FrameComposer();

  /// Draws the frame at simulated time t [s] into `image` (spec.width × spec.height).
  void Compose(double t, Image* image);
  /// The latest end time of the runs [s].
  double end_time() const { return end_time_; }
  /// GL_RENDERER of the context.
  const std::string& renderer() const;
  /// Triangles drawn per frame (all tiles, arrows excluded).
  size_t num_triangles() const;

 private:
  struct Tile;
  FrameComposer();
  static void AddArrows(Tile& tile, size_t sample);
  /// A run's tile (its body columns, contact bodies, follow height), or why it cannot be drawn.
  static RenderStatus MakeTile(const RenderInputs& in, const VideoSpec& spec,
                               std::unique_ptr<Tile>* out);
  void LayOutTiles();  ///< The tiles' pixel rectangles on the grid of ChooseGrid.
  std::unique_ptr<EglContext> gl_;
  std::vector<std::unique_ptr<Tile>> tiles_;
  VideoSpec spec_;
  double end_time_ = 0;
};

}  // namespace ukemi
