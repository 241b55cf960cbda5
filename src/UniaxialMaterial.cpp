#include "wrisees/UniaxialMaterial.h"

#include <cmath>

namespace wrisees {

ElasticMaterial::ElasticMaterial(int tag, double E, double eta, double Eneg)
    : UniaxialMaterial(tag), E_(E), eta_(eta), Eneg_(Eneg) {}

void ElasticMaterial::setTrial(double strain, double rate) {
  strain_ = strain;
  rate_ = rate;
}
double ElasticMaterial::stress() const {
  return (strain_ >= 0.0 ? E_ : Eneg_) * strain_ + eta_ * rate_;
}
double ElasticMaterial::tangent() const { return strain_ >= 0.0 ? E_ : Eneg_; }
std::unique_ptr<UniaxialMaterial> ElasticMaterial::copy() const {
  return std::make_unique<ElasticMaterial>(*this);
}

ViscousMaterial::ViscousMaterial(int tag, double C, double alpha, double minVel)
    : UniaxialMaterial(tag), C_(C), alpha_(alpha), minVel_(minVel) {}

void ViscousMaterial::setTrial(double strain, double rate) {
  strain_ = strain;
  rate_ = rate;
}
double ViscousMaterial::stress() const {
  if (rate_ == 0.0) return 0.0;
  return C_ * std::pow(std::fabs(rate_), alpha_) * (rate_ > 0 ? 1.0 : -1.0);
}
double ViscousMaterial::dampTangent() const {
  double v = std::max(std::fabs(rate_), minVel_);
  return alpha_ * C_ * std::pow(v, alpha_ - 1.0);
}
std::unique_ptr<UniaxialMaterial> ViscousMaterial::copy() const {
  return std::make_unique<ViscousMaterial>(*this);
}

ParallelMaterial::ParallelMaterial(int tag, std::vector<std::unique_ptr<UniaxialMaterial>> mats,
                                   std::vector<double> factors)
    : UniaxialMaterial(tag), mats_(std::move(mats)), factors_(std::move(factors)) {
  if (factors_.empty()) factors_.assign(mats_.size(), 1.0);
}
void ParallelMaterial::setTrial(double strain, double rate) {
  strain_ = strain;
  rate_ = rate;
  for (auto& m : mats_) m->setTrial(strain, rate);
}
double ParallelMaterial::stress() const {
  double s = 0;
  for (std::size_t i = 0; i < mats_.size(); ++i) s += factors_[i] * mats_[i]->stress();
  return s;
}
double ParallelMaterial::tangent() const {
  double s = 0;
  for (std::size_t i = 0; i < mats_.size(); ++i) s += factors_[i] * mats_[i]->tangent();
  return s;
}
double ParallelMaterial::initialTangent() const {
  double s = 0;
  for (std::size_t i = 0; i < mats_.size(); ++i) s += factors_[i] * mats_[i]->initialTangent();
  return s;
}
double ParallelMaterial::dampTangent() const {
  double s = 0;
  for (std::size_t i = 0; i < mats_.size(); ++i) s += factors_[i] * mats_[i]->dampTangent();
  return s;
}
bool ParallelMaterial::isLinear() const {
  for (auto& m : mats_)
    if (!m->isLinear()) return false;
  return true;
}
bool ParallelMaterial::rateDependent() const {
  for (auto& m : mats_)
    if (m->rateDependent()) return true;
  return false;
}
void ParallelMaterial::commit() {
  for (auto& m : mats_) m->commit();
}
void ParallelMaterial::revertToLastCommit() {
  for (auto& m : mats_) m->revertToLastCommit();
}
void ParallelMaterial::revertToStart() {
  for (auto& m : mats_) m->revertToStart();
}
std::unique_ptr<UniaxialMaterial> ParallelMaterial::copy() const {
  std::vector<std::unique_ptr<UniaxialMaterial>> c;
  for (auto& m : mats_) c.push_back(m->copy());
  return std::make_unique<ParallelMaterial>(tag(), std::move(c), factors_);
}

}  // namespace wrisees
