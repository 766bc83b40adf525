// The fuel-optimal thrust arc of Carcano 2022 ch. 4 (sk/geo/da_fuel_optimal.hpp): the canonical
// equations against the DA gradient of the Hamiltonian (eq. 4.6), and the first cycle of the thesis
// (Tables 4.2–4.3) solved by the smoothing continuation and the hard bang-bang shoot, against the
// energy-optimal arc of the same cycle (Table 4.4's saving) and against itself at half the step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sk/core/constants.hpp"
#include "sk/da/context.hpp"
#include "sk/da/da.hpp"
#include "sk/geo/da_fop_map.hpp"
#include "sk/geo/da_fuel_optimal.hpp"
#include "sk/geo/da_model.hpp"
#include "sk/geo/da_shooting.hpp"
#include "sk/geo/da_targets.hpp"

namespace {

using namespace sk;
using namespace sk::geo;
using sk::da::DA;

const Epoch kEpoch = Epoch::from_calendar(2023, 1, 1);

TEST(DaFop, CanonicalEquationsAreTheGradientOfTheHamiltonian) {
  // H = (T/c) u + λ_xᵀ f(x, (T/m) u α̂) − λ_m (T/c) u (eq. 4.6) with α̂ = −Bᵀλ_v/|Bᵀλ_v| (eq. 4.8),
  // differentiated by an order-1 DA in all 14 components: ẋ = ∂H/∂λ, λ̇ = −∂H/∂x, λ̇_m = −∂H/∂m must
  // equal fop_derivative (the envelope theorem makes ∂H/∂x with the optimal α̂ equal to ∂H/∂x with
  // α̂ held, which is what fop_derivative codes).
  const SeedModel m = make_seed_model(SeedModelParameters{}, kEpoch);
  const FopConstants k = fop_constants(m, 3000.0, FopSettings{});
  Vec14d z;
  Vec6d x;
  x << 42166.0e3, 60.03 * constants::deg, 0.02 * constants::deg, 0.1, -3e-7 * constants::deg, 2e-7 * constants::deg;
  z << seed_from_physical(m, x), 0.98, 1e-3, -2e-2, 5e-2, 0.07, -0.04, 0.06, 2e-5;
  const double t = 20.8;  // model time, ≈ 3.3 d
  const auto ctx = da::make_context(1, 14);
  Vec14<DA> zd;
  for (int i = 0; i < 14; ++i) zd[i] = DA::variable(ctx, i, z[i]);
  const double u = 1.0;
  const Vec3<DA> p = fop_primer(zd);
  const DA pn = sqrt(p.squaredNorm());
  const Vec3<DA> a = (-k.thrust_acceleration * u / zd[6] / pn) * p;
  const Vec6<DA> f = seed_derivative(m, t, Vec6<DA>(zd.head<6>()), a);
  DA h = (k.thrust_acceleration / k.exhaust_velocity) * u * (1.0 - zd[13]);
  for (int i = 0; i < 6; ++i) h = h + zd[7 + i] * f[i];
  const Vec14d dz = fop_derivative(m, k, t, z, u);
  auto grad = [&](int j) {
    int e[14] = {};
    e[j] = 1;
    return h.coefficient(e);
  };
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    worst = std::max(worst, std::abs(dz[i] - grad(7 + i)) / std::max(std::abs(dz[i]), 1e-30));
    worst = std::max(worst, std::abs(dz[7 + i] + grad(i)) / std::max(std::abs(dz[7 + i]), 1e-30));
  }
  worst = std::max(worst, std::abs(dz[13] + grad(6)) / std::abs(dz[13]));
  worst = std::max(worst, std::abs(dz[6] - grad(13)) / std::abs(dz[6]));
  std::printf("canonical equations vs DA gradient of H: worst relative difference %.2e\n", worst);
  // Both are the same polynomial arithmetic in a different order: rounding only.
  EXPECT_LT(worst, 1e-11);
  // ρ is H_u/(T/c) (eq. 4.10): at u = 1 minus u = 0 the Hamiltonian changes by (T/c) ρ.
  const double rho = fop_switching_function(k, z);
  const double h1 = h.cons();
  const Vec6d f0 = seed_derivative(m, t, Vec6d(z.head<6>()), Vec3d(Vec3d::Zero()));
  const double h0 = Vec6d(z.segment<6>(7)).dot(f0);
  EXPECT_NEAR((h1 - h0) / (k.thrust_acceleration / k.exhaust_velocity), rho, 1e-9 * std::abs(rho) + 1e-12);
}

