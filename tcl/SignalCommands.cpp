// `signalLowPass` and `signalDFT`: the report scripts' spectra in C++ (include/wrisees/Spectrum.h),
// so a whole crossing's record takes milliseconds instead of the direct sums' minutes in Tcl.
#include "CommandRegistry.h"
#include "Session.h"
#include "wrisees/Spectrum.h"

#include <stdexcept>

namespace wrisees {

namespace {

/// signalLowPass values dt fc → the record without its lines above fc (docs/safety.md).
void cmdSignalLowPass(Session&, Args& a) {
  const std::vector<double> x = a.numberList("values (a list of numbers)");
  const double dt = a.number("dt"), fc = a.number("fc");
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
  std::vector<double> y;
  try {
    y = lowPassTruncated(x, dt, fc);
  } catch (const std::invalid_argument& e) {
    a.fail(e.what());
  }
  Tcl_Obj* res = Tcl_NewListObj(0, nullptr);
  for (double v : y) Tcl_ListObjAppendElement(a.interp(), res, Tcl_NewDoubleObj(v));
  Tcl_SetObjResult(a.interp(), res);
}

/// signalDFT values kmax → {re im} of X_0 … X_kmax.
void cmdSignalDFT(Session&, Args& a) {
  const std::vector<double> x = a.numberList("values (a list of numbers)");
  const int kmax = a.integer("kmax");
  if (a.more()) a.fail("unexpected argument '" + a.peek() + "'");
  std::vector<std::complex<double>> X;
  try {
    X = dftCoefficients(x, kmax);
  } catch (const std::invalid_argument& e) {
    a.fail(e.what());
  }
  Tcl_Obj* res = Tcl_NewListObj(0, nullptr);
  for (const auto& c : X) {
    Tcl_Obj* pair[2] = {Tcl_NewDoubleObj(c.real()), Tcl_NewDoubleObj(c.imag())};
    Tcl_ListObjAppendElement(a.interp(), res, Tcl_NewListObj(2, pair));
  }
  Tcl_SetObjResult(a.interp(), res);
}

}  // namespace

void registerSignalCommands(CommandRegistry& r) {
  r.add("signalLowPass", cmdSignalLowPass);
  r.add("signalDFT", cmdSignalDFT);
}

}  // namespace wrisees
