// Regenerates the stored silhouette mask the render tests compare against:
//   build/bin/render_mask_tool tests/render/data/robot_mask_160x120.pbm
// The mask is the analytic projection (mask_oracle.h) of the test scene at sample 1 (t = 0.1 s);
// review it (e.g. `convert x.pbm x.png`, or open it: it is plain text) before committing.
#include <cstdio>

#include "tests/render/mask_oracle.h"
#include "tests/render/test_scene.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.pbm\n", argv[0]);
    return 2;
  }
  const ukemi::test::TestScene s = ukemi::test::MakeTestScene();
  const size_t nb = s.rec.body_names.size();
  const std::vector<ukemi::Pose> X_WB(s.rec.body_poses.begin() + static_cast<long>(nb),
                                      s.rec.body_poses.begin() + static_cast<long>(2 * nb));
  const ukemi::test::Mask m = ukemi::test::ProjectRobotMask(
      s.robot, X_WB, s.surfaces, s.spec.camera, s.spec.width, s.spec.height);
  if (!ukemi::test::WritePbm(m, argv[1],
                             "ukemi render test: robot silhouette at sample 1, analytic "
                             "projection (tests/render/mask_tool.cc)")) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  std::printf("%s: %dx%d, %d robot pixels\n", argv[1], m.width, m.height, m.Count());
  return 0;
}
