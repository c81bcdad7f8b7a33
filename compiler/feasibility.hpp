// The feasibility checks of a laid-out drive: what lowering (lower.cpp) has
// computed is read, never changed, and what cannot work or will end a run
// is said where the drive file declares it — pulleys that overlap (E600), a
// span through a pulley (E602), a small wrap (W604), a strut without a lever
// (E605), a spring pulling the pulley out of the belt (W606), contacts the
// stops allow (W607, W609), a rig the arm cannot follow or that drives it
// past its stops (E605, W608), a tensioner no rig tests, a drive too stiff
// for an explicit integrator (W610, E611). lowerModel runs them between its
// steps, each on the part of the model that is complete by then.
#pragma once

#include "compiler/diagnostics.hpp"
#include "compiler/ir.hpp"

namespace beltc {

class Feasibility {
 public:
  Feasibility(const ir::Model& model, Diagnostics& diagnostics)
      : m_(model), diagnostics_(diagnostics) {}

  // Before the layout: no two pulleys overlap.
  void overlaps();
  // The laid-out spans: none runs through a pulley, every wrap is large enough.
  void spans();
  // A tensioner whose sense into the belt (and strut length) is known: its
  // spring or strut turns the arm, into the belt.
  void spring(const ir::Tensioner& t);
  // A tensioner whose contacts are known: what its stops allow the arm to
  // bring together.
  void withinStops(const ir::Tensioner& t);
  // A rig's axis: the arm can follow it to every amplitude, within the
  // stops. False if it cannot follow it.
  bool rigAxis(const ir::Rig& rig);
  // In a file of rigs alone: every tensioner is tested by a rig.
  void untested();
  // With the state laid out: an explicit integrator can resolve the fastest
  // motion within the run's steps.
  void stiffness();

 private:
  struct AngleRange;
  void warnWithinStops(Code code, const ir::Tensioner& t, const std::string& what,
                       const AngleRange& range, const std::string& consequence,
                       const ir::Pulley& other);
  void contactWithinStops(const ir::Tensioner& t, const ir::Pulley& own, const ir::Pulley& other);
  void armsMeetWithinStops(const ir::Tensioner& t, const ir::Pulley& own, const ir::Tensioner& u,
                           const ir::Pulley& other);
  void spansWithinStops(const ir::Tensioner& t);
  void rigWithinStops(const ir::Rig& rig, const ir::Tensioner& t);

  const ir::Model& m_;
  Diagnostics& diagnostics_;
};

}  // namespace beltc
