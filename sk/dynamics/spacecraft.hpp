// The physical properties of a spacecraft that the force models need (cannonball SRP and drag).
#pragma once

namespace sk {

struct Spacecraft {
  double mass = 1000.0;      // kg (initial mass when the mass is integrated)
  double srp_area = 0.0;     // m², area facing the Sun
  double cr = 1.0;           // radiation-pressure coefficient (1 = absorbing, 2 = mirror)
  double drag_area = 0.0;    // m²
  double cd = 2.2;           // drag coefficient
};

}  // namespace sk
