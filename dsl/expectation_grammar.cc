#include "dsl/expectation_grammar.h"

#include <set>

namespace ukemi {

namespace {

using Piece = ExpectationPiece;

/// Pattern words: literal words and punctuation; $L / $L2 a limit of `dims`; $B a body;
/// $S a set of bodies.
ExpectationForm Form(ExpectationKind kind, std::string_view syntax, std::string_view pattern,
                     Dimension unit, bool needs_fall_detection) {
  ExpectationForm f{kind, syntax, {}, unit, needs_fall_detection};
  const Dimensions dims = Dim(unit);  // kNone: a plain number.
  while (!pattern.empty()) {
    const size_t sp = pattern.find(' ');
    const std::string_view w = pattern.substr(0, sp);
    Piece p;
    if (w == "$L") {
      p = {Piece::Kind::kLimit, w, dims};
    } else if (w == "$L2") {
      p = {Piece::Kind::kLimit2, w, dims};
    } else if (w == "$B") {
      p = {Piece::Kind::kBody, w, 0};
    } else if (w == "$S") {
      p = {Piece::Kind::kBodies, w, 0};
    } else if (w.size() == 1 && !(w[0] >= 'a' && w[0] <= 'z')) {
      p = {Piece::Kind::kPunct, w, 0};
    } else {
      p = {Piece::Kind::kWord, w, 0};
    }
    f.pieces.push_back(p);
    if (sp == std::string_view::npos) break;
    pattern.remove_prefix(sp + 1);
  }
  return f;
}

std::vector<ExpectationForm> MakeForms() {
  using K = ExpectationKind;
  using D = Dimension;
  return {
      Form(K::kNoJointLimitHit, "no joint limit hit", "no joint limit hit", D::kNone, false),
      Form(K::kImuPeakBelow, "imu peak < 8 g", "imu peak < $L", D::kAcceleration, false),
      Form(K::kTorquesWithinLimits, "torques within limits", "torques within limits", D::kNone,
           false),
      Form(K::kFallDetectedWithin, "fall detected within 0.6 s", "fall detected within $L",
           D::kDuration, true),
      Form(K::kNoFallDetected, "no fall detected", "no fall detected", D::kNone, true),
      Form(K::kFirstContactOn, "first contact on {R_foot, L_foot}", "first contact on $S", D::kNone,
           false),
      Form(K::kAtRestBy, "at rest by 3 s", "at rest by $L", D::kDuration, false),
      Form(K::kAtRestAfterImpact, "at rest within 2 s of impact", "at rest within $L of impact",
           D::kDuration, false),
      Form(K::kAtRestAfterLastImpact, "at rest within 1.5 s of last impact",
           "at rest within $L of last impact", D::kDuration, false),
      Form(K::kNoFallSingularity, "no fall singularity at impact", "no fall singularity at impact",
           D::kNone, true),
      Form(K::kMaxContactForceBelow, "max contact force on R_hand < 400 N",
           "max contact force on $B < $L", D::kForce, false),
      Form(K::kComHeightAboveAtEnd, "com height > 0.3 m at end", "com height > $L at end",
           D::kLength, false),
      Form(K::kComRiseBelow, "com rise < 3 cm after last impact", "com rise < $L after last impact",
           D::kLength, false),
      Form(K::kFirstImpactWithin, "first impact within [0.44 s, 0.46 s]",
           "first impact within [ $L , $L2 ]", D::kDuration, false),
      Form(K::kHandsLandNearBip, "hands land within 5 cm of bip", "hands land within $L of bip",
           D::kLength, true),
      Form(K::kKChatterBelow, "k chatter < 3", "k chatter < $L", D::kNone, false),
      Form(K::kQpFailuresBelow, "qp failures < 1 %", "qp failures < $L", D::kFraction, false),
  };
}

}  // namespace

const std::vector<ExpectationForm>& ExpectationForms() {
  static const std::vector<ExpectationForm> kForms = MakeForms();
  return kForms;
}

bool IsExpectationWord(std::string_view word) {
  static const std::set<std::string_view, std::less<>> kWords = [] {
    std::set<std::string_view, std::less<>> w;
    for (const ExpectationForm& f : ExpectationForms())
      for (const Piece& p : f.pieces)
        if (p.kind == Piece::Kind::kWord) w.insert(p.text);
    return w;
  }();
  return kWords.count(word) > 0;
}

}  // namespace ukemi
