// The fall controller's task names (`weight TASK W`, `stiffness TASK K`): each sets its own
// FallWeights field, and each is documented.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "controller/fall/fall_controller.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

TEST(FallWeights, EveryTaskNameSetsItsOwnWeight) {
  for (const std::string& name : fall::FallTaskNames()) {
    fall::FallWeights w;
    ASSERT_TRUE(fall::SetFallWeight(w, name, 1234.5)) << name;
    const double all[] = {w.posture,        w.torso_orientation,    w.hand_position,
                          w.hands_distance, w.knees_distance,       w.com,
                          w.arm_direction,  w.raised_hand_position, w.lambda};
    EXPECT_EQ(std::count(std::begin(all), std::end(all), 1234.5), 1) << name;
  }
  fall::FallWeights w;
  EXPECT_FALSE(fall::SetFallWeight(w, "elbow", 1));
}

TEST(FallWeights, EveryTaskButLambdaSetsItsOwnStiffness) {
  for (const std::string& name : fall::FallTaskNames()) {
    fall::FallWeights w;
    const bool set = fall::SetFallStiffness(w, name, 1234.5);
    EXPECT_EQ(set, name != "lambda") << name;
    const double all[] = {
        w.posture_stiffness,        w.torso_stiffness, w.hand_stiffness, w.hands_distance_stiffness,
        w.knees_distance_stiffness, w.com_stiffness,   w.arm_stiffness,  w.raised_stiffness};
    EXPECT_EQ(std::count(std::begin(all), std::end(all), 1234.5), set ? 1 : 0) << name;
  }
  fall::FallWeights w;
  EXPECT_FALSE(fall::SetFallStiffness(w, "elbow", 1));
}

TEST(FallWeights, EveryTaskNameIsDocumented) {
  // `weight TASK W` in the language reference, and the defaults table in the controller's doc.
  for (const char* doc : {"/docs/scenario-language.md", "/docs/controller.md"}) {
    std::ifstream in(test::SourceDir() + doc);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ASSERT_FALSE(text.empty()) << doc;
    for (const std::string& name : fall::FallTaskNames())
      EXPECT_NE(text.find("`" + name + "`"), std::string::npos) << doc << ": " << name;
  }
}

}  // namespace
}  // namespace ukemi
