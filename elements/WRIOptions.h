// The options of one WRI element, free of any interpreter or FE-framework type, so that the
// wrisees command and an OpenSees plugin fill the same struct through the same parser.
#pragma once
#include <memory>
#include <string>

#include "wri/bpts/BPNetwork.h"
#include "wri/bpts/BPTraining.h"
#include "wri/contact/ContactKernel.h"

namespace wrisees {

/// The tangent the element assembles (-tangent; docs/wri-element.md §BPTS): the kernel's
/// consistent tangent, a central or forward perturbation tangent, the BP network's (BP), or
/// the kernel's until a network is trained in the run (Auto). The policy is WRIContact's.
enum class WRITangent { CTS, Perturb, PerturbForward, BP, Auto };
enum class WRIConnect { Window, Segments, All };

struct WRIOptions {
  wri::ContactSetup setup;
  WRITangent tangent = WRITangent::CTS;
  /// BP and Auto: the kernel tangent they fall back to, record with and use in static stages
  /// (-reference, default CTS).
  wri::TangentMode reference = wri::TangentMode::CTS;
  bool usesNetwork() const { return tangent == WRITangent::BP || tangent == WRITangent::Auto; }
  /// The kernel's tangent mode whenever the kernel forms the tangent.
  wri::TangentMode kernelMode() const {
    switch (tangent) {
      case WRITangent::CTS: return wri::TangentMode::CTS;
      case WRITangent::Perturb: return wri::TangentMode::PerturbCentral;
      case WRITangent::PerturbForward: return wri::TangentMode::PerturbForward;
      default: return reference;
    }
  }
  double perturbStep = 0.0;  ///< 0: the kernel's step rule
  bool railOffsetGiven = false;
  double railOffset = 0.0;   ///< rail-profile origin offset from the nominal position [m]
  bool standardGauge = false;  ///< nominal lateral position from the gauge rule (S1002/UIC60 style)
  /// Vertical datum: the wheel node's reference position is where the wheel just touches the
  /// rail (-datum contact, default), or the node coordinates are taken as they are (-datum nodes).
  bool seatOnRail = true;
  /// -staticCreep rolling: static analyses have steady-rolling creep forces (from -v and the
  /// nodes' velocities as they stand) instead of none (docs/wri-element.md, "Static stages").
  bool staticRolling = false;
  std::string recordFile;      ///< BPTS samples at every tangent evaluation (empty: off)
  std::shared_ptr<const wri::BPNetwork> bp;  ///< -tangent BP: the network (-bp file)
  /// -damping exact (BP / auto): the damping blocks come from the kernel's creep-law derivative
  /// (exact, docs/contact-theory.md §4.1), the network gives the stiffness only.
  bool exactDamping = false;
  /// Train-then-switch (-tangent auto): record in memory with the reference tangent for
  /// `trainAfter` transient steps, train, then continue with the BPTS.
  int trainAfter = 0;
  std::string bpOut;  ///< auto: where the trained network is written (empty: not written)
  int trainInputs = 36;
  wri::BPNetwork::TrainOptions train;
  /// Fallback to the reference tangent: -1 off; 0 redo a step that fails; n > 0 also
  /// abandon (and redo) a step after n BP tangent formations.
  int fallbackIter = -1;
  /// OpenSees plugin only (docs/opensees-plugin.md §4): `segments` (default: every OpenSees system
  /// assembles it) is one element per rail segment; `window` one element over the wheel and a
  /// window of rail segments around the contact, moved between steps (needs a system that can be
  /// rebuilt, e.g. the plugin's WRIUmfPack, not OpenSees' UmfPack); `all` one element over every rail node (the naive layout,
  /// kept to measure it). wrisees assembles only the active segment: it accepts window and
  /// segments (the same numbers) and rejects `all`.
  WRIConnect connect = WRIConnect::Segments;
  /// -window n: rail segments the window layout spans at least (the contact's own, one behind
  /// and the look-ahead); OpenSees rebuilds its system each time the window moves.
  int windowSegments = 8;
};

}  // namespace wrisees
