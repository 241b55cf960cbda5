#include "wrisees/TimeSeries.h"

#include <cmath>

namespace wrisees {

std::unique_ptr<TimeSeries> ConstantSeries::copy() const {
  return std::make_unique<ConstantSeries>(*this);
}
std::unique_ptr<TimeSeries> LinearSeries::copy() const {
  return std::make_unique<LinearSeries>(*this);
}

double TrigSeries::factor(double t) const {
  if (!(t >= t0_ && t <= t1_)) return 0.0;
  const double twoPi = 4.0 * std::asin(1.0);
  const double phi = shift_ - T_ / twoPi * std::asin(z_ / c_);
  return c_ * std::sin(twoPi * (t - t0_) / T_ + phi) + z_;
}

std::unique_ptr<TimeSeries> TrigSeries::copy() const { return std::make_unique<TrigSeries>(*this); }

PathSeriesUniform::PathSeriesUniform(int tag, double dt, std::vector<double> values, double c,
                                     bool useLast, double t0)
    : TimeSeries(tag), dt_(dt), v_(std::move(values)), c_(c), useLast_(useLast), t0_(t0) {}

double PathSeriesUniform::factor(double t) const {
  if (t < t0_ || v_.empty()) return 0.0;
  double incr = (t - t0_) / dt_;
  long long k1 = static_cast<long long>(std::floor(incr));
  long long k2 = k1 + 1;
  long long n = static_cast<long long>(v_.size());
  // As OpenSees: at and after the last sample the value is zero unless useLast.
  if (k2 >= n) return useLast_ ? c_ * v_.back() : 0.0;
  return c_ * (v_[k1] + (v_[k2] - v_[k1]) * (incr - static_cast<double>(k1)));
}

std::unique_ptr<TimeSeries> PathSeriesUniform::copy() const {
  return std::make_unique<PathSeriesUniform>(*this);
}

PathSeriesTimed::PathSeriesTimed(int tag, std::vector<double> times, std::vector<double> values,
                                 double c, bool useLast)
    : TimeSeries(tag), t_(std::move(times)), v_(std::move(values)), c_(c), useLast_(useLast) {}

double PathSeriesTimed::factor(double t) const {
  const std::size_t n = t_.size();
  if (n == 0) return 0.0;
  if (t < t_.front()) return 0.0;
  if (t > t_.back()) return useLast_ ? c_ * v_.back() : 0.0;
  if (n == 1) return c_ * v_[0];
  // Interval k with t_[k] <= t <= t_[k+1], searched from the last hit.
  std::size_t k = last_ < n - 1 ? last_ : n - 2;
  while (k > 0 && t < t_[k]) --k;
  while (k < n - 2 && t > t_[k + 1]) ++k;
  last_ = k;
  if (t == t_[k]) return c_ * v_[k];
  double w = (t - t_[k]) / (t_[k + 1] - t_[k]);
  return c_ * (v_[k] + (v_[k + 1] - v_[k]) * w);
}

std::unique_ptr<TimeSeries> PathSeriesTimed::copy() const {
  return std::make_unique<PathSeriesTimed>(*this);
}

}  // namespace wrisees
