// SGP4/SDP4 after Vallado, Crawford, Hujsak and Kelso 2006 (AIAA 2006-6753) and the corrections of
// Vallado's reference code. The symbols follow the paper and Spacetrack Report #3 (Hoots & Roehrich
// 1980) so that each line can be checked against them: cc1…cc5 and d2…d4 are the drag
// coefficients, the z/s/x groups the luni-solar terms (Hoots 1986), d2201…d5433 and del1…del3 the
// resonance terms. Units inside: Earth radii, minutes, radians.
#include "sk/propagate/sgp4.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "sk/core/error.hpp"
#include "sk/core/frames.hpp"

namespace sk::propagate {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double twopi = 2.0 * std::numbers::pi;
constexpr double x2o3 = 2.0 / 3.0;
constexpr double deg = pi / 180.0;
constexpr double minutes_per_day = 1440.0;
constexpr double divisor_floor = 1.5e-12;  // sgp4fix: guard of 1 + cos i near retrograde equatorial
// Earth's rotation rate in rad/min as the resonance terms take it (7.29211514668855e-5 rad/s).
constexpr double rptim = 4.37526908801129966e-3;

// GMST, IAU 1982 (Vallado's gstime), from a UT1 Julian date.
double gmst_1982(double jd_ut1) {
  const double tut1 = (jd_ut1 - 2451545.0) / 36525.0;
  double temp = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 +
                (876600.0 * 3600 + 8640184.812866) * tut1 + 67310.54841;  // s
  temp = std::fmod(temp * deg / 240.0, twopi);
  return temp < 0.0 ? temp + twopi : temp;
}

// Julian date of January 0, 0 h UTC of `year` (= December 31 of the year before), valid 1901–2099.
double julian_date_january_0(int year) {
  return 367.0 * year - std::floor(7.0 * year / 4.0) + 30.0 + 1721013.5;
}

}  // namespace

std::string_view to_string(Sgp4Error error) {
  switch (error) {
    case Sgp4Error::none: return "no error";
    case Sgp4Error::mean_eccentricity: return "mean eccentricity outside [-0.001, 1) (code 1)";
    case Sgp4Error::mean_motion: return "mean motion not positive (code 2)";
    case Sgp4Error::perturbed_eccentricity: return "perturbed eccentricity outside [0, 1] (code 3)";
    case Sgp4Error::semi_latus_rectum: return "semi-latus rectum negative (code 4)";
    case Sgp4Error::decayed: return "satellite has decayed: radius below one Earth radius (code 6)";
    case Sgp4Error::time_not_finite: return "time is not finite";
  }
  return "unknown SGP4 error";
}

