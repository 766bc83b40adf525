#!/usr/bin/env python3
"""The per-cycle reports of the DA planner (Carcano 2022 §3, issue #13 item 7), end to end.

Reads the results directory of a `stationkeep run` with planner = "da" and checks da_cycles.csv and
da_thrust.csv against the other files of the run, each from a different path of the code:

- the columns of both files (docs/models.md "Per-cycle reports of the DA planner");
- one da_cycles.csv row per plan (plans.csv) and the expected number of cycles;
- da_thrust.csv: per cycle, the plan epoch, every point of the 600-s metric grid strictly inside the
  arc, and the arc's end (the row count follows from the epochs alone);
- the ΔV column sums to the summary's dv_total_mps (to the CSV's 1e-6 m/s rounding per row);
- each cycle's propellant (the truth's integrated mass) equals Σ F·t/(I_sp g0) of the cycle's
  burns in maneuvers.csv (the closed-form mass flow of a constant-thrust burn, the rocket equation's
  ṁ = −F/(I_sp g0)), to 2e-6 kg (the CSVs print 1e-6 kg and 1e-6 s); the column sums to the
  summary's propellant_kg;
- m(t) of da_thrust.csv falls over each arc by that cycle's propellant, and never rises;
- each cycle's ΔV against the rocket equation from its start mass and propellant,
  I_sp g0 ln(m0 / (m0 − M_b)): the burns' ΔV are F·t/m at each piece's planned mass, which differs from
  the integral of F/m by at most ΔV · (one piece's propellant) / m ≈ 1e-5 relative; asserted to 1e-4;
- T(t) of da_thrust.csv is the thrust of the maneuvers.csv burn executing at that epoch, and u = T/m;
- the first arc's target error: the OEM's truth state at the first arc's end (the run's epoch plus
  one day falls on the OEM's hourly grid) against the target of plans.csv (target_gcrf_*), to 1 mm
  (the OEM prints 1e-6 m, plans.csv 10 significant digits, ≈ 4 mm on 42 000 km: so 1 cm);
- the band times: the east and west times together, and the north and south times together, never
  exceed the summary's time_outside_box_s (a sample is beyond at most one edge of each band), and all
  eight together are at least it (a sample outside the box is beyond some edge).

- each edge's time against the hourly timeline.csv, to an hour per crossing of the edge.

Usage: da_cycles_check.py RESULTS_DIR EXPECTED_CYCLES ISP_S HALF_WIDTH_LON_DEG HALF_WIDTH_LAT_DEG
"""
import csv
import json
import math
import sys
from datetime import datetime

G0 = 9.80665
METRIC_STEP = 600.0