// The first cycle of Carcano 2022: the thesis's FD0 of 20.689 d (Table 3.2) from 2023-01-01, the
// target optimised for that drift (ours: Table 3.3's is not a feasible drift in this model,
// docs/models.md), and the 1-day arc back to the same target (a cycle that repeats its target; the
// thesis's target of cycle 1 is not printed). The arc then spans the thesis's window
// [20.689, 21.689] d, so the Sun and Moon, which place the switches, are the thesis's.
class DaFopCycle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new SeedModel(make_seed_model(SeedModelParameters{}, kEpoch));
    const SeedModel& m = *model_;
    const SeedBox box;
    const double fd = 20.689 * 86400.0;
    const TargetResult t = optimise_target(m, box, 0.0, fd, analytic_target(m, box, 1.0));
    target_ = t.state;
    start_ = seed_free_drift(m, 0.0, fd / m.time_unit(), t.state, step_count(fd, 3600.0));
    tc_ = fd / m.time_unit();
    if (std::getenv("SK_FOP_T33")) {
      Vec6d p;
      p << 42168.50279e3, 60.02562 * constants::deg, 0.03255 * constants::deg, -0.13708, -3.80160e-7 * constants::deg,
          -4.17393e-7 * constants::deg;
      target_ = seed_from_physical(m, p);
      start_ = seed_free_drift(m, 0.0, fd / m.time_unit(), target_, step_count(fd, 3600.0));
      std::printf("Table 3.3 start: lon %.4f lat %.4f\n", seed_to_physical(m, start_)[1] / constants::deg,
                  seed_to_physical(m, start_)[2] / constants::deg);
    }
    if (std::getenv("SK_FOP_NEXT")) {
      const CycleTarget c1 = design_cycle(m, box, tc_ + 86400.0 / m.time_unit(), t.state);
      std::printf("next target: FD %.3f d margin %.4f deg\n", c1.free_drift / 86400.0, c1.margin / constants::deg);
      target_ = c1.target;
    }
    eop_ = new EopArc(solve_eop_shooting(m, tc_, 86400.0, start_, target_, 3000.0));
    fop_ = new FopArc(solve_fop(m, tc_, 86400.0, start_, target_, 3000.0, eop_->costate0));
  }
  static void TearDownTestSuite() {
    delete fop_;
    delete eop_;
    delete model_;
  }
  static SeedModel* model_;
  static EopArc* eop_;
  static FopArc* fop_;
  static Vec6d start_, target_;
  static double tc_;
};
SeedModel* DaFopCycle::model_ = nullptr;
EopArc* DaFopCycle::eop_ = nullptr;
FopArc* DaFopCycle::fop_ = nullptr;
Vec6d DaFopCycle::start_, DaFopCycle::target_;
double DaFopCycle::tc_ = 0.0;

