#pragma once
// The checked syntax tree → Scenario (WorldSpec, ControllerSpec, expectations, VideoSpec), in
// SI. Statements apply in order: a later singular statement overrides the properties it sets.
// Reports what needs the combined values: friction order, wall geometry, overlapping boxes.
#include <string>
#include <string_view>
#include <vector>

#include "dsl/ast.h"
#include "dsl/reporter.h"
#include "dsl/scenario.h"

namespace ukemi {

class ScenarioBuilder {
 public:
  ScenarioBuilder(const Ast& ast, Reporter& reporter) : ast_(ast), reporter_(reporter) {}

  /// `file` is Scenario::file (as given on the command line).
  Scenario Build(const std::string& file);

 private:
  void ApplyRobot(const Statement& s);
  void ApplyJoint(const Statement& s);
  void ApplyGround(const Statement& s);
  void AddSurface(const Statement& s);
  void AddWall(const Statement& s, SurfaceSpec& surface);
  void AddPush(const Statement& s);
  void AddImpulse(const Statement& s);
  void ApplyController(const Statement& s);
  void ApplySimulate(const Statement& s);
  void ApplyCamera(const Statement& s);
  void ApplyVideo(const Statement& s);
  void AddExpectation(const Statement& s);
  /// `material PRESET` first, then the explicit clauses. True if the statement set any.
  bool ApplyMaterial(const Statement& s, Material& m, Eigen::Vector4d* rgba);
  void CheckFriction(const Material& m, const SourceLocation& where);
  void CheckOverlaps();
  RobotNameRef Ref(RobotNameRef::Kind kind, const std::string& name,
                   const SourceLocation& where) const;

  const Ast& ast_;
  Reporter& reporter_;
  Scenario scenario_;
  bool has_ground_ = true;
  SurfaceSpec ground_;
  std::vector<std::string_view> surface_keywords_;  ///< Parallel to world.surfaces.
};

}  // namespace ukemi
