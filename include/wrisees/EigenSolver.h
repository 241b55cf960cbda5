// Generalised eigenvalues K phi = lambda M phi of the constrained model: the lowest n,
// by Spectra's shift-invert Lanczos (dense reduction for small models). docs/fe-core.md §6.
#pragma once
#include <vector>

namespace wrisees {

class AnalysisModel;

/// Returns lambda = omega^2 ascending; stores M-orthonormal eigenvectors at the nodes.
/// Throws InputError when n exceeds the number of mass-carrying DOFs.
std::vector<double> solveGeneralizedEigen(AnalysisModel& m, int n);

}  // namespace wrisees
