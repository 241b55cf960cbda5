// Time series: the load factor of a pattern as a function of (pseudo-)time.
// Constant, Linear, Trig and Path follow OpenSees 3.8 semantics, see docs/commands.md.
#pragma once
#include <memory>
#include <vector>

namespace wrisees {

class TimeSeries {
 public:
  explicit TimeSeries(int tag) : tag_(tag) {}
  virtual ~TimeSeries() = default;
  int tag() const { return tag_; }
  virtual double factor(double t) const = 0;
  virtual std::unique_ptr<TimeSeries> copy() const = 0;

 private:
  int tag_;
};

class ConstantSeries : public TimeSeries {
 public:
  ConstantSeries(int tag, double c) : TimeSeries(tag), c_(c) {}
  double factor(double) const override { return c_; }
  std::unique_ptr<TimeSeries> copy() const override;

 private:
  double c_;
};

class LinearSeries : public TimeSeries {
 public:
  LinearSeries(int tag, double c) : TimeSeries(tag), c_(c) {}
  double factor(double t) const override { return c_ * t; }
  std::unique_ptr<TimeSeries> copy() const override;

 private:
  double c_;
};

/// c sin(2π (t − t0)/T + φ) + z on [t0, t1], zero outside, with OpenSees' phase
/// φ = shift − T/(2π) asin(z/c) (its formula, T included, so that scripts give its numbers).
class TrigSeries : public TimeSeries {
 public:
  TrigSeries(int tag, double t0, double t1, double period, double shift, double c, double zeroShift)
      : TimeSeries(tag), t0_(t0), t1_(t1), T_(period), shift_(shift), c_(c), z_(zeroShift) {}
  double factor(double t) const override;
  std::unique_ptr<TimeSeries> copy() const override;

 private:
  double t0_, t1_, T_, shift_, c_, z_;
};

/// Uniform samples v_k at t0 + k*dt. Zero before t0 and from the last sample on,
/// or the last value with useLast (OpenSees PathSeries).
class PathSeriesUniform : public TimeSeries {
 public:
  PathSeriesUniform(int tag, double dt, std::vector<double> values, double c, bool useLast,
                    double t0);
  double factor(double t) const override;
  std::unique_ptr<TimeSeries> copy() const override;

 private:
  double dt_;
  std::vector<double> v_;
  double c_;
  bool useLast_;
  double t0_;
};

/// Arbitrary increasing times (OpenSees PathTimeSeries): zero outside [t_first, t_last],
/// or the last value after the end with useLast (only for the -file form).
class PathSeriesTimed : public TimeSeries {
 public:
  PathSeriesTimed(int tag, std::vector<double> times, std::vector<double> values, double c,
                  bool useLast);
  double factor(double t) const override;
  std::unique_ptr<TimeSeries> copy() const override;

 private:
  std::vector<double> t_, v_;
  double c_;
  bool useLast_;
  mutable std::size_t last_ = 0;  // search hint: time is mostly monotonic
};

}  // namespace wrisees