TEST_F(DaFopCycle, BangBangSolutionOfTheFirstCycle) {
  const SeedModel& m = *model_;
  const FopArc& f = *fop_;
  ASSERT_TRUE(eop_->converged);
  std::printf("EOP: dv %.4f m/s, M_b %.4f kg, peak %.4f N\n", eop_->delta_v, eop_->burnt_mass, eop_->peak_thrust);
  std::printf("FOP: converged %d status %d, %d evaluations, continuation p =", f.converged, f.status, f.evaluations);
  for (double p : f.continuation) std::printf(" %g", p);
  std::printf("\n     dv %.4f m/s (Table 4.3: 5.158), M_b %.4f kg (0.415), on %.1f min, residual %.2e, lm_f %.2e\n",
              f.delta_v, f.burnt_mass, f.on_time / 60.0, f.residual, f.final_mass_costate);
  const double table_4_2[4] = {20.85203721, 21.11924697, 21.34850475, 21.61997056};
  for (std::size_t i = 0; i < f.switches.size(); ++i)
    std::printf("     switch %zu at %.5f d (%s)%s\n", i + 1, f.switches[i].time * m.time_unit() / 86400.0,
                f.switches[i].on ? "OFF=>ON" : "ON=>OFF",
                i < 4 ? (" Table 4.2: " + std::to_string(table_4_2[i])).c_str() : "");
  ASSERT_TRUE(f.converged);
  EXPECT_LT(std::abs(f.final_mass_costate), 1e-12);
  // Optimality from outside the solver: the EOP's control never exceeds T_max here (peak below
  // 0.33 N), so it is admissible in the FOP, whose propellant cannot then be larger.
  ASSERT_LT(eop_->peak_thrust, 0.33);
  EXPECT_LT(f.burnt_mass, eop_->burnt_mass * 37278.0 / 37240.0);  // the same propellant measure (g0 9.81 vs 9.80)
  EXPECT_EQ(f.switches.size(), 4u);  // Table 4.2: four switches, two ON arcs a node apart
}

// Table 4.4's saving (9.8–16.3 % per cycle, 12.3 % over the year) is that of a thruster barely above
// the EOP's peak: the thesis sized T_max = 0.33 N from the EOP's 0.3236 N (§3.7). Our cycle's EOP
// peak is lower (0.18 N), so 0.33 N leaves the bang-bang arc more room (shorter, more efficient
// burns near the nodes). At the thesis's ratio T_max/peak = 0.33/0.3236 the saving must fall in
// Table 4.4's range, and it must grow with the ratio.
TEST_F(DaFopCycle, SavingAtTheThesisThrustToPeakRatio) {
  const SeedModel& m = *model_;
  double previous = 0.0;
  for (double ratio : {0.33 / 0.3236, 1.2, 1.5}) {
    FopSettings s;
    s.thrust = ratio * eop_->peak_thrust;
    const FopArc g = solve_fop(m, tc_, 86400.0, start_, target_, 3000.0, eop_->costate0, s);
    ASSERT_TRUE(g.converged) << ratio;
    const double saving = 1.0 - g.delta_v / eop_->delta_v;
    std::printf("T_max = %.3f x EOP peak (%.4f N): dv %.4f m/s, saving %.2f %%, %zu switches, on %.1f min:", ratio,
                s.thrust, g.delta_v, 100.0 * saving, g.switches.size(), g.on_time / 60.0);
    for (const auto& w : g.switches) std::printf(" %.4f", w.time * m.time_unit() / 86400.0);
    std::printf(" d\n");
    if (ratio < 1.1) {
      EXPECT_GE(saving, 0.098);
      EXPECT_LE(saving, 0.163);
      EXPECT_EQ(g.switches.size(), 4u);
    }
    EXPECT_GT(saving, previous);
    previous = saving;
  }
}

// The hard shoot at half the step (300 s): the switching times located in the integration and the
// Δv must not move (RKF7(8) at 600 s is converged far below the thesis's printed digits).
TEST_F(DaFopCycle, StepHalving) {
  const SeedModel& m = *model_;
  FopSettings fine;
  fine.arc_step = 300.0;
  const FopArc& f = *fop_;
  const FopArc g = solve_fop_bang_bang(m, tc_, 86400.0, start_, target_, 3000.0, f.costate0, f.mass_costate0, fine);
  ASSERT_TRUE(g.converged);
  ASSERT_EQ(g.switches.size(), f.switches.size());
  double dt = 0.0;
  for (std::size_t i = 0; i < f.switches.size(); ++i)
    dt = std::max(dt, std::abs(g.switches[i].time - f.switches[i].time) * m.time_unit());
  std::printf("step halving: switches move by %.3e s, dv by %.3e m/s\n", dt, g.delta_v - f.delta_v);
  EXPECT_LT(dt, 0.01);                                       // s (Table 4.2 prints 1e-8 d ≈ 1 ms; we ask 10 ms)
  EXPECT_NEAR(g.delta_v / f.delta_v, 1.0, 1e-8);
}

