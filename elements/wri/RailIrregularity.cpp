#include "RailIrregularity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "NumberRows.h"

namespace wri {

RailIrregularity::RailIrregularity(std::vector<double> x, std::vector<double> z, std::vector<double> y) {
  const std::size_t n = x.size();
  if (z.size() != n || y.size() != n) throw std::invalid_argument("x, z and y differ in length");
  if (n != 2 && n < 4)
    throw std::invalid_argument("needs at least 4 points (or 2: a straight line), got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(z[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("point " + std::to_string(i + 1) + " is not a finite number");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw std::invalid_argument("x must increase strictly: point " + std::to_string(i + 1) + " (x = " +
                                  std::to_string(x[i]) + ") does not follow x = " + std::to_string(x[i - 1]));
    maxAbs_ = std::max({maxAbs_, std::fabs(z[i]), std::fabs(y[i])});
  }
  if (maxAbs_ > kMaxIrregularity)
    throw std::invalid_argument("a deviation of " + std::to_string(maxAbs_) + " m is more than " +
                                std::to_string(kMaxIrregularity) + " m: the file must be in metres");
  x0_ = x.front();
  x1_ = x.back();
  if (n == 2) {
    const double L = x1_ - x0_;
    zA_ = z[0];
    zB_ = (z[1] - z[0]) / L;
    yA_ = y[0];
    yB_ = (y[1] - y[0]) / L;
    return;
  }
  z_ = std::make_shared<SplineProfile>(x, std::move(z));
  y_ = std::make_shared<SplineProfile>(std::move(x), std::move(y));
}

RailIrregularity::Value RailIrregularity::eval(double x) const {
  Value r;
  if (!z_) {
    r.z = zA_ + zB_ * (x - x0_);
    r.z1 = zB_;
    r.y = yA_ + yB_ * (x - x0_);
    r.y1 = yB_;
    return r;
  }
  const Profile::Value vz = z_->eval(x), vy = y_->eval(x);
  r.z = vz.f;
  r.z1 = vz.f1;
  r.z2 = vz.f2;
  r.y = vy.f;
  r.y1 = vy.f1;
  r.y2 = vy.f2;
  return r;
}

std::shared_ptr<RailIrregularity> loadIrregularityFile(const std::string& path) {
  std::vector<double> x, z, y;
  std::size_t columns = 0;
  for (const NumberRow& row : readNumberRows(path, "irregularity file", false)) {
    const std::vector<double>& v = row.values;
    const std::string where = "'" + path + "' line " + std::to_string(row.line);
    if (v.size() != 3 && v.size() != 4)
      throw std::invalid_argument(where + ": expected 3 columns (x z y) or 4 (x z y 0), got " +
                                  std::to_string(v.size()));
    if (columns == 0) columns = v.size();
    if (v.size() != columns)
      throw std::invalid_argument(where + ": " + std::to_string(v.size()) + " columns after " +
                                  std::to_string(columns) + "-column lines");
    if (columns == 4 && v[3] != 0.0)
      throw std::invalid_argument(where +
                                  ": the fourth column must be 0 (its meaning in the published example's files is "
                                  "not documented, so a value there is refused rather than guessed)");
    x.push_back(v[0]);
    z.push_back(v[1]);
    y.push_back(v[2]);
  }
  try {
    return std::make_shared<RailIrregularity>(std::move(x), std::move(z), std::move(y));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("irregularity file '" + path + "': " + e.what());
  }
}

}  // namespace wri
