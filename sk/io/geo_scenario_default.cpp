// The embedded default scenario: the text of examples/geo-default.toml, verbatim (a unit test
// checks that both are identical; regenerate this file when the example changes).
#include "sk/io/geo_scenario.hpp"

namespace sk::io {

std::string_view default_geo_scenario_text() {
  static constexpr std::string_view text = R"SKTOML(# stationkeep GEO station keeping: the default scenario (embedded in the tool; `stationkeep run`
# without a file runs exactly this). One year of conventional station keeping of the seed-002
# reference satellite at 19.2°E: Tables 4.2–4.4, the 14-day schedule of Fig. 4.3, Table 4.5 "conv".
# Units are part of the key names; unknown keys are rejected.

name = "geo-default"

[time]
epoch = "2010-03-01T10:00:00"    # UTC
duration_days = 364

[slot]
longitude_deg = 19.2
half_width_longitude_deg = 0.1
half_width_latitude_deg = 0.1

# Osculating synchronous elements relative to the slot at the epoch (seed-002 eq. 2.6, Table 4.3).
[initial_state]
dn_rad_s = -6.9e-9
ex = -8.9e-5
ey = 2.8e-4
ix_rad = 8.8e-4
iy_rad = -1.2e-4
dL_rad = 8.4e-5

[spacecraft]                     # seed-002 Table 4.4
mass_kg = 3000.0
srp_area_m2 = 120.0
cr = 1.2
propellant_kg = 400.0
mass_depletion = false           # seed-002 keeps the mass constant

[thrusters]
layout = "REF"                   # REF (N, S, E, W) | A | B | canted (then gamma_deg, beta_deg)
thrust_n = 10.0                  # per thruster
min_on_time_s = 0.1
isp_s = 290.0                    # bipropellant; only the propellant figure depends on it

[strategy]
planner = "conventional"         # seed-002 §4.1.2 (Eckstein), eqs. 4.1–4.10
# one entry per day of the repeating cycle: "OD" orbit determination (plans are made), "NS"
# north-south burn day, "EW" east-west burn day, "-" nothing
schedule = ["OD", "NS", "OD", "EW", "-", "-", "-", "-", "-", "OD", "EW", "-", "-", "-"]
spp_radius = 2.0e-4              # mean eccentricity circle of the sun-pointing-perigee strategy
ew_cycle_days = 7                # EW targets: mean ΔL = 0 and e on the SPP circle 7 days after the EW day starts
ns_target_delay_days = 1         # NS target: mean i = 0 at the end of the NS day
use_south_thruster = false       # seed-002 §4.4.1 uses the North thruster only
# "mean" elements the targets refer to: luni_solar_filtered = one-day average minus the long-period
# luni-solar terms left uncontrolled (seed-002 §2.4, Table 2.1); daily_average = one-day average only
mean_elements = "luni_solar_filtered"

[orbit_determination]
model = "perfect"                # perfect | covariance (seed-002 Table 2.5 unless covariance_rtn is given)
seed = 1

[force_model]                    # seed-002 Table 4.2
gravity_degree = 10
gravity_order = 10
sun = true
moon = true
srp = true
eclipses = true
step_s = 108.0                   # fixed-step RK4

[output]
directory = "out/geo-default"
timeline_step_s = 3600.0
ephemeris_step_s = 3600.0
)SKTOML";
  return text;
}

}  // namespace sk::io