def parse(t):
    return datetime.fromisoformat(t.rstrip("Z"))


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def rows(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def main():
    directory, expected_cycles, isp = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
    ve = isp * G0
    summary = json.load(open(directory + "/summary.json"))
    sat = summary["satellites"][0]
    start = parse(summary["start_utc"])
    cycle_columns = ["satellite", "cycle", "plan_utc", "arc_end_utc", "cycle_end_utc", "target_position_error_m",
                     "target_velocity_error_mps", "thrust_outside_east_s", "thrust_outside_west_s",
                     "thrust_outside_north_s", "thrust_outside_south_s", "drift_outside_east_s",
                     "drift_outside_west_s", "drift_outside_north_s", "drift_outside_south_s", "dv_mps",
                     "propellant_kg", "mass_start_kg", "peak_thrust_requested_n", "peak_thrust_executed_n",
                     "plan_cpu_s"]
    thrust_columns = ["satellite", "cycle", "epoch_utc", "thrust_n", "accel_mps2", "dir_r", "dir_t", "dir_n", "mass_kg"]
    header, cycles = rows(directory + "/da_cycles.csv")
    check(header == cycle_columns, "da_cycles.csv columns: %s" % header)
    header, samples = rows(directory + "/da_thrust.csv")
    check(header == thrust_columns, "da_thrust.csv columns: %s" % header)
    _, burns = rows(directory + "/maneuvers.csv")
    _, plans = rows(directory + "/plans.csv")
    plan_epochs = sorted({p["epoch_utc"] for p in plans})
    check(len(cycles) == expected_cycles, "%d cycles, expected %d" % (len(cycles), expected_cycles))
    check([c["plan_utc"] for c in cycles] == plan_epochs, "the cycles are not the plans of plans.csv")
    check(sat["plans"] == len(cycles), "summary plans %d, cycles %d" % (sat["plans"], len(cycles)))

    dv_sum = sum(float(c["dv_mps"]) for c in cycles)
    check(abs(dv_sum - sat["dv_total_mps"]) <= 1e-6 * len(cycles) + 1e-9,
          "sum of dv_mps %.9f, summary %.9f" % (dv_sum, sat["dv_total_mps"]))
    check(sat["dv_total_mps"] > 0.1, "no thrust flown: %g m/s" % sat["dv_total_mps"])
    prop_sum = 0.0
    for c in cycles:
        k = c["cycle"]
        t0, t1, tend = parse(c["plan_utc"]), parse(c["arc_end_utc"]), parse(c["cycle_end_utc"])
        mine = [s for s in samples if s["cycle"] == k]
        # The plan epoch, the metric grid strictly inside the arc, the arc's end.
        a = (t0 - start).total_seconds() / METRIC_STEP
        b = (t1 - start).total_seconds() / METRIC_STEP
        inside = math.ceil(b - 1e-6) - math.floor(a + 1e-6) - 1
        check(len(mine) == inside + 2, "cycle %s: %d samples, expected %d" % (k, len(mine), inside + 2))
        check(parse(mine[0]["epoch_utc"]) == t0 and parse(mine[-1]["epoch_utc"]) == t1,
              "cycle %s: the samples do not span the arc" % k)
        masses = [float(s["mass_kg"]) for s in mine]
        check(all(m1 <= m0 + 1e-9 for m0, m1 in zip(masses, masses[1:])), "cycle %s: m(t) rises" % k)
        prop = float(c["propellant_kg"])
        prop_sum += prop
        check(abs(masses[0] - float(c["mass_start_kg"])) <= 2e-6, "cycle %s: m(t0) is not mass_start_kg" % k)
        check(abs((masses[0] - masses[-1]) - prop) <= 2e-6,
              "cycle %s: m(t) falls by %.6f kg, propellant %.6f kg" % (k, masses[0] - masses[-1], prop))
        cycle_burns = [x for x in burns if t0 <= parse(x["start_utc"]) < tend]
        flow = sum(float(x["thrust_n"]) * float(x["duration_s"]) for x in cycle_burns) / ve
        check(abs(flow - prop) <= 2e-6, "cycle %s: propellant %.6f kg, sum F t / (Isp g0) %.6f kg" % (k, prop, flow))
        m0 = float(c["mass_start_kg"])
        rocket = ve * math.log(m0 / (m0 - prop))
        dv = float(c["dv_mps"])
        check(abs(dv - rocket) <= 1e-4 * rocket, "cycle %s: dv %.6f m/s, rocket equation %.6f m/s" % (k, dv, rocket))
        peak = max((float(x["thrust_n"]) for x in cycle_burns), default=0.0)
        check(abs(peak - float(c["peak_thrust_executed_n"])) <= 1e-5, "cycle %s: executed peak" % k)
        for s in mine:
            e = parse(s["epoch_utc"])
            active = [x for x in cycle_burns
                      if -1e-3 <= (e - parse(x["start_utc"])).total_seconds() < float(x["duration_s"]) - 1e-3]
            want = float(active[0]["thrust_n"]) if active else 0.0
            check(abs(float(s["thrust_n"]) - want) <= 1e-5 * max(1.0, want),
                  "cycle %s at %s: thrust %s N, maneuvers.csv %g N" % (k, s["epoch_utc"], s["thrust_n"], want))
            mass = float(s["mass_kg"])
            check(abs(float(s["accel_mps2"]) - float(s["thrust_n"]) / mass) <= 1e-6 * float(s["accel_mps2"]) + 1e-15,
                  "cycle %s: u is not T/m" % k)
    ew = sum(float(c[p + "_outside_" + e + "_s"]) for c in cycles for p in ("thrust", "drift") for e in ("east", "west"))
    ns = sum(float(c[p + "_outside_" + e + "_s"]) for c in cycles for p in ("thrust", "drift") for e in ("north", "south"))
    outside = sat["time_outside_box_s"]
    check(ew <= outside + 0.1 * len(cycles) and ns <= outside + 0.1 * len(cycles),
          "east+west %.1f s, north+south %.1f s, summary outside %.1f s" % (ew, ns, outside))
    check(ew + ns >= outside - 0.1 * len(cycles), "band times %.1f s below the summary's %.1f s" % (ew + ns, outside))
    # Each edge's time (thrust and drift together) against the hourly timeline.csv: each hourly sample
    # beyond the edge stands for the hour before it, so the two agree to an hour per entry into or
    # exit from the edge's side (counted on the timeline), plus an hour at each end.
    half_lon, half_lat = float(sys.argv[4]), float(sys.argv[5])
    _, timeline = rows(directory + "/timeline.csv")
    beyond = {"east": lambda t: float(t["longitude_deg"]) > half_lon, "west": lambda t: float(t["longitude_deg"]) < -half_lon,
              "north": lambda t: float(t["latitude_deg"]) > half_lat, "south": lambda t: float(t["latitude_deg"]) < -half_lat}
    for edge, outside_edge in beyond.items():
        flags = [outside_edge(t) for t in timeline]
        hourly = 3600.0 * sum(flags[1:])
        crossings = sum(a != b for a, b in zip(flags, flags[1:]))
        metric = sum(float(c[p + "_outside_" + edge + "_s"]) for c in cycles for p in ("thrust", "drift"))
        check(abs(metric - hourly) <= 3600.0 * (crossings + 2),
              "%s edge: %.0f s on the metric grid, %.0f s on the hourly timeline (%d crossings)" % (edge, metric, hourly, crossings))
    check(abs(prop_sum - sat["propellant_kg"]) <= 2e-6 * len(cycles),
          "sum of propellant_kg %.6f, summary %.6f" % (prop_sum, sat["propellant_kg"]))

    # The first arc against the OEM's truth at its end.
    first = cycles[0]
    t1 = parse(first["arc_end_utc"])
    target = [float(next(p["value"] for p in plans if p["epoch_utc"] == first["plan_utc"] and p["key"] == key))
              for key in ("target_gcrf_x_m", "target_gcrf_y_m", "target_gcrf_z_m")]
    truth = None
    for line in open(directory + "/ephemeris.oem"):
        parts = line.split()
        if len(parts) == 7 and parts[0][:4].isdigit() and "T" in parts[0]:
            if parse(parts[0]) == t1:
                truth = [float(v) * 1e3 for v in parts[1:4]]
                break
    check(truth is not None, "the OEM has no state at the first arc's end %s" % first["arc_end_utc"])
    error = math.sqrt(sum((a - b) ** 2 for a, b in zip(truth, target)))
    check(abs(error - float(first["target_position_error_m"])) <= 1e-2,
          "first arc: OEM truth − target %.4f m, da_cycles.csv %s m" % (error, first["target_position_error_m"]))
    for c in cycles:
        print("cycle %s: plan %s, dv %s m/s, propellant %s kg, target error %s m / %s m/s, peak requested %s N, "
              "executed %s N, cpu %s s, outside thrust E/W/N/S %s/%s/%s/%s s, drift %s/%s/%s/%s s" % (
                  c["cycle"], c["plan_utc"], c["dv_mps"], c["propellant_kg"], c["target_position_error_m"],
                  c["target_velocity_error_mps"], c["peak_thrust_requested_n"], c["peak_thrust_executed_n"],
                  c["plan_cpu_s"], c["thrust_outside_east_s"], c["thrust_outside_west_s"],
                  c["thrust_outside_north_s"], c["thrust_outside_south_s"], c["drift_outside_east_s"],
                  c["drift_outside_west_s"], c["drift_outside_north_s"], c["drift_outside_south_s"]))
    print("da cycles: OK")


if __name__ == "__main__":
    main()
