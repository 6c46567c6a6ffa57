// Renders the tiny test scene (test_scene.h) headlessly and checks the pixels, the encoded files
// and the failure messages. Needs a working EGL device (Mesa llvmpipe is enough); without one the
// tests fail with the renderer's message rather than being skipped.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "engine/render/egl_context.h"
#include "engine/render/ffmpeg_pipe.h"
#include "engine/render/frame_schedule.h"
#include "engine/render/mesh_cache.h"
#include "engine/render/video.h"
#include "tests/render/mask_oracle.h"
#include "tests/render/test_scene.h"

namespace ukemi {
namespace {

using test::MakeTestScene;
using test::Mask;
using test::TestScene;

const std::string kStoredMask = std::string(UKEMI_RENDER_TEST_DATA) + "/robot_mask_160x120.pbm";

bool IsRobotColour(const std::uint8_t* p) {
  return p[0] > 40 && p[0] > 1.6 * p[1] && p[0] > 1.6 * p[2];
}
bool IsArrowColour(const std::uint8_t* p) { return p[0] > 150 && p[1] > 100 && p[2] < 0.5 * p[1]; }

Mask RobotPixels(const Image& image) {
  Mask m;
  m.width = image.width();
  m.height = image.height();
  m.bits.resize(static_cast<size_t>(image.width() * image.height()));
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      m.bits[static_cast<size_t>(y * image.width() + x)] = IsRobotColour(image.at(x, y)) ? 1 : 0;
    }
  }
  return m;
}

Eigen::Vector2d Centroid(const Mask& m) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      if (m.bits[static_cast<size_t>(y * m.width + x)]) {
        c += Eigen::Vector2d(x, y);
        ++n;
      }
    }
  }
  return n > 0 ? Eigen::Vector2d(c / n) : c;
}

std::vector<Pose> SamplePoses(const Recording& rec, size_t sample) {
  const size_t nb = rec.body_names.size();
  return {rec.body_poses.begin() + static_cast<long>(sample * nb),
          rec.body_poses.begin() + static_cast<long>((sample + 1) * nb)};
}

Image Render(const TestScene& s, const VideoSpec& spec, double t,
             const std::string& strategy = "adaptive") {
  Image image;
  const RenderStatus st = RenderImage({s.robot, s.surfaces, s.rec, strategy}, spec, t, &image);
  EXPECT_TRUE(st.ok()) << st.message;
  return image;
}

// Runs a command and returns its standard output.
std::string RunCommand(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[512];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// A folder for this test process's files, removed when the process exits.
struct TempDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("ukemi_render_test_" + std::to_string(getpid()));
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

std::string TempPath(const std::string& name) {
  static TempDir dir;
  std::filesystem::create_directories(dir.path);
  return (dir.path / name).string();
}

bool Exists(const std::string& path) { return std::filesystem::exists(path); }

// Files in the directory of `path` whose name starts with its file name (temporaries).
int CountSiblings(const std::string& path) {
  const std::filesystem::path p(path);
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path())) {
    if (e.path().filename().string().rfind(p.filename().string(), 0) == 0) ++n;
  }
  return n;
}

TEST(FrameScheduleTest, CountsFramesThroughTheFinalState) {
  EXPECT_EQ(CountFrames(3.0, 30.0), 91);
  EXPECT_EQ(CountFrames(0.5, 10.0), 6);
  EXPECT_EQ(CountFrames(0.0, 30.0), 1);
  EXPECT_EQ(CountFrames(0.099, 10.0), 1);
}

TEST(FrameScheduleTest, PicksTheSampleAtOrBefore) {
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.30000000000000004};
  EXPECT_EQ(SampleAtOrBefore(t, -1.0), 0u);
  EXPECT_EQ(SampleAtOrBefore(t, 0.0), 0u);
  EXPECT_EQ(SampleAtOrBefore(t, 0.15), 1u);
  EXPECT_EQ(SampleAtOrBefore(t, 0.2), 2u);
  EXPECT_EQ(SampleAtOrBefore(t, 3 / 10.0), 3u);  // Rounding of k / fps does not skip a sample.
  EXPECT_EQ(SampleAtOrBefore(t, 9.0), 3u);
}

