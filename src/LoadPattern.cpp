#include "wrisees/LoadPattern.h"

namespace wrisees {

LoadPattern::LoadPattern(int tag, std::unique_ptr<TimeSeries> series, double fact)
    : tag_(tag), series_(std::move(series)), fact_(fact) {}

double LoadPattern::factor(double t) {
  if (!isConst_) lastFactor_ = fact_ * series_->factor(t);
  return lastFactor_;
}

void LoadPattern::setConst() { isConst_ = true; }

}  // namespace wrisees