Sgp4::Sgp4(const TleElements& el, Sgp4Mode mode, Sgp4Gravity gravity)
    : elements_(el), epoch_(tle_epoch(el)), mode_(mode) {
  auto bad = [&](const char* key, double v, const char* why) {
    throw InputError("", 0, key, fmt::format("SGP4 elements of object {}: {} {}", el.catalog_number, v, why));
  };
  const double all[] = {el.epoch_day, el.mean_motion_dot, el.mean_motion_ddot, el.bstar, el.inclination_deg,
                        el.raan_deg, el.eccentricity, el.arg_perigee_deg, el.mean_anomaly_deg,
                        el.mean_motion_rev_per_day};
  for (double v : all)
    if (!std::isfinite(v)) bad("elements", v, "is not finite");
  if (el.eccentricity < 0 || el.eccentricity >= 1) bad("eccentricity", el.eccentricity, "is outside [0, 1)");
  if (!(el.mean_motion_rev_per_day > 0)) bad("mean motion", el.mean_motion_rev_per_day, "rev/day is not positive");
  if (el.inclination_deg < 0 || el.inclination_deg > 180) bad("inclination", el.inclination_deg, "deg is outside [0, 180]");
  if (el.epoch_year < 1901 || el.epoch_year > 2099) bad("epoch year", el.epoch_year, "is outside 1901–2099");

  switch (gravity) {
    case Sgp4Gravity::wgs72_old:
      g_ = {398600.79964, 6378.135, 0.0743669161, 0, 0.001082616, -0.00000253881, -0.00000165597, 0};
      break;
    case Sgp4Gravity::wgs72:
      g_ = {398600.8, 6378.135, 0, 0, 0.001082616, -0.00000253881, -0.00000165597, 0};
      g_.xke = 60.0 / std::sqrt(g_.radius * g_.radius * g_.radius / g_.mu);
      break;
    case Sgp4Gravity::wgs84:
      g_ = {398600.5, 6378.137, 0, 0, 0.00108262998905, -0.00000253215306, -0.00000161098761, 0};
      g_.xke = 60.0 / std::sqrt(g_.radius * g_.radius * g_.radius / g_.mu);
      break;
  }
  g_.tumin = 1.0 / g_.xke;
  g_.j3oj2 = g_.j3 / g_.j2;

  // TLE units → SGP4 units (rad, rad/min). The drag derivatives ṅ/2 and n̈/6 are not used by SGP4.
  const double xpdotp = minutes_per_day / twopi;  // rev/day → rad/min
  no_kozai_ = el.mean_motion_rev_per_day / xpdotp;
  bstar_ = el.bstar;
  ecco_ = el.eccentricity;
  inclo_ = el.inclination_deg * deg;
  nodeo_ = el.raan_deg * deg;
  argpo_ = el.arg_perigee_deg * deg;
  mo_ = el.mean_anomaly_deg * deg;
  // Days since 1949 December 31, 0 h, formed as the reference code forms it: the Julian date of the
  // epoch held in one double (resolution 4.7e-10 d = 40 µs), minus 2433281.5. Its published states
  // carry that rounding: with the exact day count, set 23333 of the verification set (e = 0.97)
  // moves 4 mm at epoch. Only gsto and the luni-solar arguments see it; times t are counted from
  // the exact epoch_ (tle_epoch), which differs from this one by less than 40 µs.
  const double epoch1950 = (julian_date_january_0(el.epoch_year) + el.epoch_day) - 2433281.5;

  // --- initl: un-Kozai the mean motion (Brouwer mean motion), sidereal time at epoch ---
  const double eccsq = ecco_ * ecco_;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  const double cosio = std::cos(inclo_);
  const double cosio2 = cosio * cosio;
  const double ak = std::pow(g_.xke / no_kozai_, x2o3);
  const double d1 = 0.75 * g_.j2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  no_unkozai_ = no_kozai_ / (1.0 + del);
  const double ao = std::pow(g_.xke / no_unkozai_, x2o3);
  const double sinio = std::sin(inclo_);
  const double po = ao * omeosq;
  const double con42 = 1.0 - 5.0 * cosio2;
  con41_ = -con42 - cosio2 - cosio2;
  const double posq = po * po;
  const double rp = ao * (1.0 - ecco_);
  if (mode_ == Sgp4Mode::afspc) {
    // The AFSPC code's sidereal time: from 1970 January 1, 0 h with its own rate constants.
    const double ts70 = epoch1950 - 7305.0;
    const double ds70 = std::floor(ts70 + 1.0e-8);
    const double tfrac = ts70 - ds70;
    const double c1 = 1.72027916940703639e-2;
    const double thgr70 = 1.7321343856509374;
    const double fk5r = 5.07551419432269442e-15;
    const double c1p2p = c1 + twopi;
    gsto_ = std::fmod(thgr70 + c1 * ds70 + c1p2p * tfrac + ts70 * ts70 * fk5r, twopi);
    if (gsto_ < 0.0) gsto_ += twopi;
  } else {
    gsto_ = gmst_1982(epoch1950 + 2433281.5);
  }

  // --- sgp4init: secular and drag coefficients ---
  const double ss = 78.0 / g_.radius + 1.0;
  const double qzms2t = std::pow((120.0 - 78.0) / g_.radius, 4);
  simple_ = rp < 220.0 / g_.radius + 1.0;
  double sfour = ss;
  double qzms24 = qzms2t;
  const double perigee_km = (rp - 1.0) * g_.radius;
  if (perigee_km < 156.0) {  // perigee-dependent s and q0 (Vallado et al. 2006 §"s4")
    sfour = perigee_km < 98.0 ? 20.0 : perigee_km - 78.0;
    qzms24 = std::pow((120.0 - sfour) / g_.radius, 4);
    sfour = sfour / g_.radius + 1.0;
  }
  const double pinvsq = 1.0 / posq;
  const double tsi = 1.0 / (ao - sfour);
  eta_ = ao * ecco_ * tsi;
  const double etasq = eta_ * eta_;
  const double eeta = ecco_ * eta_;
  const double psisq = std::abs(1.0 - etasq);
  const double coef = qzms24 * std::pow(tsi, 4.0);
  const double coef1 = coef / std::pow(psisq, 3.5);
  const double cc2 = coef1 * no_unkozai_ *
                     (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * g_.j2 * tsi / psisq * con41_ * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  cc1_ = bstar_ * cc2;
  const double cc3 = ecco_ > 1.0e-4 ? -2.0 * coef * tsi * g_.j3oj2 * no_unkozai_ * sinio / ecco_ : 0.0;
  x1mth2_ = 1.0 - cosio2;
  cc4_ = 2.0 * no_unkozai_ * coef1 * ao * omeosq *
         (eta_ * (2.0 + 0.5 * etasq) + ecco_ * (0.5 + 2.0 * etasq) -
          g_.j2 * tsi / (ao * psisq) *
              (-3.0 * con41_ * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
               0.75 * x1mth2_ * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * argpo_)));
  cc5_ = 2.0 * coef1 * ao * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
  const double cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * g_.j2 * pinvsq * no_unkozai_;
  const double temp2 = 0.5 * temp1 * g_.j2 * pinvsq;
  const double temp3 = -0.46875 * g_.j4 * pinvsq * pinvsq * no_unkozai_;
  mdot_ = no_unkozai_ + 0.5 * temp1 * rteosq * con41_ + 0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  argpdot_ = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
             temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio;
  nodedot_ = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio;
  const double xpidot = argpdot_ + nodedot_;
  omgcof_ = bstar_ * cc3 * std::cos(argpo_);
  xmcof_ = ecco_ > 1.0e-4 ? -x2o3 * coef * bstar_ / eeta : 0.0;
  nodecf_ = 3.5 * omeosq * xhdot1 * cc1_;
  t2cof_ = 1.5 * cc1_;
  const double cos_guard = std::abs(cosio + 1.0) > divisor_floor ? 1.0 + cosio : divisor_floor;
  xlcof_ = -0.25 * g_.j3oj2 * sinio * (3.0 + 5.0 * cosio) / cos_guard;
  aycof_ = -0.5 * g_.j3oj2 * sinio;
  const double delmotemp = 1.0 + eta_ * std::cos(mo_);
  delmo_ = delmotemp * delmotemp * delmotemp;
  sinmao_ = std::sin(mo_);
  x7thm1_ = 7.0 * cosio2 - 1.0;

  if (twopi / no_unkozai_ >= 225.0) {
    deep_space_ = true;
    simple_ = true;
    initialise_deep_space(epoch1950, cosio, sinio, eccsq, xpidot);
  }
  if (!simple_) {
    const double cc1sq = cc1_ * cc1_;
    d2_ = 4.0 * ao * tsi * cc1sq;
    const double temp = d2_ * tsi * cc1_ / 3.0;
    d3_ = (17.0 * ao + sfour) * temp;
    d4_ = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * cc1_;
    t3cof_ = d2_ + 2.0 * cc1sq;
    t4cof_ = 0.25 * (3.0 * d3_ + cc1_ * (12.0 * d2_ + 10.0 * cc1sq));
    t5cof_ = 0.2 * (3.0 * d4_ + 12.0 * cc1_ * d3_ + 6.0 * d2_ * d2_ + 15.0 * cc1sq * (2.0 * d2_ + cc1sq));
  }
}

