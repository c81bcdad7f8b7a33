#include "design/design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/format.hpp"
#include "beltc/runtime/span.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/layout.hpp"
#include "design/equilibrium.hpp"
#include "interpreter/interpreted_model.hpp"

namespace beltc::design {

namespace {

using layout::point;

// The model's outputs at the equilibrium, by column name (SI values).
class Outputs {
 public:
  Outputs(const std::vector<rt::OutputColumn>& columns, const std::vector<double>& values) {
    for (std::size_t i = 0; i < columns.size(); ++i) values_[columns[i].name] = values[i];
  }
  // A span's or a pulley's column; that the model has none is a bug.
  double operator()(const std::string& name) const {
    const auto at = values_.find(name);
    if (at == values_.end()) throw std::logic_error("the model has no output column " + name);
    return at->second;
  }

 private:
  std::map<std::string, double> values_;
};

// The pulleys' centres with the arms at their equilibrium angles.
std::vector<rt::Point> centresAt(const ir::Model& m, const Eigen::VectorXd& y) {
  std::vector<rt::Point> centres = layout::nominalCentres(m);
  for (const ir::Tensioner& t : m.tensioners)
    centres[static_cast<std::size_t>(t.pulley)] =
        layout::armCentre(t, t.nominalAngle + y[t.coordinate]);
  return centres;
}

void layOut(const ir::Model& m, const Eigen::VectorXd& y, const Outputs& out,
            OperatingPointDesign& p) {
  const std::vector<rt::Point> centres = centresAt(m, y);
  std::vector<rt::Tangent<double>> tangents;
  if (!layout::spanTangents(m, m.loopSense, centres, tangents)) {
    p.problems.push_back(
        "at the equilibrium a span has no common tangent (a pulley lies in "
        "another's reach)");
    return;
  }
  p.beltLength = layout::beltLength(m, m.loopSense, tangents);
  const std::size_t n = m.route.size();
  for (std::size_t k = 0; k < n; ++k) {
    const ir::Span& s = m.spans[k];
    SpanDesign d;
    d.name = s.name;
    d.length = tangents[k].length;
    std::tie(d.leavePoint, d.arrivePoint) =
        layout::spanEnds(m, m.loopSense, centres, k, tangents[k]);
    d.tension = out(s.name + ".force");
    d.tensionLessCentrifugal = d.tension - p.centrifugal;
    if (!(d.tension > 0))
      p.problems.push_back("span " + s.name +
                           " is slack: the installation tension is too low for the loads");
    p.spans.push_back(std::move(d));
  }
  for (std::size_t k = 0; k < n; ++k) {
    const ir::Pulley& pulley = m.pulleys[static_cast<std::size_t>(m.route[k])];
    PulleyDesign d;
    d.name = pulley.name;
    d.center = centres[static_cast<std::size_t>(m.route[k])];
    d.wrap = layout::wrapAt(m, m.loopSense, tangents, k);
    d.hubLoad = out(pulley.name + ".hub_load");
    d.hubDirection = out(pulley.name + ".hub_load_direction");
    const double arriving = p.spans[(k + n - 1) % n].tension, leaving = p.spans[k].tension;
    const double tight = std::max(arriving, leaving), slack = std::min(arriving, leaving);
    d.effectiveTension = tight - slack;
    // Eq. (13), the capstan law (span.hpp).
    d.requiredRatio = rt::tensionRatioNeeded(tight, slack, p.centrifugal);
    // Its own coefficient, or the belt's for its side (slip::resolved).
    d.friction = pulley.slipFriction;
    if (d.friction > 0) {
      d.capstanLimit = rt::capstanLimit(d.friction, d.wrap);
      d.slipMargin = rt::slipMargin(arriving, leaving, p.centrifugal, d.friction, d.wrap);
      const double passable = rt::passableEffectiveTension(slack, p.centrifugal, *d.capstanLimit);
      d.torqueMargin = d.effectiveTension > 0 ? passable / d.effectiveTension
                                              : std::numeric_limits<double>::infinity();
      if (*d.slipMargin < 1)
        p.problems.push_back(
            "pulley " + pulley.name + " slips: it needs a tension ratio of " +
            (std::isfinite(d.requiredRatio) ? rt::formatShort(d.requiredRatio, 4)
                                            : std::string("infinity (its slack side carries "
                                                          "no more than m'v^2)")) +
            " where the capstan law allows e^(μβ) = " + rt::formatShort(*d.capstanLimit, 4) +
            " (μ = " + rt::formatShort(d.friction, 3) + ", wrap " +
            rt::formatShort(d.wrap / kDegree, 4) + " deg)");
    }
    p.pulleys.push_back(std::move(d));
  }
  for (const ir::Tensioner& t : m.tensioners) {
    TensionerDesign d;
    d.name = t.name;
    d.hydraulic = t.hydraulic();
    d.angle = t.nominalAngle + y[t.coordinate];
    d.center = centres[static_cast<std::size_t>(t.pulley)];
    if (t.stops) {
      d.toFreeArm = t.intoBelt * (layout::freeArmStop(t) - d.angle);
      d.toLoadStop = t.intoBelt * (d.angle - layout::loadStop(t));
    }
    if (const ir::TorsionSpring* spring = t.spring()) {
      d.springTorque = t.intoBelt * rt::springTorque(spring->torque, spring->rate, t.intoBelt,
                                                     d.angle, t.nominalAngle);
    } else if (const ir::HydraulicStrut* strut = t.strut()) {
      const rt::StrutGeometry g =
          rt::strutGeometry(point(t.pivot), strut->attachment, d.angle, point(strut->anchor));
      d.strutForce = rt::strutSpringForce(
          {strut->preload, strut->rate, strut->length, strut->oilStiffness, strut->oilDamping},
          g.length);
      d.springTorque = t.intoBelt * d.strutForce * g.lengthPerAngle;
    }
    d.takeUp = t.intoBelt * layout::takeUp(m, t, d.angle, centres);
    p.tensioners.push_back(std::move(d));
  }
}

OperatingPointDesign designAt(const ir::Model& m, interp::InterpretedModel& model,
                              const ir::Analysis& analysis, double crankSpeed) {
  OperatingPointDesign p;
  p.analysis = analysis.name;
  p.crankSpeed = crankSpeed;
  p.uniformCrank = analysis.uniformCrank;
  p.beltSpeed = m.pulleys[static_cast<std::size_t>(m.crank)].radius * crankSpeed;
  p.centrifugal = m.belt.massPerLength * p.beltSpeed * p.beltSpeed;
  const Equilibrium e = equilibriumAt(model, analysis, crankSpeed);
  p.solved = e.solved;
  if (!e.feasible) p.problems.push_back(e.message);
  if (!p.solved) return p;
  // The outputs as the equilibrium has them: the crank held, the rates zero.
  const std::vector<double> values = inStaticModel(model, e.y, [&] {
    std::vector<double> v(model.outputColumns().size());
    model.outputs(0.0, e.y, v.data());
    return v;
  });
  layOut(m, e.y, Outputs(model.outputColumns(), values), p);
  return p;
}

}  // namespace

bool DriveDesign::closes() const {
  return std::all_of(points.begin(), points.end(),
                     [](const OperatingPointDesign& p) { return p.closes(); });
}

DriveDesign designOf(const ir::Model& m) {
  DriveDesign design;
  design.name = m.name;
  design.sourceFile = m.sourceFile;
  design.sourceHash = m.sourceHash;
  design.beltName = m.belt.name;
  design.friction = m.belt.friction;
  design.backFriction = m.belt.backFriction;
  design.pitchOffset = m.belt.pitchOffset;
  design.nominalLength = m.belt.length;
  design.freeLength =
      m.belt.freeLength > 0 ? m.belt.freeLength : layout::freeLength(m, m.belt.tension);
  interp::InterpretedModel model(m);
  for (const ir::Analysis& a : m.analyses)
    for (const double speed : a.speeds) design.points.push_back(designAt(m, model, a, speed));
  return design;
}

}  // namespace beltc::design
