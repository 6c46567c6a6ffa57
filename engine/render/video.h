#pragma once
// Videos and snapshots of recorded runs, rendered offscreen with OpenGL through EGL (no X
// server) and encoded by the packaged `ffmpeg` tool. See docs/video.md.
//
// Frames are taken in *simulated* time: frame k shows t = k / spec.fps with the body poses of
// the last recorded sample at or before t, for k = 0 … floor(t_end · fps) (the final state is
// the last frame). Output files are written to a temporary file and renamed: complete or absent.
// Nothing here throws for a missing EGL device or ffmpeg: the status says what failed and how to
// fix it, and the caller prints it and carries on.
#include <string>
#include <vector>

#include "engine/render/render_inputs.h"
#include "engine/render/render_status.h"
#include "engine/render/video_spec.h"
#include "image/image.h"

namespace ukemi {

/// H.264 (yuv420p) MP4 of one run at spec.width × spec.height (both even) and spec.fps.
RenderStatus RenderVideo(const RenderInputs& in, const VideoSpec& spec,
                         const std::string& mp4_path);

/// A PNG of one run at simulated time t [s].
RenderStatus RenderSnapshot(const RenderInputs& in, const VideoSpec& spec, double t,
                            const std::string& png_path);

/// One MP4 of several runs of the same scenario (one per strategy for `ukemi compare`), tiled
/// in a grid (two runs side by side, three or four in 2 × 2, ...), each tile with its own
/// follow camera and overlay; runs that end early hold their last frame. Lasts as long as the
/// longest run.
RenderStatus RenderComparisonVideo(const std::vector<RenderInputs>& runs, const VideoSpec& spec,
                                   const std::string& mp4_path);

/// The frame at simulated time t as pixels (what RenderSnapshot encodes), for tests and tools.
RenderStatus RenderImage(const RenderInputs& in, const VideoSpec& spec, double t, Image* image);

}  // namespace ukemi