// dscom + dsinit of the reference code: the luni-solar coefficients at epoch (Hoots 1986) and the
// resonance terms. The reference code then applies dpper at epoch with init = 'y', which leaves the
// elements unchanged (its epoch offsets peo… stay zero): not repeated here.
void Sgp4::initialise_deep_space(double epoch1950, double cosio, double sinio, double eccsq, double xpidot) {
  constexpr double zes = 0.01675, zel = 0.05490, c1ss = 2.9864797e-6, c1l = 4.7968065e-7;
  constexpr double zsinis = 0.39785416, zcosis = 0.91744867, zcosgs = 0.1945905, zsings = -0.98088458;
  constexpr double zns = 1.19459e-5, znl = 1.5835218e-4;

  const double nm = no_unkozai_;
  const double em = ecco_;
  const double snodm = std::sin(nodeo_), cnodm = std::cos(nodeo_);
  const double sinomm = std::sin(argpo_), cosomm = std::cos(argpo_);
  const double sinim = sinio, cosim = cosio;
  const double emsq = em * em;
  const double betasq = 1.0 - emsq;
  const double rtemsq = std::sqrt(betasq);
  const double day = epoch1950 + 18261.5;  // days since 1900 January 0.5 (tc = 0)
  const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * day, twopi);
  const double stem = std::sin(xnodce), ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  const double gam = 5.8351514 + 0.0019443680 * day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = gam + zx - xnodce;
  const double zcosgl = std::cos(zx), zsingl = std::sin(zx);

  // Two passes: the Sun (ss*, sz*) then the Moon (s*, z*).
  struct Body {
    double s1, s2, s3, s4, s5, s6, s7, z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
  };
  auto body_terms = [&](double zcosg, double zsing, double zcosi, double zsini, double zcosh, double zsinh,
                        double cc) {
    Body b{};
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = cosim * a7 + sinim * a8;
    const double a4 = cosim * a9 + sinim * a10;
    const double a5 = -sinim * a7 + cosim * a8;
    const double a6 = -sinim * a9 + cosim * a10;
    const double x1 = a1 * cosomm + a2 * sinomm;
    const double x2 = a3 * cosomm + a4 * sinomm;
    const double x3 = -a1 * sinomm + a2 * cosomm;
    const double x4 = -a3 * sinomm + a4 * cosomm;
    const double x5 = a5 * sinomm;
    const double x6 = a6 * sinomm;
    const double x7 = a5 * cosomm;
    const double x8 = a6 * cosomm;
    b.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    b.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    b.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    b.z1 = 3.0 * (a1 * a1 + a2 * a2) + b.z31 * emsq;
    b.z2 = 6.0 * (a1 * a3 + a2 * a4) + b.z32 * emsq;
    b.z3 = 3.0 * (a3 * a3 + a4 * a4) + b.z33 * emsq;
    b.z11 = -6.0 * a1 * a5 + emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    b.z12 = -6.0 * (a1 * a6 + a3 * a5) + emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    b.z13 = -6.0 * a3 * a6 + emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    b.z21 = 6.0 * a2 * a5 + emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    b.z22 = 6.0 * (a4 * a5 + a2 * a6) + emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    b.z23 = 6.0 * a4 * a6 + emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    b.z1 = b.z1 + b.z1 + betasq * b.z31;
    b.z2 = b.z2 + b.z2 + betasq * b.z32;
    b.z3 = b.z3 + b.z3 + betasq * b.z33;
    b.s3 = cc / nm;
    b.s2 = -0.5 * b.s3 / rtemsq;
    b.s4 = b.s3 * rtemsq;
    b.s1 = -15.0 * em * b.s4;
    b.s5 = x1 * x3 + x2 * x4;
    b.s6 = x2 * x3 + x1 * x4;
    b.s7 = x2 * x4 - x1 * x3;
    return b;
  };
  const Body sun = body_terms(zcosgs, zsings, zcosis, zsinis, cnodm, snodm, c1ss);
  const Body moon = body_terms(zcosgl, zsingl, zcosil, zsinil, zcoshl * cnodm + zsinhl * snodm,
                               snodm * zcoshl - cnodm * zsinhl, c1l);

  LuniSolar& l = ls_;
  l.zmol = std::fmod(4.7199672 + 0.22997150 * day - gam, twopi);
  l.zmos = std::fmod(6.2565837 + 0.017201977 * day, twopi);
  l.se2 = 2.0 * sun.s1 * sun.s6;
  l.se3 = 2.0 * sun.s1 * sun.s7;
  l.si2 = 2.0 * sun.s2 * sun.z12;
  l.si3 = 2.0 * sun.s2 * (sun.z13 - sun.z11);
  l.sl2 = -2.0 * sun.s3 * sun.z2;
  l.sl3 = -2.0 * sun.s3 * (sun.z3 - sun.z1);
  l.sl4 = -2.0 * sun.s3 * (-21.0 - 9.0 * emsq) * zes;
  l.sgh2 = 2.0 * sun.s4 * sun.z32;
  l.sgh3 = 2.0 * sun.s4 * (sun.z33 - sun.z31);
  l.sgh4 = -18.0 * sun.s4 * zes;
  l.sh2 = -2.0 * sun.s2 * sun.z22;
  l.sh3 = -2.0 * sun.s2 * (sun.z23 - sun.z21);
  l.ee2 = 2.0 * moon.s1 * moon.s6;
  l.e3 = 2.0 * moon.s1 * moon.s7;
  l.xi2 = 2.0 * moon.s2 * moon.z12;
  l.xi3 = 2.0 * moon.s2 * (moon.z13 - moon.z11);
  l.xl2 = -2.0 * moon.s3 * moon.z2;
  l.xl3 = -2.0 * moon.s3 * (moon.z3 - moon.z1);
  l.xl4 = -2.0 * moon.s3 * (-21.0 - 9.0 * emsq) * zel;
  l.xgh2 = 2.0 * moon.s4 * moon.z32;
  l.xgh3 = 2.0 * moon.s4 * (moon.z33 - moon.z31);
  l.xgh4 = -18.0 * moon.s4 * zel;
  l.xh2 = -2.0 * moon.s2 * moon.z22;
  l.xh3 = -2.0 * moon.s2 * (moon.z23 - moon.z21);

  // --- dsinit: secular luni-solar rates and resonances ---
  constexpr double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7;
  constexpr double root22 = 1.7891679e-6, root44 = 7.3636953e-9, root54 = 2.1765803e-9;
  constexpr double root32 = 3.7393792e-7, root52 = 1.1428639e-7;
  DeepSecular& d = ds_;
  resonance_ = 0;
  if (nm > 0.0034906585 && nm < 0.0052359877) resonance_ = 1;
  if (nm >= 8.26e-3 && nm <= 9.24e-3 && em >= 0.5) resonance_ = 2;
  const bool near_equatorial = inclo_ < 5.2359877e-2 || inclo_ > pi - 5.2359877e-2;
  const double ses = sun.s1 * zns * sun.s5;
  const double sis = sun.s2 * zns * (sun.z11 + sun.z13);
  const double sls = -zns * sun.s3 * (sun.z1 + sun.z3 - 14.0 - 6.0 * emsq);
  const double sghs = sun.s4 * zns * (sun.z31 + sun.z33 - 6.0);
  double shs = near_equatorial ? 0.0 : -zns * sun.s2 * (sun.z21 + sun.z23);
  if (sinim != 0.0) shs /= sinim;
  const double sgs = sghs - cosim * shs;
  d.dedt = ses + moon.s1 * znl * moon.s5;
  d.didt = sis + moon.s2 * znl * (moon.z11 + moon.z13);
  d.dmdt = sls - znl * moon.s3 * (moon.z1 + moon.z3 - 14.0 - 6.0 * emsq);
  const double sghl = moon.s4 * znl * (moon.z31 + moon.z33 - 6.0);
  const double shll = near_equatorial ? 0.0 : -znl * moon.s2 * (moon.z21 + moon.z23);
  d.domdt = sgs + sghl;
  d.dnodt = shs;
  if (sinim != 0.0) {
    d.domdt -= cosim / sinim * shll;
    d.dnodt += shll / sinim;
  }
  const double theta = std::fmod(gsto_, twopi);
  if (resonance_ == 0) return;
  const double aonv = std::pow(nm / g_.xke, x2o3);
  if (resonance_ == 2) {  // 12 h, e ≥ 0.5: the polynomial fits in e of Hoots 1986
    const double cosisq = cosim * cosim;
    const double e = ecco_, e2 = eccsq, e3 = e * e2;
    double g211, g310, g322, g410, g422, g520, g521, g532, g533;
    const double g201 = -0.306 - (e - 0.64) * 0.440;
    if (e <= 0.65) {
      g211 = 3.616 - 13.2470 * e + 16.2900 * e2;
      g310 = -19.302 + 117.3900 * e - 228.4190 * e2 + 156.5910 * e3;
      g322 = -18.9068 + 109.7927 * e - 214.6334 * e2 + 146.5816 * e3;
      g410 = -41.122 + 242.6940 * e - 471.0940 * e2 + 313.9530 * e3;
      g422 = -146.407 + 841.8800 * e - 1629.014 * e2 + 1083.4350 * e3;
      g520 = -532.114 + 3017.977 * e - 5740.032 * e2 + 3708.2760 * e3;
    } else {
      g211 = -72.099 + 331.819 * e - 508.738 * e2 + 266.724 * e3;
      g310 = -346.844 + 1582.851 * e - 2415.925 * e2 + 1246.113 * e3;
      g322 = -342.585 + 1554.908 * e - 2366.899 * e2 + 1215.972 * e3;
      g410 = -1052.797 + 4758.686 * e - 7193.992 * e2 + 3651.957 * e3;
      g422 = -3581.690 + 16178.110 * e - 24462.770 * e2 + 12422.520 * e3;
      g520 = e > 0.715 ? -5149.66 + 29936.92 * e - 54087.36 * e2 + 31324.56 * e3
                       : 1464.74 - 4664.75 * e + 3763.64 * e2;
    }
    if (e < 0.7) {
      g533 = -919.22770 + 4988.6100 * e - 9064.7700 * e2 + 5542.21 * e3;
      g521 = -822.71072 + 4568.6173 * e - 8491.4146 * e2 + 5337.524 * e3;
      g532 = -853.66600 + 4690.2500 * e - 8624.7700 * e2 + 5341.4 * e3;
    } else {
      g533 = -37995.780 + 161616.52 * e - 229838.20 * e2 + 109377.94 * e3;
      g521 = -51752.104 + 218913.95 * e - 309468.16 * e2 + 146349.42 * e3;
      g532 = -40023.880 + 170470.89 * e - 242699.48 * e2 + 115605.82 * e3;
    }
    const double sini2 = sinim * sinim;
    const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
    const double f221 = 1.5 * sini2;
    const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
    const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
    const double f441 = 35.0 * sini2 * f220;
    const double f442 = 39.3750 * sini2 * sini2;
    const double f522 = 9.84375 * sinim * (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) +
                                           0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
    const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
    const double f542 = 29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
    const double f543 = 29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
    const double xno2 = nm * nm;
    const double ainv2 = aonv * aonv;
    double t1 = 3.0 * xno2 * ainv2;
    double t = t1 * root22;
    d.d2201 = t * f220 * g201;
    d.d2211 = t * f221 * g211;
    t1 *= aonv;
    t = t1 * root32;
    d.d3210 = t * f321 * g310;
    d.d3222 = t * f322 * g322;
    t1 *= aonv;
    t = 2.0 * t1 * root44;
    d.d4410 = t * f441 * g410;
    d.d4422 = t * f442 * g422;
    t1 *= aonv;
    t = t1 * root52;
    d.d5220 = t * f522 * g520;
    d.d5232 = t * f523 * g532;
    t = 2.0 * t1 * root54;
    d.d5421 = t * f542 * g521;
    d.d5433 = t * f543 * g533;
    d.xlamo = std::fmod(mo_ + nodeo_ + nodeo_ - theta - theta, twopi);
    d.xfact = mdot_ + d.dmdt + 2.0 * (nodedot_ + d.dnodt - rptim) - no_unkozai_;
  } else {  // 24 h synchronous
    const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
    const double g310 = 1.0 + 2.0 * emsq;
    const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
    const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
    const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
    double f330 = 1.0 + cosim;
    f330 = 1.875 * f330 * f330 * f330;
    d.del1 = 3.0 * nm * nm * aonv * aonv;
    d.del2 = 2.0 * d.del1 * f220 * g200 * q22;
    d.del3 = 3.0 * d.del1 * f330 * g300 * q33 * aonv;
    d.del1 = d.del1 * f311 * g310 * q31 * aonv;
    d.xlamo = std::fmod(mo_ + nodeo_ + argpo_ - theta, twopi);
    d.xfact = mdot_ + xpidot - rptim + d.dmdt + d.domdt + d.dnodt - no_unkozai_;
  }
}

