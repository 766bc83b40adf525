// Equinoctial elements (a, h, k, p, q, λ) ↔ Cartesian state and ↔ Keplerian elements, elliptic
// orbits (Broucke & Cefola, Celest. Mech. 5:303, 1972; Danielson et al., "Semianalytic Satellite
// Theory", NASA CR-1995-2, §2.1.1 and §3.1). Non-singular at e = 0 and, for retrograde factor I =
// +1, at i = 0; I = −1 moves the singularity from i = π to i = 0. Double precision only.
#pragma once

#include "sk/core/constants.hpp"
#include "sk/orbit/states.hpp"

namespace sk::orbit {

// Unit vectors f̂, ĝ (in the orbit plane; f̂ points to the equinoctial origin) and ŵ (orbit normal),
// in inertial coordinates, as the columns of the returned matrix [f̂ ĝ ŵ].
Mat3d equinoctial_frame(double p, double q, int retrograde_factor);

CartesianState<double> equinoctial_to_cartesian(const Equinoctial& eq,
                                                double mu = constants::gm_earth);

// Throws InputError for hyperbolic or parabolic states and when the orbit is within 2e-8 rad of the
// singular inclination of the chosen retrograde factor (i = π for I = +1, i = 0 for I = −1).
Equinoctial cartesian_to_equinoctial(const CartesianState<double>& s,
                                     double mu = constants::gm_earth, int retrograde_factor = 1);

Equinoctial keplerian_to_equinoctial(const Keplerian& k, int retrograde_factor = 1);
// The Keplerian angles follow the conventions of KeplerianElements where they are undefined.
Keplerian equinoctial_to_keplerian(const Equinoctial& eq);

// Eccentric longitude F from the mean longitude: λ = F + h cos F − k sin F.
double eccentric_longitude_from_mean(double mean_longitude, double h, double k);

}  // namespace sk::orbit
