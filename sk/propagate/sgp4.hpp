// SGP4/SDP4: the analytic propagator of NORAD two-line element sets, in the revision of Vallado,
// Crawford, Hujsak and Kelso 2006 ("Revisiting Spacetrack Report #3", AIAA 2006-6753) with the
// later corrections of Vallado's reference code (the "sgp4fix" notes: Lyddane choice on the
// perturbed inclination, negative-time resonance integration, 1.5e-12 inclination divisor,
// perigee-dependent s and q0). SGP4 for periods below 225 min (Hoots & Roehrich 1980 §6 with drag
// and J2–J4), SDP4 above (luni-solar secular and periodic terms, 12 h and 24 h geopotential
// resonances, Hoots 1986). Two operation modes as in the reference code: "improved" (GMST of IAU
// 1982 at the element epoch, and a node kept in (−π, π] in the Lyddane branch) and "afspc" (the
// 1970-based sidereal time and the node wrapping of the AFSPC code). States are in TEME, the frame
// the elements are defined in; Sgp4::state_gcrf converts with sk/core/frames.
#pragma once

#include <vector>

#include <string_view>

#include "sk/core/eop.hpp"
#include "sk/core/epoch.hpp"
#include "sk/core/types.hpp"
#include "sk/orbit/tle.hpp"

namespace sk::propagate {

enum class Sgp4Mode { improved, afspc };
// Gravity constants of the reference code: WGS-72 (the one the element sets are fitted with),
// WGS-72 with the old xke, and WGS-84 (for experiments only).
enum class Sgp4Gravity { wgs72, wgs72_old, wgs84 };

// The error codes of Vallado et al. 2006 (code 5, sub-orbital epoch elements, was removed there).
enum class Sgp4Error {
  none = 0,
  mean_eccentricity = 1,       // mean e outside [−0.001, 1)
  mean_motion = 2,             // mean motion ≤ 0
  perturbed_eccentricity = 3,  // e after the luni-solar periodics outside [0, 1]
  semi_latus_rectum = 4,       // p < 0
  decayed = 6,                 // radius below one Earth radius (the state is still computed)
  time_not_finite = -1         // not a code of the reference: the time asked for is NaN or infinite
};
std::string_view to_string(Sgp4Error error);

struct Sgp4State {
  Sgp4Error error = Sgp4Error::none;
  Vec3d position_km = Vec3d::Zero();      // TEME
  Vec3d velocity_km_s = Vec3d::Zero();    // TEME
};

class Sgp4 {
 public:
  // Initialises from the mean elements (sgp4init). Throws InputError when an element is not finite
  // or outside its domain (e ∉ [0, 1), n ≤ 0, i ∉ [0°, 180°]).
  explicit Sgp4(const TleElements& elements, Sgp4Mode mode = Sgp4Mode::improved,
                Sgp4Gravity gravity = Sgp4Gravity::wgs72);

  // The state `minutes` after the element epoch, in the reference code's units (km, km/s, TEME),
  // with its error code. Never throws; with an error other than `decayed` the state is zero.
  // Thread-safe: the resonance integration restarts from the epoch at each call (its steps are
  // fixed at 720 min from the epoch, so the numbers are those of the reference code's cached form),
  // or from the latest node of tabulate_resonance() on its way to t.
  Sgp4State at_minutes(double minutes) const noexcept;

  // The resonance integrator's nodes (every 720 min from the epoch) tabulated over
  // [from_minutes, to_minutes], so that a call there takes at most one step instead of one per
  // 12 h since the epoch (a GEO object 60 days from its epoch: 120 steps of 24 sines each). The
  // nodes are the states the restarting integration passes through, so every result is bit for bit
  // the same. Not thread-safe itself (call it before sharing the object); no effect without a
  // resonance.
  void tabulate_resonance(double from_minutes, double to_minutes);

  // [r; v] in TEME, SI, at t. Throws NumericalError naming the error code on any error, decay
  // included.
  Vec6d state_teme(const Epoch& t) const;
  // The same state in GCRF (TEME → ITRF → GCRF with the EOP given; polar motion cancels in TEME →
  // ITRF → GCRF only up to the W matrix, so pass the real EOP when they are known).
  Vec6d state_gcrf(const Epoch& t, const EopValues& eop = {}) const;

  const Epoch& epoch() const { return epoch_; }
  const TleElements& elements() const { return elements_; }
  bool deep_space() const { return deep_space_; }
  // 0: no resonance, 1: 24 h (synchronous), 2: 12 h (half-day, e ≥ 0.5).
  int resonance() const { return resonance_; }

 private:
  struct Gravity {
    double mu, radius, xke, tumin, j2, j3, j4, j3oj2;
  };
  // Luni-solar periodic coefficients (dscom/dpper of the reference code).
  struct LuniSolar {
    double e3, ee2, se2, se3, sgh2, sgh3, sgh4, sh2, sh3, si2, si3, sl2, sl3, sl4;
    double xgh2, xgh3, xgh4, xh2, xh3, xi2, xi3, xl2, xl3, xl4, zmol, zmos;
  };
  // Deep-space secular rates and resonance terms (dsinit/dspace).
  struct DeepSecular {
    double dedt = 0, didt = 0, dmdt = 0, dnodt = 0, domdt = 0;
    double d2201 = 0, d2211 = 0, d3210 = 0, d3222 = 0, d4410 = 0, d4422 = 0, d5220 = 0, d5232 = 0,
           d5421 = 0, d5433 = 0;
    double del1 = 0, del2 = 0, del3 = 0, xfact = 0, xlamo = 0;
  };
  struct Periodics {
    double e, i, node, argp, m;
  };

  struct ResonanceNode {
    double atime, xli, xni;
  };
  // The resonance derivatives at a node (dspace).
  void resonance_rates(double atime, double xli, double xni, double& xndt, double& xldot, double& xnddt) const;

  Periodics luni_solar_periodics(double t, double e, double i, double node, double argp, double m) const;
  void initialise_deep_space(double epoch1950, double cosio, double sinio, double eccsq, double xpidot);

  TleElements elements_;
  Epoch epoch_;
  Sgp4Mode mode_;
  Gravity g_{};
  // Mean elements at epoch (rad, rad/min).
  double ecco_ = 0, inclo_ = 0, nodeo_ = 0, argpo_ = 0, mo_ = 0, no_kozai_ = 0, no_unkozai_ = 0, bstar_ = 0;
  std::vector<ResonanceNode> ahead_, behind_;  // tabulate_resonance(): nodes k·720 and −k·720 min, k = 0, 1, …
  bool simple_ = false;  // isimp: perigee below 220 km, or deep space
  bool deep_space_ = false;
  int resonance_ = 0;
  double gsto_ = 0;
  double aycof_ = 0, con41_ = 0, cc1_ = 0, cc4_ = 0, cc5_ = 0, d2_ = 0, d3_ = 0, d4_ = 0, delmo_ = 0, eta_ = 0;
  double argpdot_ = 0, omgcof_ = 0, sinmao_ = 0, t2cof_ = 0, t3cof_ = 0, t4cof_ = 0, t5cof_ = 0;
  double x1mth2_ = 0, x7thm1_ = 0, mdot_ = 0, nodedot_ = 0, xlcof_ = 0, xmcof_ = 0, nodecf_ = 0;
  LuniSolar ls_{};
  DeepSecular ds_{};
};

}  // namespace sk::propagate