// dpper: luni-solar periodics at t minutes, applied to the mean elements, with the Lyddane form
// below 0.2 rad of perturbed inclination (sgp4fix: the GSFC choice).
Sgp4::Periodics Sgp4::luni_solar_periodics(double t, double ep, double inclp, double nodep, double argpp,
                                          double mp) const {
  constexpr double zns = 1.19459e-5, zes = 0.01675, znl = 1.5835218e-4, zel = 0.05490;
  const LuniSolar& l = ls_;
  double zm = l.zmos + zns * t;
  double zf = zm + 2.0 * zes * std::sin(zm);
  double sinzf = std::sin(zf);
  double f2 = 0.5 * sinzf * sinzf - 0.25;
  double f3 = -0.5 * sinzf * std::cos(zf);
  const double ses = l.se2 * f2 + l.se3 * f3;
  const double sis = l.si2 * f2 + l.si3 * f3;
  const double sls = l.sl2 * f2 + l.sl3 * f3 + l.sl4 * sinzf;
  const double sghs = l.sgh2 * f2 + l.sgh3 * f3 + l.sgh4 * sinzf;
  const double shs = l.sh2 * f2 + l.sh3 * f3;
  zm = l.zmol + znl * t;
  zf = zm + 2.0 * zel * std::sin(zm);
  sinzf = std::sin(zf);
  f2 = 0.5 * sinzf * sinzf - 0.25;
  f3 = -0.5 * sinzf * std::cos(zf);
  const double sel = l.ee2 * f2 + l.e3 * f3;
  const double sil = l.xi2 * f2 + l.xi3 * f3;
  const double sll = l.xl2 * f2 + l.xl3 * f3 + l.xl4 * sinzf;
  const double sghl = l.xgh2 * f2 + l.xgh3 * f3 + l.xgh4 * sinzf;
  const double shll = l.xh2 * f2 + l.xh3 * f3;
  // The epoch values peo, pinco, … are zero in the reference code (see initialise_deep_space).
  const double pe = ses + sel;
  const double pinc = sis + sil;
  const double pl = sls + sll;
  double pgh = sghs + sghl;
  double ph = shs + shll;
  inclp += pinc;
  ep += pe;
  const double sinip = std::sin(inclp);
  const double cosip = std::cos(inclp);
  if (inclp >= 0.2) {
    ph /= sinip;
    pgh -= cosip * ph;
    argpp += pgh;
    nodep += ph;
    mp += pl;
  } else {
    const double sinop = std::sin(nodep);
    const double cosop = std::cos(nodep);
    double alfdp = sinip * sinop;
    double betdp = sinip * cosop;
    const double dalf = ph * cosop + pinc * cosip * sinop;
    const double dbet = -ph * sinop + pinc * cosip * cosop;
    alfdp += dalf;
    betdp += dbet;
    nodep = std::fmod(nodep, twopi);
    if (nodep < 0.0 && mode_ == Sgp4Mode::afspc) nodep += twopi;
    const double xls = mp + argpp + pl + pgh + (cosip - pinc * sinip) * nodep;
    const double xnoh = nodep;
    nodep = std::atan2(alfdp, betdp);
    if (nodep < 0.0 && mode_ == Sgp4Mode::afspc) nodep += twopi;
    if (std::abs(xnoh - nodep) > pi) nodep += nodep < xnoh ? twopi : -twopi;
    mp += pl;
    argpp = xls - mp - cosip * nodep;
  }
  return {ep, inclp, nodep, argpp, mp};
}

