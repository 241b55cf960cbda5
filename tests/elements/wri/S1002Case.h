// Test fixture shared by the kernel tests: S1002 on UIC60 1:40 at standard gauge, and the
// segment geometry that puts the wheel's tread datum 3.04 mm inside the rail centre line.
#pragma once
#include <cmath>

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

}  // namespace wri
