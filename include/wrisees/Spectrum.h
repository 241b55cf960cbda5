// Spectra of sampled records for the report scripts (docs/safety.md): the discrete Fourier
// coefficients of a record and its low-pass by truncating them, by FFT (Eigen's FFT module).
#pragma once
#include <complex>
#include <vector>

namespace wrisees {

/// X_k = Σ_i x_i e^{−2πi k i / n} for k = 0 … kmax (kmax < n), the record's own DFT.
std::vector<std::complex<double>> dftCoefficients(const std::vector<double>& x, int kmax);

/// The record with every line above fc removed: x̃_i = X_0/n + Σ_{k=1}^{K} (2/n) Re(X_k e^{2πi k i/n}),
/// K = floor(fc n dt) (no phase shift). Needs K < n/2 (fc below the Nyquist frequency).
std::vector<double> lowPassTruncated(const std::vector<double>& x, double dt, double fc);

}  // namespace wrisees