void Sgp4::resonance_rates(double atime, double xli, double xni, double& xndt, double& xldot, double& xnddt) const {
  constexpr double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087;
  constexpr double g22 = 5.7686396, g32 = 0.95240898, g44 = 1.8014998, g52 = 1.0508330, g54 = 4.4108898;
  const DeepSecular& d = ds_;
  if (resonance_ != 2) {
    xndt = d.del1 * std::sin(xli - fasx2) + d.del2 * std::sin(2.0 * (xli - fasx4)) +
           d.del3 * std::sin(3.0 * (xli - fasx6));
    xldot = xni + d.xfact;
    xnddt = d.del1 * std::cos(xli - fasx2) + 2.0 * d.del2 * std::cos(2.0 * (xli - fasx4)) +
            3.0 * d.del3 * std::cos(3.0 * (xli - fasx6));
    xnddt *= xldot;
  } else {
    const double xomi = argpo_ + argpdot_ * atime;
    const double x2omi = xomi + xomi;
    const double x2li = xli + xli;
    xndt = d.d2201 * std::sin(x2omi + xli - g22) + d.d2211 * std::sin(xli - g22) +
           d.d3210 * std::sin(xomi + xli - g32) + d.d3222 * std::sin(-xomi + xli - g32) +
           d.d4410 * std::sin(x2omi + x2li - g44) + d.d4422 * std::sin(x2li - g44) +
           d.d5220 * std::sin(xomi + xli - g52) + d.d5232 * std::sin(-xomi + xli - g52) +
           d.d5421 * std::sin(xomi + x2li - g54) + d.d5433 * std::sin(-xomi + x2li - g54);
    xldot = xni + d.xfact;
    xnddt = d.d2201 * std::cos(x2omi + xli - g22) + d.d2211 * std::cos(xli - g22) +
            d.d3210 * std::cos(xomi + xli - g32) + d.d3222 * std::cos(-xomi + xli - g32) +
            d.d5220 * std::cos(xomi + xli - g52) + d.d5232 * std::cos(-xomi + xli - g52) +
            2.0 * (d.d4410 * std::cos(x2omi + x2li - g44) + d.d4422 * std::cos(x2li - g44) +
                   d.d5421 * std::cos(xomi + x2li - g54) + d.d5433 * std::cos(-xomi + x2li - g54));
    xnddt *= xldot;
  }
}

