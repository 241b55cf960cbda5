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

}  // namespace wrisees
