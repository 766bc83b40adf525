#!/usr/bin/env python3
"""Builds a planted object of the screening examples: an object on a collision course with a
satellite's truth trajectory, so that the run's conjunction pipeline has a known conjunction to find.

At the TCA the object is RADIAL_OFFSET metres radially above the satellite's truth state (read from
the run's ephemeris.oem) and moves on an orbit whose plane is turned by PLANE_TURN degrees about the
radial axis, so the relative velocity has no radial part and the closest approach is exactly there,
at that miss distance. Its ephemeris is two-body motion from that state (accelerations written with
each state, so the OEM's interpolation is two-body too) over [START, STOP] every STEP seconds, with
a diagonal RTN covariance of the given 1-sigma sizes.

examples/geo-screening.toml: 50 m above the default year's truth at 2010-07-20T12:00 UTC (week 20),
plane turned by 5 degrees (about 270 m/s, mostly cross-track, as a drifting inclined object of the
GEO belt passes):

    stationkeep run examples/geo-default.toml --output /tmp/geo-default
    python3 examples/conjunctions/make_planted_object.py /tmp/geo-default/ephemeris.oem \\
        examples/conjunctions/planted-object.oem --scenario geo-screening --tca 2010-07-20T12:00:00 \\
        --start 2010-07-15T12:00:00 --stop 2010-07-24T12:00:00 --step 600 --radial-offset 50 \\
        --plane-turn 5 --sigma-rtn 100 1000 100 --name PLANTED-DEBRIS --id 2010-900A

examples/leo-screening.toml: 30 m above mission B1's truth (examples/leo-b1.toml) at
2026-03-21T06:00 UTC, plane turned by 30 degrees (about 3.9 km/s, a crossing LEO debris):

    stationkeep run examples/leo-b1.toml --output /tmp/leo-b1
    python3 examples/conjunctions/make_planted_object.py /tmp/leo-b1/ephemeris.oem \\
        examples/conjunctions/planted-leo-object.oem --scenario leo-screening --tca 2026-03-21T06:00:00 \\
        --start 2026-03-19T06:00:00 --stop 2026-03-23T06:00:00 --step 120 --radial-offset 30 \\
        --plane-turn 30 --sigma-rtn 50 300 50 --name PLANTED-LEO-DEBRIS --id 2026-900A

The background catalogues are seeded synthetic ones:

    stationkeep conjunction synthetic --geo 500 --seed 2010 --epoch 2010-02-28T00:00:00 \\
        --output examples/conjunctions/geo-belt-500.tle
    stationkeep conjunction synthetic --leo 2000 --seed 2026 --epoch 2026-02-28T00:00:00 \\
        --output examples/conjunctions/leo-shells-2000.tle
"""
import datetime as dt
import argparse
import math

MU = 3.986004418e14  # m^3/s^2 (EGM2008/IERS 2010, the project's GM)


