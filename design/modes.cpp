// The linear modes (modes.hpp, docs/modes.md).
#include "design/modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "design/equilibrium.hpp"

namespace beltc::design {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// The engine orders of the crank's excitation: its harmonics', or those of
// a time series' Fourier series over one engine cycle (orders j 2 pi /
// cycle, j = 1 ... up to order 12) whose amplitude is at least 1% of the
// largest. The trapezoidal rule on the series' own samples, closed over the
// cycle.
std::vector<double> excitationOrders(const ir::Model& m) {
  std::vector<double> orders;
  if (m.excitation < 0) return orders;
  const ir::Excitation& e = m.excitations[static_cast<std::size_t>(m.excitation)];
  if (e.kind == ir::Excitation::Kind::Orders) {
    for (const ir::Harmonic& h : e.harmonics) orders.push_back(h.order);
  } else {
    const std::vector<double>& angle = e.series.crankAngle;
    const std::vector<double>& deviation = e.series.deviation;
    const double cycle = m.cycleAngle;
    // Crank revolutions per cycle (2 for a four-stroke): harmonic j is
    // order j / revolutions, exactly.
    const double revolutions = std::round(cycle / kTwoPi);
    const std::size_t count = angle.size();
    std::vector<std::pair<double, double>> amplitudes;  // order, amplitude
    double largest = 0;
    for (int j = 1; j / revolutions <= 12 && count > 1; ++j) {
      const double w = j / revolutions;
      std::complex<double> c = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const double a0 = angle[i], d0 = deviation[i];
        const double a1 = i + 1 < count ? angle[i + 1] : angle[0] + cycle;
        const double d1 = i + 1 < count ? deviation[i + 1] : deviation[0];
        c += 0.5 * (a1 - a0) * (d0 * std::polar(1.0, -w * a0) + d1 * std::polar(1.0, -w * a1));
      }
      const double amplitude = 2 * std::abs(c) / cycle;
      amplitudes.emplace_back(w, amplitude);  // w: the order, rad of phase per crank rad
      largest = std::max(largest, amplitude);
    }
    for (const auto& [order, amplitude] : amplitudes)
      if (amplitude >= 0.01 * largest && amplitude > 0) orders.push_back(order);
  }
  std::sort(orders.begin(), orders.end());
  orders.erase(std::unique(orders.begin(), orders.end()), orders.end());
  return orders;
}

// The eigen-decomposition of the linearised equations restricted to the
// state entries `kept` (the coordinates first, then their rates, then
// internal states): coordinates[i] is the state-layout index of kept[i] for
// i < coordinateCount.
// False (with `why`) if the decomposition fails.
bool modeSetOf(const ir::Model& m, const Eigen::MatrixXd& jacobian, const std::vector<int>& kept,
               std::size_t keptCoordinates, ModeSet& set, std::string& why) {
  const Eigen::Index size = static_cast<Eigen::Index>(kept.size());
  if (size == 0) return true;
  Eigen::MatrixXd a(size, size);
  for (Eigen::Index i = 0; i < size; ++i)
    for (Eigen::Index k = 0; k < size; ++k)
      a(i, k) = jacobian(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(k)]);
  Eigen::EigenSolver<Eigen::MatrixXd> solver(a);
  if (solver.info() != Eigen::Success) {
    why = "the eigenvalue decomposition of the linearised equations did not converge";
    return false;
  }
  const auto& values = solver.eigenvalues();
  const auto& vectors = solver.eigenvectors();
  for (Eigen::Index j = 0; j < size; ++j) {
    const std::complex<double> lambda = values[j];
    const double magnitude = std::abs(lambda);
    // Real (to the rounding of the decomposition, which splits a double
    // real eigenvalue by about sqrt(eps) of it): no oscillation.
    if (std::abs(lambda.imag()) <= 1e-7 * std::max(magnitude, 1e-300)) {
      set.decayRates.push_back(lambda.real());
      continue;
    }
    if (lambda.imag() < 0) continue;  // its conjugate's mode
    Mode mode;
    mode.frequency = magnitude / kTwoPi;
    mode.dampingRatio = -lambda.real() / magnitude;
    // The shape: the coordinates' part of the eigenvector over its largest
    // (that one exactly 1).
    std::size_t largest = 0;
    for (std::size_t i = 0; i < keptCoordinates; ++i)
      if (std::abs(vectors(static_cast<Eigen::Index>(i), j)) >
          std::abs(vectors(static_cast<Eigen::Index>(largest), j)))
        largest = i;
    const std::complex<double> scale = vectors(static_cast<Eigen::Index>(largest), j);
    for (std::size_t i = 0; i < keptCoordinates; ++i) {
      const ir::StateEntry& entry = m.stateLayout[static_cast<std::size_t>(kept[i])];
      const double share = i == largest ? 1.0
                           : scale == 0.0
                               ? 0.0
                               : (vectors(static_cast<Eigen::Index>(i), j) / scale).real();
      mode.shape.push_back({entry.element, entry.coordinate, share});
    }
    set.modes.push_back(std::move(mode));
  }
  std::sort(set.modes.begin(), set.modes.end(),
            [](const Mode& x, const Mode& y) { return x.frequency < y.frequency; });
  std::sort(set.decayRates.begin(), set.decayRates.end());
  return true;
}