TEST(RenderTest, StoredMaskIsTheAnalyticProjection) {
  // Guards against a stale data file: regenerate it with render_mask_tool (docs/video.md).
  const TestScene s = MakeTestScene();
  Mask stored;
  ASSERT_TRUE(test::ReadPbm(kStoredMask, &stored)) << kStoredMask;
  const Mask analytic = test::ProjectRobotMask(s.robot, SamplePoses(s.rec, 1), s.surfaces,
                                               s.spec.camera, s.spec.width, s.spec.height);
  EXPECT_EQ(stored.bits, analytic.bits);
  EXPECT_GT(stored.Count(), 1000);
}

TEST(RenderTest, ImageIsNotBlank) {
  const TestScene s = MakeTestScene();
  const Image image = Render(s, s.spec, 0.15);
  ASSERT_EQ(image.width(), 160);
  ASSERT_EQ(image.height(), 120);
  std::set<std::array<int, 3>> colours;
  int sky = 0, ground = 0, box = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const std::uint8_t* p = image.at(x, y);
      colours.insert({p[0] / 8, p[1] / 8, p[2] / 8});
      if (p[2] > p[0] + 10 && p[2] > 180) ++sky;
      if (std::abs(p[0] - p[1]) < 6 && std::abs(p[1] - p[2]) < 6 && p[0] > 40) ++ground;
      if (p[2] > 2 * p[0] && p[2] > 100) ++box;
    }
  }
  EXPECT_GT(colours.size(), 30u);
  EXPECT_GT(sky, 200);
  EXPECT_GT(ground, 2000);
  EXPECT_GT(box, 50);
}

TEST(RenderTest, RobotSilhouetteMatchesStoredMask) {
  const TestScene s = MakeTestScene();
  Mask stored;
  ASSERT_TRUE(test::ReadPbm(kStoredMask, &stored)) << kStoredMask;
  // t = 0.15 s lies between samples 1 and 2: the frame shows sample 1 (at or before t).
  const Mask rendered = RobotPixels(Render(s, s.spec, 0.15));
  EXPECT_GE(test::MaskIou(rendered, stored), 0.9);
  const Mask next = test::ProjectRobotMask(s.robot, SamplePoses(s.rec, 2), s.surfaces,
                                           s.spec.camera, s.spec.width, s.spec.height);
  EXPECT_LT(test::MaskIou(rendered, next), 0.6);
}

TEST(RenderTest, IsDeterministic) {
  const TestScene s = MakeTestScene();
  EXPECT_EQ(Render(s, s.spec, 0.3).pixels(), Render(s, s.spec, 0.3).pixels());
}

TEST(RenderTest, RobotCastsAShadow) {
  const TestScene s = MakeTestScene();
  TestScene away = MakeTestScene();
  for (Pose& X : away.rec.body_poses) X.p.x() += 100;  // Robot far outside the view.
  const Image with = Render(s, s.spec, 0.1), without = Render(away, away.spec, 0.1);
  const Mask robot = RobotPixels(with);
  int darker = 0;
  for (int y = 0; y < with.height(); ++y) {
    for (int x = 0; x < with.width(); ++x) {
      if (robot.bits[static_cast<size_t>(y * with.width() + x)]) continue;
      if (with.at(x, y)[1] < 0.8 * without.at(x, y)[1]) ++darker;
    }
  }
  EXPECT_GT(darker, 150);
}

TEST(RenderTest, FollowCameraKeepsTheRobotInFrame) {
  TestScene s = MakeTestScene();
  s.spec.camera = CameraSpec{};  // kFollow, 3 m, azimuth 30 deg, elevation 15 deg.
  const Eigen::Vector2d c0 = Centroid(RobotPixels(Render(s, s.spec, 0.0)));
  const Eigen::Vector2d c5 = Centroid(RobotPixels(Render(s, s.spec, 0.5)));  // 1 m along y.
  EXPECT_LT((c0 - c5).norm(), 2.0);
  EXPECT_NEAR(c0.x(), 80, 6);
}

TEST(RenderTest, OverlayShowsTextTopLeftOnly) {
  const TestScene s = MakeTestScene();
  VideoSpec on = s.spec;
  on.overlay = true;
  const Image plain = Render(s, s.spec, 0.3), text = Render(s, on, 0.3, "oneshot");
  int white = 0, changed_outside = 0;
  for (int y = 0; y < text.height(); ++y) {
    for (int x = 0; x < text.width(); ++x) {
      const bool differs = std::memcmp(plain.at(x, y), text.at(x, y), 3) != 0;
      // Three lines of at most 17 characters from (3, 3), with a one-pixel outline.
      const bool in_box = x < 3 + 6 * 17 + 1 && y < 3 + 3 * 9 + 1;
      if (differs && !in_box) ++changed_outside;
      if (in_box && text.at(x, y)[0] == 255 && text.at(x, y)[1] == 255) ++white;
    }
  }
  EXPECT_EQ(changed_outside, 0);
  EXPECT_GT(white, 150);
}