void Sgp4::tabulate_resonance(double from_minutes, double to_minutes) {
  if (!deep_space_ || resonance_ == 0) return;
  constexpr double stepp = 720.0, step2 = 259200.0;
  // Guard against absurd spans (a node is 24 bytes; 1e6 nodes span 1,370 years).
  constexpr double max_nodes = 1e6;
  for (int direction : {1, -1}) {
    const double reach = direction > 0 ? to_minutes : -from_minutes;
    std::vector<ResonanceNode>& nodes = direction > 0 ? ahead_ : behind_;
    nodes.clear();
    if (!(reach > 0.0)) continue;
    const double n = std::min(std::floor(reach / stepp), max_nodes);
    const double delt = direction * stepp;
    double atime = 0.0, xli = ds_.xlamo, xni = no_unkozai_;
    nodes.push_back({atime, xli, xni});
    for (double k = 1; k <= n; ++k) {
      double xndt = 0, xldot = 0, xnddt = 0;
      resonance_rates(atime, xli, xni, xndt, xldot, xnddt);
      xli += xldot * delt + xndt * step2;
      xni += xndt * delt + xnddt * step2;
      atime += delt;
      nodes.push_back({atime, xli, xni});
    }
  }
}

Sgp4State Sgp4::at_minutes(double t) const noexcept {
  Sgp4State out;
  if (!std::isfinite(t)) {
    out.error = Sgp4Error::time_not_finite;
    return out;
  }
  const double vkmpersec = g_.radius * g_.xke / 60.0;

  // Secular gravity and atmospheric drag.
  const double xmdf = mo_ + mdot_ * t;
  const double argpdf = argpo_ + argpdot_ * t;
  const double nodedf = nodeo_ + nodedot_ * t;
  double argpm = argpdf;
  double mm = xmdf;
  const double t2 = t * t;
  double nodem = nodedf + nodecf_ * t2;
  double tempa = 1.0 - cc1_ * t;
  double tempe = bstar_ * cc4_ * t;
  double templ = t2cof_ * t2;
  if (!simple_) {
    const double delomg = omgcof_ * t;
    const double delmtemp = 1.0 + eta_ * std::cos(xmdf);
    const double delm = xmcof_ * (delmtemp * delmtemp * delmtemp - delmo_);
    const double temp = delomg + delm;
    mm = xmdf + temp;
    argpm = argpdf - temp;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    tempa = tempa - d2_ * t2 - d3_ * t3 - d4_ * t4;
    tempe = tempe + bstar_ * cc5_ * (std::sin(mm) - sinmao_);
    templ = templ + t3cof_ * t3 + t4 * (t4cof_ + t * t5cof_);
  }
  double nm = no_unkozai_;
  double em = ecco_;
  double inclm = inclo_;

  if (deep_space_) {
    // dspace: luni-solar secular rates, then the resonance integration (Euler–Maclaurin, 720 min
    // steps from the epoch towards t).
    const DeepSecular& d = ds_;
    const double theta = std::fmod(gsto_ + t * rptim, twopi);
    em += d.dedt * t;
    inclm += d.didt * t;
    argpm += d.domdt * t;
    nodem += d.dnodt * t;
    mm += d.dmdt * t;
    if (resonance_ != 0) {
      constexpr double stepp = 720.0, stepn = -720.0, step2 = 259200.0;
      double atime = 0.0, xni = no_unkozai_, xli = d.xlamo;
      const double delt = t > 0.0 ? stepp : stepn;
      // A tabulated node on the way: the integration from the epoch reaches node k (at k·delt)
      // exactly when |t| ≥ k·720.
      const std::vector<ResonanceNode>& nodes = t > 0.0 ? ahead_ : behind_;
      if (!nodes.empty()) {
        const double k = std::floor(std::abs(t) / stepp);
        std::size_t j = static_cast<std::size_t>(std::min(k, static_cast<double>(nodes.size() - 1)));
        // The loop's own test, so that the division's rounding cannot skip a node it stops at.
        while (j > 0 && std::abs(t - nodes[j - 1].atime) < stepp) --j;
        atime = nodes[j].atime;
        xli = nodes[j].xli;
        xni = nodes[j].xni;
      }
      double xndt = 0, xldot = 0, xnddt = 0, ft = 0;
      for (;;) {
        resonance_rates(atime, xli, xni, xndt, xldot, xnddt);
        if (std::abs(t - atime) < stepp) {
          ft = t - atime;
          break;
        }
        xli += xldot * delt + xndt * step2;
        xni += xndt * delt + xnddt * step2;
        atime += delt;
      }
      nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
      const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
      mm = resonance_ != 1 ? xl - 2.0 * nodem + 2.0 * theta : xl - nodem - argpm + theta;
    }
  }

  if (nm <= 0.0) {
    out.error = Sgp4Error::mean_motion;
    return out;
  }
  const double am = std::pow(g_.xke / nm, x2o3) * tempa * tempa;
  nm = g_.xke / std::pow(am, 1.5);
  em -= tempe;
  if (em >= 1.0 || em < -0.001) {
    out.error = Sgp4Error::mean_eccentricity;
    return out;
  }
  if (em < 1.0e-6) em = 1.0e-6;
  mm += no_unkozai_ * templ;
  double xlm = mm + argpm + nodem;
  nodem = std::fmod(nodem, twopi);
  argpm = std::fmod(argpm, twopi);
  xlm = std::fmod(xlm, twopi);
  mm = std::fmod(xlm - argpm - nodem, twopi);

  // Luni-solar periodics (deep space).
  double ep = em, xincp = inclm, argpp = argpm, nodep = nodem, mp = mm;
  double sinip = std::sin(inclm), cosip = std::cos(inclm);
  double aycof = aycof_, xlcof = xlcof_, con41 = con41_, x1mth2 = x1mth2_, x7thm1 = x7thm1_;
  if (deep_space_) {
    const Periodics p = luni_solar_periodics(t, ep, xincp, nodep, argpp, mp);
    ep = p.e;
    xincp = p.i;
    nodep = p.node;
    argpp = p.argp;
    mp = p.m;
    if (xincp < 0.0) {
      xincp = -xincp;
      nodep += pi;
      argpp -= pi;
    }
    if (ep < 0.0 || ep > 1.0) {
      out.error = Sgp4Error::perturbed_eccentricity;
      return out;
    }
    sinip = std::sin(xincp);
    cosip = std::cos(xincp);
    aycof = -0.5 * g_.j3oj2 * sinip;
    const double guard = std::abs(cosip + 1.0) > divisor_floor ? 1.0 + cosip : divisor_floor;
    xlcof = -0.25 * g_.j3oj2 * sinip * (3.0 + 5.0 * cosip) / guard;
  }

  // Long-period periodics, then Kepler's equation in the (axn, ayn) variables.
  const double axnl = ep * std::cos(argpp);
  double temp = 1.0 / (am * (1.0 - ep * ep));
  const double aynl = ep * std::sin(argpp) + temp * aycof;
  const double xl = mp + argpp + nodep + temp * xlcof * axnl;
  const double u = std::fmod(xl - nodep, twopi);
  double eo1 = u, tem5 = 9999.9, sineo1 = 0, coseo1 = 0;
  for (int k = 1; std::abs(tem5) >= 1.0e-12 && k <= 10; ++k) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::abs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 += tem5;
  }

  // Short-period periodics.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (pl < 0.0) {
    out.error = Sgp4Error::semi_latus_rectum;
    return out;
  }
  const double rl = am * (1.0 - ecose);
  const double rdotl = std::sqrt(am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * g_.j2 * temp;
  const double temp2 = temp1 * temp;
  if (deep_space_) {
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  su -= 0.25 * temp2 * x7thm1 * sin2u;
  const double xnode = nodep + 1.5 * temp2 * cosip * sin2u;
  const double xinc = xincp + 1.5 * temp2 * cosip * sinip * cos2u;
  const double mvt = rdotl - nm * temp1 * x1mth2 * sin2u / g_.xke;
  const double rvdot = rvdotl + nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / g_.xke;

  // Orientation vectors.
  const double sinsu = std::sin(su), cossu = std::cos(su);
  const double snod = std::sin(xnode), cnod = std::cos(xnode);
  const double sini = std::sin(xinc), cosi = std::cos(xinc);
  const double xmx = -snod * cosi;
  const double xmy = cnod * cosi;
  const Vec3d uv(xmx * sinsu + cnod * cossu, xmy * sinsu + snod * cossu, sini * sinsu);
  const Vec3d vv(xmx * cossu - cnod * sinsu, xmy * cossu - snod * sinsu, sini * cossu);
  out.position_km = mrt * g_.radius * uv;
  out.velocity_km_s = (mvt * uv + rvdot * vv) * vkmpersec;
  if (mrt < 1.0) out.error = Sgp4Error::decayed;
  return out;
}

Vec6d Sgp4::state_teme(const Epoch& t) const {
  const double minutes = (t - epoch_) / 60.0;
  const Sgp4State s = at_minutes(minutes);
  if (s.error != Sgp4Error::none)
    throw NumericalError(fmt::format("SGP4 for object {} at {} UTC ({:.3f} min from the element epoch): {}",
                                     elements_.catalog_number, t.to_iso(TimeScale::UTC, 3), minutes,
                                     to_string(s.error)));
  Vec6d x;
  x << s.position_km * 1e3, s.velocity_km_s * 1e3;
  return x;
}

Vec6d Sgp4::state_gcrf(const Epoch& t, const EopValues& eop) const {
  return transform_state(state_teme(t), Frame::TEME, Frame::GCRF, t, eop);
}

}  // namespace sk::propagate
