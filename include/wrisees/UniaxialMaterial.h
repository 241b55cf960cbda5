// Uniaxial materials for links: Elastic (with eta damping), Viscous and Parallel.
// They follow OpenSees' UniaxialMaterial semantics (stress, tangent, damping tangent).
#pragma once
#include <memory>
#include <vector>

namespace wrisees {

class UniaxialMaterial {
 public:
  explicit UniaxialMaterial(int tag) : tag_(tag) {}
  virtual ~UniaxialMaterial() = default;
  int tag() const { return tag_; }

  virtual void setTrial(double strain, double rate) = 0;
  virtual double stress() const = 0;
  virtual double tangent() const = 0;
  virtual double initialTangent() const = 0;
  virtual double dampTangent() const = 0;
  /// True when stress is linear in (strain, rate) with constant tangents.
  virtual bool isLinear() const = 0;
  /// True when the stress depends on the strain rate (then an element using it reads velocities).
  virtual bool rateDependent() const { return true; }
  virtual void commit() {}
  virtual void revertToLastCommit() {}
  virtual void revertToStart() {}
  virtual std::unique_ptr<UniaxialMaterial> copy() const = 0;

  double strain() const { return strain_; }
  double rate() const { return rate_; }

 protected:
  double strain_ = 0.0, rate_ = 0.0;

 private:
  int tag_;
};

/// stress = E*eps + eta*rate (Eneg for eps < 0).
class ElasticMaterial : public UniaxialMaterial {
 public:
  ElasticMaterial(int tag, double E, double eta, double Eneg);
  void setTrial(double strain, double rate) override;
  double stress() const override;
  double tangent() const override;
  double initialTangent() const override { return E_; }
  double dampTangent() const override { return eta_; }
  bool isLinear() const override { return E_ == Eneg_; }
  bool rateDependent() const override { return eta_ != 0.0; }
  std::unique_ptr<UniaxialMaterial> copy() const override;

 private:
  double E_, eta_, Eneg_;
};

/// stress = C*|rate|^alpha*sign(rate).
class ViscousMaterial : public UniaxialMaterial {
 public:
  ViscousMaterial(int tag, double C, double alpha, double minVel);
  void setTrial(double strain, double rate) override;
  double stress() const override;
  double tangent() const override { return 0.0; }
  double initialTangent() const override { return 0.0; }
  double dampTangent() const override;
  bool isLinear() const override { return alpha_ == 1.0; }
  std::unique_ptr<UniaxialMaterial> copy() const override;

 private:
  double C_, alpha_, minVel_;
};

/// Sub-materials see the same strain; stress and tangents are factor-weighted sums.
class ParallelMaterial : public UniaxialMaterial {
 public:
  ParallelMaterial(int tag, std::vector<std::unique_ptr<UniaxialMaterial>> mats,
                   std::vector<double> factors);
  void setTrial(double strain, double rate) override;
  double stress() const override;
  double tangent() const override;
  double initialTangent() const override;
  double dampTangent() const override;
  bool isLinear() const override;
  bool rateDependent() const override;
  void commit() override;
  void revertToLastCommit() override;
  void revertToStart() override;
  std::unique_ptr<UniaxialMaterial> copy() const override;

 private:
  std::vector<std::unique_ptr<UniaxialMaterial>> mats_;
  std::vector<double> factors_;
};

}  // namespace wrisees