TEST(RenderTest, ContactForceArrowsDrawnWhenAsked) {
  const TestScene s = MakeTestScene();
  VideoSpec arrows = s.spec;
  arrows.contact_force_arrows = true;
  auto count = [](const Image& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) n += IsArrowColour(image.at(x, y)) ? 1 : 0;
    return n;
  };
  EXPECT_GT(count(Render(s, arrows, 0.1)), 8);   // Sample 1: one robot weight on the torso.
  EXPECT_EQ(count(Render(s, arrows, 0.25)), 0);  // Sample 2: no force.
  EXPECT_EQ(count(Render(s, s.spec, 0.1)), 0);   // Arrows off.
}

TEST(RenderTest, ContactArrowsStartAtRecordedContactPoints) {
  // With Recording::contacts, an arrow per contact at its point along its normal: here one
  // 0.7 m beside the robot at sample 3, not at the contact body's origin (the fallback).
  TestScene s = MakeTestScene();
  s.rec.contacts_begin = {0, 0, 0, 0, 1, 1};
  ContactSample c;
  c.contact_body = 0;
  c.point_W = Eigen::Vector3d(0.0, -0.6, 0.5);
  c.normal_W = Eigen::Vector3d::UnitZ();
  c.normal_force = 98.1;
  s.rec.contacts = {c};
  VideoSpec arrows = s.spec;
  arrows.contact_force_arrows = true;
  auto arrow_pixels = [](const Image& image) {
    Mask m = RobotPixels(image);
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        m.bits[static_cast<size_t>(y * image.width() + x)] = IsArrowColour(image.at(x, y)) ? 1 : 0;
    return m;
  };
  EXPECT_EQ(arrow_pixels(Render(s, arrows, 0.1)).Count(), 0);  // No contact at sample 1.
  const Mask at3 = arrow_pixels(Render(s, arrows, 0.3));
  const Mask robot = RobotPixels(Render(s, s.spec, 0.3));
  int outside_robot = 0;
  for (size_t k = 0; k < at3.bits.size(); ++k) outside_robot += at3.bits[k] && !robot.bits[k];
  EXPECT_GT(outside_robot, 8);
  EXPECT_GT(outside_robot, at3.Count() * 9 / 10);
}

TEST(RenderTest, Mp4HasTheFrameCountAndDuration) {
  const TestScene s = MakeTestScene();
  const std::string mp4 = TempPath("run.mp4");
  const RenderStatus st = RenderVideo({s.robot, s.surfaces, s.rec, "stiff"}, s.spec, mp4);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(st.frames, 6);  // t = 0, 0.1, ..., 0.5 s at 10 fps.
  const std::string probe = RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,codec_name,pix_fmt -show_entries format=duration "
      "-of default=noprint_wrappers=1 '" +
      mp4 + "'");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=160"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=120"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=6"), std::string::npos) << probe;
  const auto at = probe.find("duration=");
  ASSERT_NE(at, std::string::npos) << probe;
  EXPECT_NEAR(std::stod(probe.substr(at + 9)), 0.6, 0.011) << probe;
  EXPECT_EQ(CountSiblings(mp4), 1);  // No temporary left behind.
}

std::string ReadFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  std::string bytes;
  if (f == nullptr) return bytes;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, f)) bytes.append(buf, n);
  std::fclose(f);
  return bytes;
}

TEST(RenderTest, Mp4IsDeterministic) {
  const TestScene s = MakeTestScene();
  const std::string a = TempPath("a.mp4"), b = TempPath("b.mp4");
  ASSERT_TRUE(RenderVideo({s.robot, s.surfaces, s.rec, "stiff"}, s.spec, a).ok());
  ASSERT_TRUE(RenderVideo({s.robot, s.surfaces, s.rec, "stiff"}, s.spec, b).ok());
  const std::string bytes = ReadFile(a);
  EXPECT_GT(bytes.size(), 1000u);
  EXPECT_TRUE(bytes == ReadFile(b));
}

