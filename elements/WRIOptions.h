// The options of one WRI element, free of any interpreter or FE-framework type, so that the
// wrisees command and an OpenSees plugin fill the same struct through the same parser.
#pragma once
#include <memory>
#include <string>

#include "wri/BPNetwork.h"
#include "wri/BPTraining.h"
#include "wri/ContactKernel.h"

namespace wrisees {

struct WRIOptions {
  wri::ContactSetup setup;
  wri::TangentMode tangent = wri::TangentMode::CTS;
  double perturbStep = 0.0;  ///< 0: the kernel's step rule
  bool railOffsetGiven = false;
  double railOffset = 0.0;   ///< rail-profile origin offset from the nominal position [m]
  bool standardGauge = false;  ///< nominal lateral position from the gauge rule (S1002/UIC60 style)
  /// Vertical datum: the wheel node's reference position is where the wheel just touches the
  /// rail (-datum contact, default), or the node coordinates are taken as they are (-datum nodes).
  bool seatOnRail = true;
  std::string recordFile;      ///< BPTS samples at every tangent evaluation (empty: off)
  bool useBP = false;          ///< BPTS: the network's tangent instead of the CTS
  std::shared_ptr<const wri::BPNetwork> bp;
  /// Train-then-switch (-tangent auto): record in memory with the reference tangent for
  /// `trainAfter` transient steps, train, then continue with the BPTS.
  bool autoBP = false;
  int trainAfter = 0;
  std::string bpOut;  ///< auto: where the trained network is written (empty: not written)
  int trainInputs = 36;
  wri::BPNetwork::TrainOptions train;
  /// Fallback to the reference tangent: -1 off; 0 redo a step that fails; n > 0 also
  /// abandon (and redo) a step after n BP tangent formations.
  int fallbackIter = -1;
  /// OpenSees plugin only: -connect all makes one element over every rail node (the naive
  /// layout, kept to measure it); the default `segments` couples only each segment's nodes.
  /// wrisees assembles only the active segment and rejects `all` (docs/opensees-plugin.md).
  bool connectAll = false;
};

}  // namespace wrisees
