// The chapter-4 preview end to end (polytopes → FDQP → LMPCs → CoM trajectory) on hrp4like
// leaning on a wall inclined 10° (§4.4), and the thread pool it runs on.
#include "controller/preview/preview.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "controller/polytopes/limb_polytope.h"
#include "controller/qp/qp.h"
#include "engine/common/thread_pool.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/test_paths.h"
#include "tests/common/wall_lean.h"

namespace ukemi {
namespace {

TEST(ThreadPool, RunsEveryIndexOnceWithAnyNumberOfThreads) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int round = 0; round < 50; ++round) {
      const int n = 1 + round % 7;
      std::vector<std::atomic<int>> hits(static_cast<size_t>(n));
      pool.Run(n, [&](int i) { hits[static_cast<size_t>(i)]++; });
      for (int i = 0; i < n; ++i) EXPECT_EQ(hits[static_cast<size_t>(i)].load(), 1) << threads;
    }
    pool.Run(0, [](int) { FAIL(); });
  }
}

TEST(ThreadPool, RethrowsATasksExceptionAfterTheOthersRan) {
  for (int threads : {1, 3}) {
    ThreadPool pool(threads);
    std::atomic<int> ran{0};
    EXPECT_THROW(pool.Run(6,
                          [&](int i) {
                            ++ran;
                            if (i == 2) throw std::runtime_error("boom");
                          }),
                 std::runtime_error);
    if (threads > 1) {
      EXPECT_EQ(ran.load(), 6);
    }
    pool.Run(2, [&](int) { ++ran; });  // Still usable.
  }
}

/// hrp4like leaning on a wall inclined 10° (tests/common/wall_lean.h).
class WallPreview : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = std::make_unique<RobotDescription>(LoadUrdf(test::Hrp4likeUrdf()));
    world_ = test::WallLeanWorld(*robot_);
  }
  const RobotModel& model() const { return world_->model(); }
  std::vector<preview::PreviewContact> Contacts() const { return test::WallLeanContacts(model()); }

  preview::PreviewPlan Plan(int threads, const Eigen::Vector3d& v) {
    preview::PreviewSettings s;
    s.threads = threads;
    preview::Preview p(s);
    return p.Plan(model(), Contacts(), model().Com(), v, Eigen::Vector3d(0, 0, -9.81));
  }

  std::unique_ptr<RobotDescription> robot_;
  std::unique_ptr<World> world_;
};

