#include "design/design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "beltc/runtime/analysis.hpp"
#include "beltc/runtime/format.hpp"
#include "beltc/runtime/tensioner.hpp"
#include "compiler/layout.hpp"
#include "interpreter/interpreted_model.hpp"

namespace beltc::design {

namespace {

using layout::point;

constexpr double kDegree = std::numbers::pi / 180;

// The model's outputs at the equilibrium, by column name (SI values).
class Outputs {
 public:
  Outputs(const std::vector<rt::OutputColumn>& columns, std::vector<double> values)
      : columns_(columns), values_(std::move(values)) {}
  double operator()(const std::string& name) const {
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (columns_[i].name == name) return values_[i];
    return std::numeric_limits<double>::quiet_NaN();
  }

 private:
  const std::vector<rt::OutputColumn>& columns_;
  std::vector<double> values_;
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
    const ir::Pulley& a = m.pulleys[static_cast<std::size_t>(s.from)];
    const ir::Pulley& b = m.pulleys[static_cast<std::size_t>(s.to)];
    SpanDesign d;
    d.name = s.name;
    d.length = tangents[k].length;
    d.leavePoint = rt::tangentPoint(centres[static_cast<std::size_t>(s.from)],
                                    a.rotationSense * a.radius, tangents[k].direction);
    d.arrivePoint = rt::tangentPoint(centres[static_cast<std::size_t>(s.to)],
                                     b.rotationSense * b.radius, tangents[k].direction);
    d.tension = out(s.name + ".force");
    d.effectiveTension = d.tension - p.centrifugal;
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
    d.pull = tight - slack;
    // Eq. (13): the belt sticks while F_t - m'v^2 <= (F_s - m'v^2) e^{mu beta}.
    d.requiredRatio = slack > p.centrifugal ? (tight - p.centrifugal) / (slack - p.centrifugal)
                                            : std::numeric_limits<double>::infinity();
    if (m.belt.friction > 0) {
      d.capstanLimit = std::exp(m.belt.friction * d.wrap);
      d.slipMargin = *d.capstanLimit / d.requiredRatio;
      if (*d.slipMargin < 1)
        p.problems.push_back(
            "pulley " + pulley.name + " slips: it needs a tension ratio of " +
            (std::isfinite(d.requiredRatio) ? rt::formatShort(d.requiredRatio, 4)
                                            : std::string("infinity (its slack side carries "
                                                          "no more than m'v^2)")) +
            " where the capstan law allows e^(μβ) = " + rt::formatShort(*d.capstanLimit, 4) +
            " (μ = " + rt::formatShort(m.belt.friction, 3) + ", wrap " +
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
      const double freeArm = t.intoBelt > 0 ? t.stops->max : t.stops->min;
      const double loadStop = t.intoBelt > 0 ? t.stops->min : t.stops->max;
      d.toFreeArm = t.intoBelt * (freeArm - d.angle);
      d.toLoadStop = t.intoBelt * (d.angle - loadStop);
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
  model.setOperatingPoint(crankSpeed);
  model.setUniformCrank(analysis.uniformCrank);
  Eigen::VectorXd y(model.stateSize());
  std::string message;
  const bool feasible = rt::staticEquilibrium(model, y, message, &p.solved);
  if (!feasible) p.problems.push_back(message);
  if (!p.solved) return p;
  // The outputs as the equilibrium has them: the crank held, the rates zero.
  model.setStaticMode(true);
  model.resetModes(0.0, y);
  std::vector<double> values(model.outputColumns().size());
  model.outputs(0.0, y, values.data());
  model.setStaticMode(false);
  model.resetModes(0.0, y);
  layOut(m, y, Outputs(model.outputColumns(), std::move(values)), p);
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
  design.pitchOffset = m.belt.pitchOffset;
  design.nominalLength = m.belt.length;
  double spans = 0;
  for (const ir::Span& s : m.spans) spans += s.length;
  // Eq. (6): the spans carry the strain, the wraps none.
  design.freeLength = m.belt.freeLength > 0
                          ? m.belt.freeLength
                          : m.belt.length - m.belt.tension * spans / m.belt.stiffness;
  interp::InterpretedModel model(m);
  for (const ir::Analysis& a : m.analyses)
    for (const double speed : a.speeds) design.points.push_back(designAt(m, model, a, speed));
  return design;
}

}  // namespace beltc::design