// Whether a coordinate is a tensioner arm's angle.
bool isArm(const ir::Model& m, const ir::StateEntry& entry) {
  return std::any_of(m.tensioners.begin(), m.tensioners.end(),
                     [&](const ir::Tensioner& t) { return t.name == entry.element; });
}

OperatingPointModes modesAt(const ir::Model& m, interp::InterpretedModel& model,
                            const ir::Analysis& analysis, double crankSpeed) {
  OperatingPointModes p;
  p.analysis = analysis.name;
  p.crankSpeed = crankSpeed;
  const Equilibrium e = equilibriumAt(model, analysis, crankSpeed);
  // An equilibrium the drive cannot take (an arm beyond its stop, a pulley
  // in another) is none to linearise about.
  p.problem = e.message;
  p.solved = e.solved && e.feasible;
  if (!p.solved) return p;
  // Linearised as the static equilibrium is found (analysis.hpp): mean
  // loads, arms without friction or stops, check valves open, clutches
  // engaged. A slack span carries nothing, and nothing changes that to
  // first order: the modes are those of the drive without it.
  std::string slack;
  const Eigen::MatrixXd j = inStaticModel(model, e.y, [&] {
    slack = rt::slackSpans(model, e.y);
    return model.jacobian(0.0, e.y);
  });
  if (!slack.empty())
    p.problem += (p.problem.empty() ? "" : "; ") +
                 ("slack at the equilibrium: " + slack + " (not in the modes)");
  if (!j.allFinite()) {
    p.solved = false;
    p.problem = "the linearised equations have a derivative that is not finite at the equilibrium";
    return p;
  }
  const int n = model.coordinateCount();
  for (const bool stuck : {false, true}) {
    if (stuck && m.tensioners.empty()) break;
    std::vector<int> coordinates;
    for (int i = 0; i < n; ++i)
      if (!stuck || !isArm(m, m.stateLayout[static_cast<std::size_t>(i)])) coordinates.push_back(i);
    std::vector<int> kept = coordinates;
    for (const int i : coordinates) kept.push_back(n + i);
    // An internal state the linearisation holds still (its row zero: a
    // damper behind an open valve) is left out; others stay.
    for (int i = 2 * n; i < model.stateSize(); ++i)
      if (j.row(i).cwiseAbs().maxCoeff() > 0) kept.push_back(i);
    std::string why;
    if (!modeSetOf(m, j, kept, coordinates.size(), stuck ? p.stuck : p.free, why)) {
      p.solved = false;
      p.problem = why;
      return p;
    }
  }
  return p;
}

}  // namespace