TEST_F(WallPreview, BringsTheMomentumToRestWithinTheHorizon) {
  const Eigen::Vector3d v(0.4, 0.02, -0.15);  // Toward the wall, after the impact.
  const preview::PreviewPlan plan = Plan(1, v);
  ASSERT_TRUE(plan.ok) << plan.failure;
  ASSERT_EQ(plan.contacts.size(), 4u);
  Eigen::Vector3d g_sum = Eigen::Vector3d::Zero(), v_sum = Eigen::Vector3d::Zero();
  for (const preview::PreviewContactPlan& c : plan.contacts) {
    EXPECT_TRUE(c.polytope_ok) << c.name << ": " << c.polytope_status;
    EXPECT_TRUE(c.lmpc.ok()) << c.name;
    g_sum += c.share.gravity;
    v_sum += c.share.velocity;
  }
  // Eq. 4.9: the split adds up to gravity and to the momentum.
  EXPECT_LT((g_sum - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-6);
  EXPECT_LT((v_sum - v).norm(), 1e-6);
  // §4.4, Fig. 4.5: the feet take the vertical part of gravity.
  const double feet_z = plan.contacts[2].share.gravity.z() + plan.contacts[3].share.gravity.z();
  EXPECT_LT(feet_z, 0.9 * -9.81);
  // Eq. 4.31 starts at the real state and ends (nearly) at rest after N T.
  const auto start = plan.trajectory.Sample(0);
  EXPECT_LT((start.s - model().Com()).norm(), 1e-12);
  EXPECT_LT((start.sd - v).norm(), 1e-12);
  EXPECT_NEAR(plan.trajectory.duration(), 15 * 0.015, 1e-12);
  EXPECT_LT(plan.trajectory.Sample(plan.trajectory.duration()).sd.norm(), 0.05 * v.norm());
  EXPECT_GT(plan.total_ms, 0);
}

TEST_F(WallPreview, ThreadsGiveTheSamePlanBitForBit) {
  const Eigen::Vector3d v(0.4, 0.02, -0.15);
  const preview::PreviewPlan serial = Plan(1, v), parallel = Plan(4, v);
  EXPECT_EQ(serial.trajectory.positions(), parallel.trajectory.positions());
  EXPECT_EQ(serial.trajectory.velocities(), parallel.trajectory.velocities());
  EXPECT_EQ(serial.trajectory.accelerations(), parallel.trajectory.accelerations());
  for (size_t i = 0; i < serial.contacts.size(); ++i)
    EXPECT_EQ(serial.contacts[i].lmpc.U, parallel.contacts[i].lmpc.U) << i;
}

TEST_F(WallPreview, HalfspaceFdqpMatchesTheVertexFdqp) {
  // The same FDQP (Eq. 4.16–4.25) on the polytopes' vertices and on their halfspaces: the same
  // optimum (force_distribution.h).
  preview::FdqpInput vin;
  preview::FdqpHalfspaceInput hin;
  vin.mass = hin.mass = model().total_mass();
  const std::vector<Eigen::Vector3d> velocities = {
      Eigen::Vector3d(0.4, 0.02, -0.15), Eigen::Vector3d(0.1, -0.3, 0.2), Eigen::Vector3d::Zero()};
  for (const Eigen::Vector3d& v : velocities) {
    vin.velocity = hin.velocity = v;
    vin.contacts.clear();
    hin.contacts.clear();
    for (const preview::PreviewContact& c : Contacts()) {
      const polytopes::ContactPolytope cp = polytopes::ComputeContactPolytope(
          model(), c.frame, c.point, c.joints, c.normal, c.friction, 4);
      ASSERT_TRUE(cp.ok()) << c.name;
      vin.contacts.push_back({c.name, cp.feasible.vertices});
      hin.contacts.push_back({c.name, cp.feasible.H.G, cp.feasible.H.h});
    }
    for (const std::string& backend : qp::QpBackends()) {
      auto s1 = qp::MakeQpSolver(backend), s2 = qp::MakeQpSolver(backend);
      const preview::FdqpResult a = preview::SolveFdqp(vin, {}, *s1);
      const preview::FdqpResult b = preview::SolveFdqpHalfspaces(hin, {}, *s2);
      ASSERT_TRUE(a.ok() && b.ok()) << backend;
      EXPECT_NEAR(a.k, b.k, 1e-4 * std::max(1.0, a.k)) << backend;
      EXPECT_EQ(a.momentum_split, b.momentum_split);
      // The split itself is not unique (only the regularizations, which differ, pick one):
      // compare Eq. 4.23's cost, which both minimize.
      const auto cost = [](const preview::FdqpResult& r) {
        const preview::FdqpSettings d;
        const auto& c = r.contacts;  // lh, rh, lf, rf
        return d.gravity_balance_weight * (c[3].gravity_force - c[2].gravity_force).squaredNorm() +
               d.momentum_balance_weight *
                   (c[1].momentum_force - c[0].momentum_force).squaredNorm() -
               d.k_weight * r.k;
      };
      EXPECT_NEAR(cost(a), cost(b), 1e-4 * std::max(1.0, std::abs(cost(a)))) << backend;
      // Eq. 4.9 holds for the halfspace form too.
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (const auto& c : b.contacts) g += c.gravity;
      EXPECT_LT((g - Eigen::Vector3d(0, 0, -9.81)).norm(), 1e-7);
    }
  }
}

TEST_F(WallPreview, ABadContactIsLeftOutAndNoContactIsAFailure) {
  std::vector<preview::PreviewContact> contacts = Contacts();
  contacts[0].frame = "no_such_frame";
  preview::Preview p(preview::PreviewSettings{});
  const preview::PreviewPlan plan = p.Plan(
      model(), contacts, model().Com(), Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_FALSE(plan.contacts[0].polytope_ok);
  EXPECT_FALSE(plan.contacts[0].polytope_status.empty());
  EXPECT_TRUE(plan.ok) << plan.failure;  // The three others still plan.
  const preview::PreviewPlan none =
      p.Plan(model(), {}, model().Com(), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_FALSE(none.ok);
  EXPECT_EQ(none.failure, "no contact to plan for");
}

TEST_F(WallPreview, HandsAloneCannotHoldTheRobotAndSaySo) {
  std::vector<preview::PreviewContact> contacts = Contacts();
  contacts.resize(2);  // Only the hands, on the near-vertical wall.
  preview::Preview p(preview::PreviewSettings{});
  const preview::PreviewPlan plan = p.Plan(
      model(), contacts, model().Com(), Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(0, 0, -9.81));
  EXPECT_FALSE(plan.ok);
  EXPECT_NE(plan.failure.find("force distribution"), std::string::npos) << plan.failure;
}

}  // namespace
}  // namespace ukemi
