// Test fixture shared by the kernel tests: S1002 on UIC60 1:40 at standard gauge, and the
// segment geometry that puts the wheel's tread datum 3.04 mm inside the rail centre line.
#pragma once
#include <cmath>
#include <random>

#include "ContactKernel.h"

namespace wri {

inline ContactSetup s1002Setup(int side, CreepLaw law = CreepLaw::Polach) {
  ContactSetup s;
  s.wheel = makeS1002();
  s.rail = makeUIC60();
  s.side = side;
  s.r0 = 0.43;
  s.cant = std::atan(1.0 / 40);
  s.V = 20.0;
  s.creep = law;
  return s;
}

/// Standard gauge (docs/contact-geometry.md: highest point of the head at 760.54 mm, tread datum at 750 mm).
inline SegmentGeometry s1002Geometry(int side) {
  SegmentGeometry g;
  g.railI = {0.0, side * 0.75304, 0.0};
  g.railJ = {0.6, side * 0.75304, 0.0};
  g.wheel = {0.25, side * 0.75, 0.43};
  g.xStation = 0.25;
  return g;
}

/// The n-th of a sequence of random loaded states across the tread, the flange root (two-point
/// contact) and the flange (every third), with rates up to the creep law's saturation
/// (creepage ~ 1 % at 20 m/s), seated at 30–180 µm penetration. False when the state came out
/// of contact; `r` is its evaluation.
inline bool randomContactState(const ContactKernel& k, const SegmentGeometry& g, int side, int n,
                               std::mt19937& rng, Vec18& u, Vec18& v, ContactResult& r) {
  std::uniform_real_distribution<double> U(-1, 1);
  u.setZero();
  v.setZero();
  u[0] = 0.2 * U(rng);
  u[1] = side * (n % 3 == 0 ? 6.5e-3 + 1.5e-3 * U(rng) : 3e-3 + 4e-3 * U(rng));
  u[3] = 1e-3 * U(rng);
  u[4] = 1e-2 * U(rng);
  u[5] = 2e-3 * U(rng);
  for (int i = 6; i < 18; ++i) u[i] = (i % 6 < 3 ? 2e-4 : 1e-4) * U(rng);
  for (int i = 0; i < 18; ++i) v[i] = (i % 6 < 3 ? 0.2 : 0.05) * U(rng);
  u[2] = -0.02;
  r = k.evaluate(g, u, v);
  for (int it = 0; it < 4 && r.nPatches > 0; ++it) {
    u[2] += r.patch[0].penetration - (3e-5 + 1.5e-4 * 0.5 * (1 + U(rng)));
    r = k.evaluate(g, u, v);
  }
  return r.nPatches > 0;
}

}  // namespace wri
