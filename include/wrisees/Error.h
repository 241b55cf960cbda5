// Error types of the FE core: input errors (bad model data) and numerical failures.
// The Tcl layer turns both into TCL_ERROR with the message; the core never exits.
#pragma once
#include <stdexcept>
#include <string>

namespace wrisees {

/// Bad model or command data (unknown tag, wrong size, inconsistent options).
struct InputError : std::runtime_error {
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
};

/// A numerical failure (singular system, failed factorisation, NaN).
struct NumericalError : std::runtime_error {
  explicit NumericalError(const std::string& msg) : std::runtime_error(msg) {}
};

/// Thrown by an element when the current step cannot succeed: a diverging iterate left the
/// element's range, or its approximate tangent (the WRI element's BPTS) used up its iteration
/// budget. The analysis treats it as a failed step (OpenSees code -3, state reverted); it first
/// redoes the step with the elements' reference tangent (Element::useReferenceTangent).
struct StepFailure : std::runtime_error {
  explicit StepFailure(const std::string& msg) : std::runtime_error(msg) {}
};

}  // namespace wrisees
