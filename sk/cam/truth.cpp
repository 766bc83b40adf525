#include "sk/cam/truth.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "sk/cam/eoe.hpp"
#include "sk/cam/flow.hpp"
#include "sk/cam/gauss.hpp"
#include "sk/conjunction/encounter.hpp"
#include "sk/orbit/scalar.hpp"
#include "sk/dynamics/dynamics.hpp"
#include "sk/dynamics/earth_rotation.hpp"
#include "sk/env/ephemeris.hpp"
#include "sk/env/gravity_harmonics.hpp"
#include "sk/env/gravity_model.hpp"

namespace sk::cam {

namespace {

struct TruthFlight {
  Vec6d xm_ca, xm_f, xf_free;
};

// The primary in the project's force models: free back-propagation of the CDM state to t0, then the
// thrust a(t, r, v) from t0 through TCA (t = 0) to t1; and the free trajectory from TCA to t1.
template <class Thrust>
TruthFlight fly_truth(const CamProblem& p, const Epoch& tca, double t0, double t1, int degree, double max_step,
                      Thrust&& thrust_acc, std::string* model) {
  *model = "EGM96 " + std::to_string(degree) + "x" + std::to_string(degree) + ", Sun and Moon (Meeus), no drag or SRP";
  Dynamics d;
  d.reference_epoch = tca;
  // No EOP: UT1 = UTC and no polar motion (a common rotation error of ≤ 1 s, i.e. ≤ 0.004° of
  // Earth-fixed longitude, far below the manoeuvres' effects).
  d.earth_rotation = std::make_shared<const EarthRotation>(tca + t0 - 86400.0, tca + t1 + 86400.0,
                                                           EarthOrientationSource());
  d.ephemeris = std::shared_ptr<const SunMoonEphemeris>(make_meeus_ephemeris());
  d.spacecraft.mass = 1000.0;  // irrelevant: no surface forces, thrust given as an acceleration
  ForceSelection f;
  f.gravity_field = std::make_shared<const SphericalHarmonicGravity>(default_gravity_model(), degree, degree);
  f.sun = true;
  f.moon = true;
  add_forces(d, f);
  validate(d);
  const auto rhs = [&](double t, const Vec6d& x, bool thrust) {
    Vec6d dx;
    const Vec3d r = x.head<3>(), v = x.tail<3>();
    dx.head<3>() = v;
    dx.tail<3>() = acceleration(d, environment_at(d, t), r, v, d.spacecraft.mass) + (thrust ? Vec3d(thrust_acc(t, r, v)) : Vec3d::Zero());
    return dx;
  };
  propagate::AdaptiveSettings st;
  st.abs_tol = 1e-6;
  st.rel_tol = 1e-13;
  st.initial_step = 30.0;
  st.max_step = max_step;  // the thrust profile varies on the orbital scale; keep steps well below it
  Vec6d x_ca;
  x_ca << p.geometry.r_primary, p.geometry.v_primary;
  const auto free = [&](double t, const Vec6d& x) { return rhs(t, x, false); };
  const auto thrust = [&](double t, const Vec6d& x) { return rhs(t, x, true); };
  TruthFlight out;
  const Vec6d x0 = integrate<Vec6d>(free, 0.0, x_ca, t0, st);
  out.xm_ca = integrate<Vec6d>(thrust, t0, x0, 0.0, st);
  out.xm_f = integrate<Vec6d>(thrust, 0.0, out.xm_ca, t1, st);
  out.xf_free = integrate<Vec6d>(free, 0.0, x_ca, t1, st);
  return out;
}

}  // namespace

TruthCheck truth_check(const CamProblem& p, const EnergyOptimalSolution& s, const Epoch& tca, int degree) {
  TruthCheck out;
  // The design's acceleration profile, sampled densely and interpolated linearly (2e4 samples over a
  // few revolutions: ~1 s apart, interpolation error ~(Δt²/8)·n²·|a_c| ~ 2e-7 relative).
  const int n = 20001;
  const std::vector<ThrustSample> prof = sample_thrust(p, s, n);
  const double t0 = prof.front().t_s, t1 = prof.back().t_s;
  const double dt = (t1 - t0) / (n - 1);
  const auto a_c = [&](double t, const Vec3d&, const Vec3d&) -> Vec3d {
    const double x = std::clamp((t - t0) / dt, 0.0, double(n - 1) - 1e-9);
    const int i = static_cast<int>(x);
    const double w = x - i;
    return (1.0 - w) * prof[i].a_inertial + w * prof[i + 1].a_inertial;
  };
  const TruthFlight fl = fly_truth(p, tca, t0, t1, degree, 60.0, a_c, &out.model);
  out.state_gap_tca_m = (fl.xm_ca.head<3>() - s.state_tca.head<3>()).norm();
  out.reentry_gap_m = (fl.xm_f.head<3>() - fl.xf_free.head<3>()).norm();
  out.after = assess_after(p, fl.xm_ca);
  return out;
}

GeoTruthCheck geo_truth_check(const GeoCamCase& c, const GeoCamSolution& s, const Epoch& tca, int degree) {
  GeoTruthCheck out;
  // 4001 samples over a few days (≈ 90 s apart; the profile varies over the sidereal day:
  // interpolation error ~(Δt ω⊕)²/8 ≈ 5e-6 relative).
  const int n = 4001;
  const std::vector<GeoSample> prof = sample_geo_cam(c, s, n);
  const double t0 = prof.front().t_s, t1 = prof.back().t_s;
  const double dt = (t1 - t0) / (n - 1);
  const auto a_c = [&](double t, const Vec3d& r, const Vec3d& v) -> Vec3d {
    const double x = std::clamp((t - t0) / dt, 0.0, double(n - 1) - 1e-9);
    const int i = static_cast<int>(x);
    const double w = x - i;
    return conjunction::rtn_to_inertial(r, v) * ((1.0 - w) * prof[i].a_rtn + w * prof[i + 1].a_rtn);
  };
  const TruthFlight fl = fly_truth(c.problem, tca, t0, t1, degree, 300.0, a_c, &out.check.model);
  out.check.state_gap_tca_m = (fl.xm_ca.head<3>() - s.state_tca.head<3>()).norm();
  const GeoSample& last = prof.back();
  out.check.reentry_gap_m = (fl.xm_f.head<3>() - last.r).norm();
  out.check.after = assess_after(c.problem, fl.xm_ca);
  // The truth's final EOE in the design's model frame.
  const GeoModel& m = c.model;
  const double tf = t1 / m.time_unit();
  Vec6d rv;
  rv << fl.xm_f.head<3>() / m.length_unit(), fl.xm_f.tail<3>() / m.velocity_unit();
  const Vec6d xt = cartesian_to_eoe<double>(rv, m.theta(tf), m.mu_normalised());
  Vec6d xd = last.eoe;
  xd(0) /= m.length_unit();
  out.final_longitude_miss_deg = orbit::wrap_angle(xt(5) - xd(5)) / constants::deg;
  out.final_a_miss_m = (xt(0) - xd(0)) * m.length_unit();
  out.final_inclination_vector_miss = std::hypot(xt(3) - xd(3), xt(4) - xd(4));
  return out;
}

}  // namespace sk::cam