TEST(RenderTest, ComparisonVideoTilesTheRuns) {
  const TestScene a = MakeTestScene();
  TestScene b = MakeTestScene();
  b.rec.t.resize(3);  // Ends at 0.2 s: holds its last frame.
  b.rec.body_poses.resize(3 * b.rec.body_names.size());
  b.rec.base.resize(3);
  VideoSpec spec = a.spec;
  spec.width = 320;
  const std::string mp4 = TempPath("compare.mp4");
  const RenderStatus st = RenderComparisonVideo(
      {{a.robot, a.surfaces, a.rec, "stiff"}, {b.robot, b.surfaces, b.rec, "adaptive"}}, spec, mp4);
  ASSERT_TRUE(st.ok()) << st.message;
  EXPECT_EQ(st.frames, 6);
  const std::string probe = RunCommand(
      "ffprobe -v error -count_frames -show_entries stream=nb_read_frames,width -of "
      "default=noprint_wrappers=1 '" +
      mp4 + "'");
  EXPECT_NE(probe.find("width=320"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=6"), std::string::npos) << probe;
}

TEST(RenderTest, SnapshotPngHoldsTheRenderedPixels) {
  const TestScene s = MakeTestScene();
  const std::string png = TempPath("snap.png");
  const RenderStatus st = RenderSnapshot({s.robot, s.surfaces, s.rec, "zero"}, s.spec, 0.15, png);
  ASSERT_TRUE(st.ok()) << st.message;
  const std::string raw = TempPath("snap.rgb");
  RunCommand("ffmpeg -v error -y -i '" + png + "' -f rawvideo -pix_fmt rgb24 '" + raw + "'");
  std::FILE* f = std::fopen(raw.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::vector<std::uint8_t> bytes(160 * 120 * 3 + 1);
  const size_t n = std::fread(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  bytes.resize(n);
  EXPECT_EQ(bytes, Render(s, s.spec, 0.15, "zero").pixels());
}

TEST(RenderTest, DisabledEglGivesTheDocumentedMessage) {
  const TestScene s = MakeTestScene();
  setenv(EglContext::kDisableEnv, "1", 1);
  const std::string mp4 = TempPath("no_egl.mp4");
  const RenderStatus st = RenderVideo({s.robot, s.surfaces, s.rec, "stiff"}, s.spec, mp4);
  unsetenv(EglContext::kDisableEnv);
  EXPECT_EQ(st.error, RenderError::kNoEglDevice);
  EXPECT_EQ(st.message, NoEglDeviceMessage("UKEMI_RENDER_DISABLE_EGL is set"));
  EXPECT_NE(st.message.find("apt-get install libegl1-mesa libgl1-mesa-dri"), std::string::npos);
  EXPECT_NE(st.message.find("EGL_PLATFORM=surfaceless"), std::string::npos);
  EXPECT_FALSE(Exists(mp4));
  EXPECT_EQ(CountSiblings(mp4), 0);
}

// A real missing EGL driver: in a fresh child process, glvnd is pointed at no vendor library.
TEST(RenderDeathTest, NoEglVendorGivesTheDocumentedMessage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/ukemi_no_vendor.json", 1);
        setenv("__EGL_VENDOR_LIBRARY_DIRS", "/nonexistent", 1);
        const TestScene s = MakeTestScene();
        Image image;
        const RenderStatus st = RenderImage({s.robot, s.surfaces, s.rec, ""}, s.spec, 0, &image);
        std::fprintf(stderr, "%s\n", st.message.c_str());
        std::exit(st.error == RenderError::kNoEglDevice ? 0 : 1);
      },
      ::testing::ExitedWithCode(0),
      "no EGL device could be opened for offscreen OpenGL 3.3 rendering .*libegl1-mesa "
      "libgl1-mesa-dri.*EGL_PLATFORM=surfaceless");
}

TEST(RenderTest, MissingFfmpegGivesAClearMessage) {
  const TestScene s = MakeTestScene();
  setenv(FfmpegPipe::kFfmpegEnv, "/nonexistent/ffmpeg", 1);
  const std::string mp4 = TempPath("no_ffmpeg.mp4");
  const RenderStatus st = RenderVideo({s.robot, s.surfaces, s.rec, "stiff"}, s.spec, mp4);
  unsetenv(FfmpegPipe::kFfmpegEnv);
  EXPECT_EQ(st.error, RenderError::kNoFfmpeg);
  EXPECT_EQ(st.message,
            "cannot encode: UKEMI_FFMPEG='/nonexistent/ffmpeg' is not executable (install it: "
            "apt-get install ffmpeg, or set UKEMI_FFMPEG to its path)");
  EXPECT_FALSE(Exists(mp4));
}

TEST(RenderTest, FailedEncodeLeavesNoFile) {
  const TestScene s = MakeTestScene();
  const std::string mp4 = TempPath("missing_dir/run.mp4");
  const RenderStatus st = RenderVideo({s.robot, s.surfaces, s.rec, "stiff"}, s.spec, mp4);
  EXPECT_EQ(st.error, RenderError::kEncodeFailed);
  EXPECT_NE(st.message.find("ffmpeg failed writing '" + mp4 + "'"), std::string::npos)
      << st.message;
  EXPECT_FALSE(Exists(mp4));
}

TEST(RenderTest, BadInputsAreReported) {
  TestScene s = MakeTestScene();
  VideoSpec odd = s.spec;
  odd.width = 161;
  EXPECT_EQ(RenderVideo({s.robot, s.surfaces, s.rec, ""}, odd, TempPath("odd.mp4")).message,
            "H.264 yuv420p needs an even width and height, got 161x120");
  Recording empty;
  Image image;
  EXPECT_EQ(RenderImage({s.robot, s.surfaces, empty, "zero"}, s.spec, 0, &image).message,
            "the 'zero' recording is empty (no samples)");
  s.robot.bodies[1].visuals[0].shape.kind = ShapeKind::kMesh;
  s.robot.bodies[1].visuals[0].shape.mesh_path = "/nonexistent/head.dae";
  const RenderStatus st = RenderImage({s.robot, s.surfaces, s.rec, ""}, s.spec, 0, &image);
  EXPECT_EQ(st.error, RenderError::kBadInput);
  EXPECT_NE(st.message.find("visual 'head_visual' of body 'head': cannot read mesh "
                            "'/nonexistent/head.dae'"),
            std::string::npos)
      << st.message;
}

TEST(MeshCacheTest, LoadsEveryJvrc1MeshOnce) {
  const std::string dir = std::string(UKEMI_SHARED_DIR) + "/robots/jvrc1/meshes";
  MeshCache cache;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".dae") continue;
    ++files;
    std::string error;
    const RenderMesh* m = cache.Get(e.path().string(), &error);
    ASSERT_NE(m, nullptr) << error;
    EXPECT_GT(m->num_triangles(), 10u) << e.path();
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
    for (size_t v = 0; v < m->num_vertices(); ++v) {
      const Eigen::Vector3f p(m->positions[3 * v], m->positions[3 * v + 1],
                              m->positions[3 * v + 2]);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const float extent = (hi - lo).maxCoeff();  // Metres: link-sized, not millimetres.
    EXPECT_GT(extent, 0.005f) << e.path();
    EXPECT_LT(extent, 0.6f) << e.path();
    std::string ignored;
    EXPECT_EQ(cache.Get(e.path().string(), &ignored), m);
  }
  EXPECT_GE(files, 30);
  EXPECT_EQ(cache.size(), static_cast<size_t>(files));
}

TEST(RenderTest, MeshVisualRenders) {
  // A JVRC-1 pelvis mesh on the torso, in place of the box: it must cover pixels near where
  // the box was, in the robot colour.
  TestScene s = MakeTestScene();
  Shape& shape = s.robot.bodies[0].visuals[0].shape;
  shape.kind = ShapeKind::kMesh;
  shape.mesh_path = std::string(UKEMI_SHARED_DIR) + "/robots/jvrc1/meshes/PELVIS_S.dae";
  shape.scale = Eigen::Vector3d::Constant(1.5);
  s.robot.bodies[1].visuals.clear();
  s.robot.bodies[2].visuals.clear();
  const Mask m = RobotPixels(Render(s, s.spec, 0.15));
  Mask box;
  ASSERT_TRUE(test::ReadPbm(kStoredMask, &box));
  EXPECT_GT(m.Count(), 150);
  EXPECT_LT((Centroid(m) - Centroid(box)).norm(), 15.0);
}

}  // namespace
}  // namespace ukemi
