// The armature patch (engine/simbody/armature.patch) inside Simbody: every operator that forms
// or uses the mass matrix agrees — M from calcM, M·a from multiplyByM, M⁻¹ from the
// articulated-body pass, inverse dynamics, forward dynamics and the kinetic energy. Built as
// C++17 against ukemi's Release Simbody only (Simbody's headers are not C++20-clean).
#include <Simbody.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace SimTK;

/// A floating base with a branched tree of pins and a slider, every joint geared.
struct Tree {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  std::vector<MobilizedBody> joints;
  std::vector<Real> armature;

  explicit Tree(Real armature_scale) {
    Force::UniformGravity(forces, matter, Vec3(0.3, -0.2, -9.81));
    auto body = [](Real m, Vec3 com, Vec3 diag) {
      return Body::Rigid(MassProperties(m, com, UnitInertia(diag).shiftFromCentroid(-com) * m));
    };
    MobilizedBody::Free base(matter.updGround(), Transform(), body(5, Vec3(0.01, 0, 0.02), Vec3(0.05, 0.04, 0.03)),
                             Transform());
    MobilizedBody::Pin a(base, Transform(Rotation(0.3, XAxis), Vec3(0, 0.1, -0.1)),
                         body(2, Vec3(0, 0, -0.2), Vec3(0.01, 0.012, 0.003)), Transform());
    MobilizedBody::Pin b(a, Transform(Rotation(-0.5, YAxis), Vec3(0, 0, -0.4)),
                         body(1.5, Vec3(0.02, 0, -0.18), Vec3(0.008, 0.009, 0.002)), Transform());
    MobilizedBody::Pin c(base, Transform(Rotation(1.1, ZAxis), Vec3(0, -0.1, 0.2)),
                         body(0.2, Vec3(0.05, 0, 0), Vec3(1e-4, 2e-4, 2e-4)), Transform());
    MobilizedBody::Slider d(c, Transform(Vec3(0.1, 0, 0)), body(0.1, Vec3(0, 0, 0), Vec3(1e-4, 1e-4, 1e-4)),
                            Transform());
    joints = {a, b, c, d};
    armature = {0.19 * armature_scale, 0.13 * armature_scale, 0.09 * armature_scale,
                2.0 * armature_scale};
    for (size_t i = 0; i < joints.size(); ++i)
      matter.updMobilizedBody(joints[i].getMobilizedBodyIndex()).setArmature(0, armature[i]);
    system.realizeTopology();
  }

  State MovingState() const {
    State s = system.getDefaultState();
    Random::Uniform random(-1, 1);
    random.setSeed(7);
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = random.getValue();
    matter.getMobilizedBody(MobilizedBodyIndex(1)).setQToFitTransform(
        s, Transform(Rotation(0.4, XAxis), Vec3(0.1, 0.2, 1.0)));
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = random.getValue();
    system.realize(s, Stage::Acceleration);
    return s;
  }
};

double MaxAbs(const Matrix& m) {
  double x = 0;
  for (int r = 0; r < m.nrow(); ++r)
    for (int c = 0; c < m.ncol(); ++c) x = std::max(x, std::abs(m(r, c)));
  return x;
}

TEST(ArmaturePatch, MassMatrixGainsTheArmatureOnItsDiagonalOnly) {
  const Tree bare(0), geared(1);
  const State s0 = bare.MovingState(), s1 = geared.MovingState();
  Matrix M0, M1;
  bare.matter.calcM(s0, M0);
  geared.matter.calcM(s1, M1);
  Matrix expected = M0;
  for (size_t i = 0; i < geared.joints.size(); ++i) {
    const int u = geared.joints[i].getFirstUIndex(s1);
    expected(u, u) += geared.armature[i];
  }
  EXPECT_LT(MaxAbs(M1 - expected), 1e-12 * MaxAbs(M1));
  for (size_t i = 0; i < geared.joints.size(); ++i)
    EXPECT_EQ(geared.joints[i].getArmature(0), geared.armature[i]);
}

TEST(ArmaturePatch, OperatorsAgreeWithTheAssembledMatrix) {
  const Tree tree(1);
  const State s = tree.MovingState();
  Matrix M, MInv;
  tree.matter.calcM(s, M);
  tree.matter.calcMInv(s, MInv);
  const int n = s.getNU();
  Vector a(n);
  for (int i = 0; i < n; ++i) a[i] = std::sin(1.0 + i);
  Vector Ma, back;
  tree.matter.multiplyByM(s, a, Ma);
  EXPECT_LT(MaxAbs(Matrix(Ma - M * a)), 1e-12 * MaxAbs(Matrix(Ma)));
  tree.matter.multiplyByMInv(s, Ma, back);
  EXPECT_LT(MaxAbs(Matrix(back - a)), 1e-10);
  Matrix identity(n, n, 0.0);
  for (int i = 0; i < n; ++i) identity(i, i) = 1;
  EXPECT_LT(MaxAbs(MInv * M - identity), 1e-10);
}

TEST(ArmaturePatch, ForwardAndInverseDynamicsAgree) {
  // Forward dynamics gives u̇ from the applied forces; inverse dynamics of that u̇ must leave no
  // residual (Simbody's residual is M u̇ + c − f, with M now including the armature).
  const Tree tree(1);
  const State s = tree.MovingState();
  const Vector& udot = s.getUDot();
  Vector residual;
  tree.matter.calcResidualForceIgnoringConstraints(
      s, tree.system.getMobilityForces(s, Stage::Dynamics),
      tree.system.getRigidBodyForces(s, Stage::Dynamics), udot, residual);
  EXPECT_LT(MaxAbs(Matrix(residual)), 1e-10);
  // And the armature's share of the joint equation is A·u̇.
  const Tree bare(0);
  State s0 = bare.MovingState();
  Vector residual0;
  bare.matter.calcResidualForceIgnoringConstraints(
      s0, bare.system.getMobilityForces(s0, Stage::Dynamics),
      bare.system.getRigidBodyForces(s0, Stage::Dynamics), udot, residual0);
  for (size_t i = 0; i < tree.joints.size(); ++i) {
    const int u = tree.joints[i].getFirstUIndex(s);
    EXPECT_NEAR(residual[u] - residual0[u], tree.armature[i] * udot[u], 1e-10);
  }
}

TEST(ArmaturePatch, KineticEnergyIsHalfUTransposeMU) {
  const Tree tree(1);
  const State s = tree.MovingState();
  Matrix M;
  tree.matter.calcM(s, M);
  const Vector& u = s.getU();
  const double expected = 0.5 * (~u * (M * u));
  EXPECT_NEAR(tree.matter.calcKineticEnergy(s), expected, 1e-12 * expected);
}

TEST(ArmaturePatch, NegativeArmatureIsRefused) {
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  MobilizedBody::Pin pin(matter.updGround(), Transform(), Body::Rigid(MassProperties(1, Vec3(0), UnitInertia(1))),
                         Transform());
  EXPECT_THROW(pin.setArmature(0, -1.0), std::exception);
  EXPECT_THROW(pin.setArmature(6, 1.0), std::exception);
}

}  // namespace
