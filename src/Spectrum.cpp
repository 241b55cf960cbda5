#include "wrisees/Spectrum.h"

#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace wrisees {

namespace {
std::vector<std::complex<double>> forward(const std::vector<double>& x) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> X;
  fft.fwd(X, x);  // the full n coefficients (Eigen fills the mirrored half for real input)
  return X;
}
}  // namespace

std::vector<std::complex<double>> dftCoefficients(const std::vector<double>& x, int kmax) {
  const int n = static_cast<int>(x.size());
  if (n == 0) throw std::invalid_argument("the record is empty");
  if (kmax < 0 || kmax >= n) throw std::invalid_argument("kmax must be in [0, n)");
  std::vector<std::complex<double>> X = forward(x);
  X.resize(static_cast<std::size_t>(kmax) + 1);
  return X;
}

std::vector<double> lowPassTruncated(const std::vector<double>& x, double dt, double fc) {
  const int n = static_cast<int>(x.size());
  if (n == 0) throw std::invalid_argument("the record is empty");
  if (!(dt > 0) || !(fc >= 0)) throw std::invalid_argument("dt must be > 0 and fc >= 0");
  const int K = static_cast<int>(std::floor(fc * n * dt));
  if (2 * K >= n) throw std::invalid_argument("fc must be below the Nyquist frequency 1/(2 dt)");
  std::vector<std::complex<double>> X = forward(x), Y(static_cast<std::size_t>(n), 0.0);
  Y[0] = X[0];
  for (int k = 1; k <= K; ++k) {
    Y[k] = X[k];
    Y[n - k] = std::conj(X[k]);
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> y;
  fft.inv(y, Y);  // Eigen's inverse includes the 1/n
  std::vector<double> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[i] = y[i].real();
  return out;
}

}  // namespace wrisees