std::vector<int> matchModes(const std::vector<Mode>& modes, const std::vector<Mode>& next) {
  const auto mac = [](const Mode& a, const Mode& b) {
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t i = 0; i < a.shape.size() && i < b.shape.size(); ++i) {
      ab += a.shape[i].amplitude * b.shape[i].amplitude;
      aa += a.shape[i].amplitude * a.shape[i].amplitude;
      bb += b.shape[i].amplitude * b.shape[i].amplitude;
    }
    return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : 0.0;
  };
  struct Pair {
    double mac;
    int from, to;
  };
  std::vector<Pair> pairs;
  for (std::size_t i = 0; i < modes.size(); ++i)
    for (std::size_t j = 0; j < next.size(); ++j)
      pairs.push_back({mac(modes[i], next[j]), static_cast<int>(i), static_cast<int>(j)});
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& x, const Pair& y) { return x.mac > y.mac; });
  std::vector<int> match(modes.size(), -1);
  std::vector<bool> taken(next.size(), false);
  for (const Pair& p : pairs) {
    if (p.mac < 0.8) break;
    if (match[static_cast<std::size_t>(p.from)] >= 0 || taken[static_cast<std::size_t>(p.to)])
      continue;
    match[static_cast<std::size_t>(p.from)] = p.to;
    taken[static_cast<std::size_t>(p.to)] = true;
  }
  return match;
}

namespace {

// Where order k meets the modes of one set over one analysis's points
// (sorted by speed).
void resonancesOf(const std::vector<const OperatingPointModes*>& points, bool stuck, double order,
                  std::vector<Resonance>& out) {
  const auto modesOf = [&](const OperatingPointModes* p) -> const std::vector<Mode>& {
    return stuck ? p->stuck.modes : p->free.modes;
  };
  std::size_t count = 0;
  for (const auto* p : points) count = std::max(count, modesOf(p).size());
  std::vector<std::vector<int>> matches;  // per interval: mode k below is mode matches[k] above
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    matches.push_back(matchModes(modesOf(points[i]), modesOf(points[i + 1])));
  for (std::size_t k = 0; k < count; ++k) {
    const auto excitation = [&](double crankSpeed) { return order * crankSpeed / kTwoPi; };
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const std::vector<Mode>& a = modesOf(points[i]);
      const std::vector<Mode>& b = modesOf(points[i + 1]);
      // The same mode on both sides: followed by its shape (modes that
      // cross, or one that turns overdamped, renumber the others).
      if (k >= a.size() || matches[i][k] < 0) continue;
      const Mode& above = b[static_cast<std::size_t>(matches[i][k])];
      const double n0 = points[i]->crankSpeed, n1 = points[i + 1]->crankSpeed;
      const double g0 = a[k].frequency - excitation(n0), g1 = above.frequency - excitation(n1);
      if (!(g0 > 0 && g1 <= 0) && !(g0 < 0 && g1 >= 0)) continue;
      const double s = g0 / (g0 - g1);
      const double speed = n0 + s * (n1 - n0);
      out.push_back({points[i]->analysis, stuck ? "stuck" : "free", static_cast<int>(k + 1), order,
                     speed, excitation(speed)});
    }
  }
}

}  // namespace

DriveModes modesOf(const ir::Model& m, const std::function<bool(const ir::Analysis&)>& include) {
  DriveModes d;
  d.name = m.name;
  d.sourceFile = m.sourceFile;
  d.sourceHash = m.sourceHash;
  d.orders = excitationOrders(m);
  d.hasTensioners = !m.tensioners.empty();
  interp::InterpretedModel model(m);
  for (const ir::Analysis& a : m.analyses) {
    if (include && !include(a)) continue;
    const std::size_t first = d.points.size();
    for (const double speed : a.speeds) d.points.push_back(modesAt(m, model, a, speed));
    std::vector<const OperatingPointModes*> points;
    for (std::size_t i = first; i < d.points.size(); ++i)
      if (d.points[i].solved) points.push_back(&d.points[i]);
    std::sort(points.begin(), points.end(),
              [](const auto* x, const auto* y) { return x->crankSpeed < y->crankSpeed; });
    if (points.size() < 2 || a.uniformCrank) continue;
    for (const double order : d.orders)
      for (const bool stuck : {false, true})
        if (!stuck || d.hasTensioners) resonancesOf(points, stuck, order, d.resonances);
  }
  return d;
}

}  // namespace beltc::design