// Item 6, the DA expansion of the bang-bang arc (Carcano 2022 §4.3): at δ = 0 the map gives back the
// reference's costates and switching times; for a start off the reference, its costates and switches
// approach those of a direct bang-bang shoot from that start as the order grows.
TEST_F(DaFopCycle, MapOfTheBangBangArc) {
  const SeedModel& m = *model_;
  const FopArc& f = *fop_;
  ASSERT_TRUE(f.converged);
  // A start 300 m higher, 0.002° east and south, 5 mm/s outward.
  Vec6d d;
  d << 300.0 / m.length_unit(), 0.002 * constants::deg, -0.002 * constants::deg, 0.005 / m.velocity_unit(), 0.0, 0.0;
  const Vec6d start = start_ + d;
  const FopArc direct = solve_fop_bang_bang(m, tc_, 86400.0, start, target_, 3000.0, f.costate0, f.mass_costate0);
  ASSERT_TRUE(direct.converged);
  ASSERT_EQ(direct.switches.size(), f.switches.size());
  double previous_costate = 1e300, previous_switch = 1e300, previous_miss = 1e300;
  for (int order : {1, 2}) {
    const FopMap map = build_fop_map(m, f, tc_, 86400.0, start_, 3000.0, order);
    // δ = 0: the reference (to the difference of the DA segments' steps, cut at the switches, from the
    // double grid's).
    const FopMapSolution at0 = evaluate_fop_map(map, start_, target_);
    const double c0 = (at0.costate0 - f.costate0).norm() / f.costate0.norm();
    double s0 = 0.0;
    for (std::size_t i = 0; i < f.switches.size(); ++i)
      s0 = std::max(s0, std::abs(at0.switch_times[i] - f.switches[i].time) * m.time_unit());
    EXPECT_LT(c0, 1e-8) << order;
    EXPECT_LT(s0, 1e-3) << order;  // s
    // Off the reference.
    const FopMapSolution sol = evaluate_fop_map(map, start, target_);
    const double ce = (sol.costate0 - direct.costate0).norm() / direct.costate0.norm();
    double se = 0.0;
    for (std::size_t i = 0; i < f.switches.size(); ++i)
      se = std::max(se, std::abs(sol.switch_times[i] - direct.switches[i].time) * m.time_unit());
    const FopArc flown = propagate_fop_bang_bang(m, tc_, 86400.0, start, sol.costate0, sol.mass_costate0, target_, 3000.0);
    const Vec6d e = flown.final_state - target_;
    const double miss = std::hypot(e[0], std::hypot(e[1], e[2])) * m.length_unit();  // ≈ position miss
    std::printf("FOP map order %d: at 0 costate %.2e rel, switches %.2e s; off: costate %.2e rel, switches %.3f s, "
                "flown position miss %.3f m (direct switches moved up to %.1f s)\n",
                order, c0, s0, ce, se, miss,
                [&] {
                  double w = 0.0;
                  for (std::size_t i = 0; i < f.switches.size(); ++i)
                    w = std::max(w, std::abs(direct.switches[i].time - f.switches[i].time) * m.time_unit());
                  return w;
                }());
    EXPECT_LT(ce, previous_costate);
    EXPECT_LT(se, previous_switch);
    EXPECT_LT(miss, previous_miss);  // the arc flown by the map's costates and the bang-bang law
    previous_miss = miss;
    previous_costate = ce;
    previous_switch = se;
  }
}

}  // namespace