def read_state(oem_path, epoch):
    with open(oem_path) as f:
        for line in f:
            if line.startswith(epoch):
                v = [float(x) * 1e3 for x in line.split()[1:7]]
                return v[:3], v[3:]
    raise SystemExit(f"{oem_path}: no state at {epoch}")


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def unit(a):
    n = norm(a)
    return [x / n for x in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def rotate(v, axis, angle):
    """Rodrigues: v turned by `angle` about the unit vector `axis`."""
    c, s = math.cos(angle), math.sin(angle)
    k = cross(axis, v)
    d = dot(axis, v)
    return [v[i] * c + k[i] * s + axis[i] * d * (1 - c) for i in range(3)]


def kepler(r0, v0, t):
    """Two-body state t seconds after (r0, v0): Lagrange f and g with the eccentric-anomaly change."""
    rn, vn = norm(r0), norm(v0)
    a = 1.0 / (2.0 / rn - vn * vn / MU)
    n = math.sqrt(MU / a**3)
    sigma = dot(r0, v0) / math.sqrt(MU)
    m = n * t
    de = m
    for _ in range(50):
        f = de + sigma / math.sqrt(a) * (1 - math.cos(de)) - (1 - rn / a) * math.sin(de) - m
        fp = 1 + sigma / math.sqrt(a) * math.sin(de) - (1 - rn / a) * math.cos(de)
        step = f / fp
        de -= step
        if abs(step) < 1e-15:
            break
    r = a + (rn - a) * math.cos(de) + sigma * math.sqrt(a) * math.sin(de)
    f = 1 - a / rn * (1 - math.cos(de))
    g = a * sigma / math.sqrt(MU) * (1 - math.cos(de)) + rn * math.sqrt(a / MU) * math.sin(de)
    fd = -math.sqrt(MU * a) / (r * rn) * math.sin(de)
    gd = 1 - a / r * (1 - math.cos(de))
    pos = [f * r0[i] + g * v0[i] for i in range(3)]
    vel = [fd * r0[i] + gd * v0[i] for i in range(3)]
    return pos, vel


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("truth_oem", help="the satellite's truth ephemeris (a run's ephemeris.oem)")
    p.add_argument("output", help="the planted object's OEM")
    p.add_argument("--scenario", required=True, help="the example it is planted for (for the comment)")
    p.add_argument("--tca", required=True, help="UTC, a state epoch of the truth ephemeris")
    p.add_argument("--start", required=True)
    p.add_argument("--stop", required=True)
    p.add_argument("--step", type=float, required=True, help="s")
    p.add_argument("--radial-offset", type=float, required=True, help="m")
    p.add_argument("--plane-turn", type=float, required=True, help="deg")
    p.add_argument("--sigma-rtn", type=float, nargs=3, required=True, help="m")
    p.add_argument("--name", required=True)
    p.add_argument("--id", required=True)
    a = p.parse_args()
    tca_text = dt.datetime.fromisoformat(a.tca).isoformat() + ".000000"
    tca = dt.datetime.fromisoformat(a.tca)
    start, stop = dt.datetime.fromisoformat(a.start), dt.datetime.fromisoformat(a.stop)
    r, v = read_state(a.truth_oem, tca_text)
    radial = unit(r)
    r_obj = [r[i] + a.radial_offset * radial[i] for i in range(3)]
    v_obj = rotate(v, radial, math.radians(a.plane_turn))
    lines = [
        "CCSDS_OEM_VERS = 2.0",
        f"COMMENT planted object of examples/{a.scenario}.toml (examples/conjunctions/make_planted_object.py):",
        f"COMMENT {a.radial_offset:g} m radially above the satellite's truth at {tca_text} UTC, plane turned by",
        f"COMMENT {a.plane_turn:g} deg about the radial axis; two-body motion",
        f"CREATION_DATE = {start.isoformat()}.000",
        "ORIGINATOR = stationkeep-example",
        "",
        "META_START",
        f"OBJECT_NAME = {a.name}",
        f"OBJECT_ID = {a.id}",
        "CENTER_NAME = EARTH",
        "REF_FRAME = GCRF",
        "TIME_SYSTEM = UTC",
        f"START_TIME = {start.isoformat()}.000000",
        f"STOP_TIME = {stop.isoformat()}.000000",
        "META_STOP",
        "",
    ]
    t = start
    while t <= stop:
        p, w = kepler(r_obj, v_obj, (t - tca).total_seconds())
        rn = norm(p)
        acc = [-MU * x / rn**3 for x in p]
        vals = [x / 1e3 for x in p] + [x / 1e3 for x in w] + [x / 1e3 for x in acc]
        lines.append(t.isoformat() + ".000000 " + " ".join(f"{x:.12e}" for x in vals))
        t += dt.timedelta(seconds=a.step)
    lines += ["", "COVARIANCE_START", f"EPOCH = {tca_text}", "COV_REF_FRAME = RTN"]
    var = [s * s / 1e6 for s in a.sigma_rtn]  # km^2
    n_rad_s = math.sqrt(MU / norm(r_obj) ** 3)
    rows = []
    for i in range(6):
        row = []
        for j in range(i + 1):
            if i == j:
                row.append(var[i] if i < 3 else var[i - 3] * n_rad_s**2)
            else:
                row.append(0.0)
        rows.append(" ".join(f"{x:.6e}" for x in row))
    lines += rows + ["COVARIANCE_STOP", ""]
    with open(a.output, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
