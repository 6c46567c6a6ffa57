#include "dsl/checker.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "controller/strategies.h"
#include "dsl/expectation_grammar.h"
#include "dsl/suggest.h"

namespace ukemi {

namespace {

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

bool IsSurface(StatementKind k) {
  return k == StatementKind::kBox || k == StatementKind::kTable || k == StatementKind::kPlane ||
         k == StatementKind::kWall || k == StatementKind::kMattress;
}

/// The numbers a value holds, for range checks.
std::vector<double> Numbers(const ValueData& d) {
  if (const double* x = std::get_if<double>(&d)) return {*x};
  if (const Quantity* q = std::get_if<Quantity>(&d)) return {q->si};
  if (const VectorValue* v = std::get_if<VectorValue>(&d)) return v->si;
  if (const Resolution* r = std::get_if<Resolution>(&d))
    return {static_cast<double>(r->width), static_cast<double>(r->height)};
  if (const DetectValue* t = std::get_if<DetectValue>(&d)) return {t->threshold.si};
  if (const WeightValue* w = std::get_if<WeightValue>(&d)) return {w->weight};
  if (const GainsValue* g = std::get_if<GainsValue>(&d)) return {g->K, g->B};
  return {};
}

double Si(const Value& v) {
  const Quantity* q = std::get_if<Quantity>(&v.data);
  return q ? q->si : 0.0;
}

}  // namespace

void Checker::Check(bool cross_checks) {
  for (const Statement& s : ast_.statements) {
    CheckRanges(s);
    if (!s.broken) CheckRequired(s);
  }
  CheckTimeline();
  CheckSurfaceNames();
  CheckStrategy();
  CheckExpectations();
  if (cross_checks) CheckRobot();
}

void Checker::CheckRange(const Value& v, Range range, std::string_view what) {
  const std::vector<double> xs = Numbers(v.data);
  for (double x : xs) {
    if (!std::isfinite(x)) {
      reporter_.Error(v.where, "'" + Text(v) + "' is out of range");
      return;
    }
  }
  bool ok = true;
  std::string rule;
  switch (range) {
    case Range::kAny:
      return;
    case Range::kPositive:
      for (double x : xs) ok = ok && x > 0;
      rule = "must be positive";
      break;
    case Range::kNonNegative:
      for (double x : xs) ok = ok && x >= 0;
      rule = "must not be negative";
      break;
    case Range::kNonZero: {
      double n = 0;
      for (double x : xs) n += x * x;
      ok = n > 0;
      rule = "must not be zero";
      break;
    }
  }
  if (!ok) reporter_.Error(v.where, std::string(what) + " " + rule + ", got '" + Text(v) + "'");
}

void Checker::CheckRanges(const Statement& s) {
  const StatementSpec& spec = SpecOf(s.kind);
  for (const Property& p : s.props) {
    const ClauseSpec* c = FindClause(spec, p.key);
    if (!c) continue;
    CheckRange(p.value, c->value.range, c->value.what);
    if (s.kind == StatementKind::kWall && p.key == "tilt" &&
        std::fabs(Si(p.value)) >= std::numbers::pi / 2 - 1e-12)
      reporter_.Error(p.value.where,
                      "the wall tilt must be between -90 and 90 deg, got '" + Text(p.value) + "'");
  }
}

void Checker::CheckRequired(const Statement& s) {
  const StatementSpec& spec = SpecOf(s.kind);
  std::string missing;
  int count = 0;
  for (std::string_view key : spec.required) {
    if (s.Find(key)) continue;
    const ClauseSpec* c = FindClause(spec, key);
    missing += (count++ ? " and '" : "'") + std::string(c ? c->syntax : key) + "'";
  }
  if (count > 0) {
    reporter_.Error(s.where, "incomplete '" + std::string(spec.keyword) + "': missing " + missing,
                    "syntax: " + std::string(spec.syntax));
  }
  const std::string* joint = s.Get<std::string>("name");
  if (s.kind == StatementKind::kJoint && joint && s.props.size() == 1) {
    reporter_.Error(s.where, "'joint " + *joint + "' sets nothing",
                    "syntax: " + std::string(spec.syntax));
  }
}

double Checker::Duration() const {
  double d = 3.0;
  for (const Statement& s : ast_.statements)
    if (s.kind == StatementKind::kSimulate)
      if (const Property* p = s.Find("duration"); p && Si(p->value) > 0) d = Si(p->value);
  return d;
}

void Checker::CheckTimeline() {
  const double end = Duration();
  const std::string ends = "the simulation ends (" + Seconds(end) + ")";
  const std::string hint = "move it, or lengthen 'simulate'";
  for (const Statement& s : ast_.statements) {
    if (s.kind == StatementKind::kPush) {
      const Property* start = s.Find("start");
      const Property* duration = s.Find("duration");
      if (!start) continue;
      const double t0 = Si(start->value);
      if (t0 > end) {
        reporter_.Error(start->value.where, "push starts at " + Seconds(t0) + ", after " + ends,
                        hint);
      } else if (duration && t0 + Si(duration->value) > end + 1e-9) {
        reporter_.Error(duration->value.where,
                        "push ends at " + Seconds(t0 + Si(duration->value)) + ", after " + ends,
                        "shorten or move the push, or lengthen 'simulate'");
      }
    } else if (s.kind == StatementKind::kSimulate) {
      // The last `record every` (singular statements merge): a period longer than the run
      // records only t = 0, and every metric and expectation would be read off that sample.
      const Property* every = s.Find("record_every");
      if (!every || Si(every->value) <= end) continue;
      bool last = true;
      for (const Statement* t = &s + 1; t != ast_.statements.data() + ast_.statements.size(); ++t)
        if (t->kind == StatementKind::kSimulate && t->Find("record_every")) last = false;
      if (last)
        reporter_.Error(every->value.where,
                        "recording every " + Seconds(Si(every->value)) +
                            " is longer than the simulation (" + Seconds(end) +
                            "): only t = 0 would be recorded",
                        "record more often (the default is every 1 ms), or lengthen 'simulate'");
    } else if (s.kind == StatementKind::kImpulse || s.kind == StatementKind::kSnapshot) {
      const Property* time = s.Find("time");
      if (time && Si(time->value) > end)
        reporter_.Error(time->value.where,
                        std::string(SpecOf(s.kind).keyword) + " at " + Seconds(Si(time->value)) +
                            " comes after " + ends,
                        hint);
    }
  }
}

void Checker::CheckSurfaceNames() {
  std::map<std::string, const Value*> seen;
  for (const Statement& s : ast_.statements) {
    if (!IsSurface(s.kind)) continue;
    const Property* p = s.Find("name");
    if (!p) continue;
    const std::string& name = std::get<std::string>(p->value.data);
    if (name == "ground") {
      reporter_.Error(p->value.where, "the surface name 'ground' is taken by the ground");
      continue;
    }
    const auto [it, fresh] = seen.emplace(name, &p->value);
    if (fresh) continue;
    reporter_.Error(p->value.where, "duplicate surface name '" + name + "'");
    reporter_.Note(it->second->where, "'" + name + "' first defined here");
  }
}

void Checker::CheckStrategy() {
  const std::vector<std::string>& known = KnownStrategies();
  for (const Statement& s : ast_.statements) {
    if (s.kind != StatementKind::kController) continue;
    const Property* p = s.Find("strategy");
    if (!p) continue;
    if (const Property* e = s.Find("external")) {
      reporter_.Error(e->key_where,
                      "a controller is either a strategy or 'external NAME', not both",
                      "drop '" + std::get<std::string>(p->value.data) + "' or the external clause");
      continue;
    }
    const std::string& name = std::get<std::string>(p->value.data);
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    reporter_.Error(p->value.where, "unknown strategy '" + name + "'",
                    NameHint(name, known, "known strategies", 100));
  }
}

void Checker::CheckExpectations() {
  std::string strategy = "none";
  for (const Statement& s : ast_.statements) {
    if (s.kind != StatementKind::kController) continue;
    if (const std::string* name = s.Get<std::string>("strategy"))
      strategy = *name;
    else if (s.Find("external"))
      strategy = "external";  // What an external controller provides is not known here.
  }
  const std::vector<std::string>& known = KnownStrategies();
  const bool strategy_known = std::find(known.begin(), known.end(), strategy) != known.end();
  std::vector<std::string> detecting;
  for (const std::string& k : known)
    if (StrategyDetectsFalls(k)) detecting.push_back(k);
  const double end = Duration();
  for (const Statement& s : ast_.statements) {
    if (!s.expect) continue;
    const ExpectNode& e = *s.expect;
    const ExpectationForm* form = nullptr;
    for (const ExpectationForm& f : ExpectationForms())
      if (f.kind == e.kind) form = &f;
    bool applies = e.strategies.empty();
    for (const NameValue& n : e.strategies) {
      if (std::find(known.begin(), known.end(), n.name) == known.end())
        reporter_.Error(n.where, "unknown strategy '" + n.name + "'", NameHint(n.name, known, "strategies"));
      applies = applies || n.name == strategy;
    }
    if (!applies) continue;  // Checked against its own strategies' runs only.
    if (form && form->needs_fall_detection && strategy_known && !StrategyDetectsFalls(strategy)) {
      reporter_.Error(
          e.where,
          "expectation needs fall detection, which strategy '" + strategy + "' does not provide",
          detecting.empty() ? "no strategy in this build detects falls"
                            : "strategies that detect falls: " + JoinNames(detecting));
    }
    if (e.limit) {
      const double x = Si(*e.limit);
      const bool time = form && form->unit == Dimension::kDuration;
      const bool positive = e.kind != ExpectationKind::kComHeightAboveAtEnd;
      if (!std::isfinite(x)) {
        reporter_.Error(e.limit->where, "'" + Text(*e.limit) + "' is out of range");
      } else if (positive && (time ? x < 0 : x <= 0)) {
        reporter_.Error(e.limit->where, std::string("the limit must be ") +
                                            (time ? "non-negative" : "positive") + ", got '" +
                                            Text(*e.limit) + "'");
      } else if (time && x > end) {
        reporter_.Error(e.limit->where,
                        "expectation time " + Seconds(x) + " is after the simulation ends (" +
                            Seconds(end) + ")",
                        "lengthen 'simulate' or ask for an earlier time");
      }
    }
    if (e.limit && e.limit2 && Si(*e.limit2) < Si(*e.limit)) {
      reporter_.Error(e.limit2->where, "the interval is empty: its upper bound '" +
                                           Text(*e.limit2) + "' is below its lower bound '" +
                                           Text(*e.limit) + "'");
    } else if (e.limit2 && form && form->unit == Dimension::kDuration && Si(*e.limit2) > end &&
               !(e.limit && Si(*e.limit) > end)) {  // A lower bound after the end says it all.
      // An interval that reaches past the end claims times the run never simulates.
      reporter_.Error(e.limit2->where,
                      "the interval ends at " + Seconds(Si(*e.limit2)) +
                          ", after the simulation ends (" + Seconds(end) + ")",
                      "end it by " + Seconds(end) + ", or lengthen 'simulate'");
    }
  }
}

void Checker::CheckRobot() {
  for (const Statement& s : ast_.statements)
    if (s.kind == StatementKind::kRobot && (s.broken || s.Find("urdf"))) return;
  reporter_.Error(SourceLocation{ast_.main_file, 0, 0, 1}, "no robot in the scenario",
                  "add a line 'robot \"FILE.urdf\"'");
}

}  // namespace ukemi
