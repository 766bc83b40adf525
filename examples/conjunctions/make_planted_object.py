#!/usr/bin/env python3
"""Builds the planted object of examples/geo-screening.toml.

The object crosses the default satellite's truth trajectory (examples/geo-default.toml, seed 1) at
2010-07-20T12:00:00 UTC, week 20 of the year: at that epoch it is 50 m radially above the satellite
and moves on an orbit whose plane is turned by 5 degrees about the radial axis, so that it passes
the satellite at about 270 m/s, mostly cross-track, as a drifting inclined object of the GEO belt
does. Its ephemeris is two-body motion from that state (accelerations written with each state, so
the OEM's interpolation is two-body too), from 2010-07-15T12:00 to 2010-07-24T12:00 every 600 s,
with an RTN covariance (1-sigma 100 m radial, 1 km in-track, 100 m cross-track).

    stationkeep run examples/geo-default.toml --output /tmp/geo-default
    python3 examples/conjunctions/make_geo_screening.py /tmp/geo-default/ephemeris.oem \\
        examples/conjunctions/planted-object.oem

The belt itself is a seeded synthetic catalogue:

    stationkeep conjunction synthetic --geo 500 --seed 2010 --epoch 2010-02-28T00:00:00 \\
        --output examples/conjunctions/geo-belt-500.tle
"""
import datetime as dt
import math
import sys

MU = 3.986004418e14  # m^3/s^2 (EGM2008/IERS 2010, the project's GM)
TCA = "2010-07-20T12:00:00.000000"
START = dt.datetime(2010, 7, 15, 12)
STOP = dt.datetime(2010, 7, 24, 12)
STEP_S = 600.0
RADIAL_OFFSET_M = 50.0
PLANE_TURN_DEG = 5.0
SIGMA_RTN_M = (100.0, 1000.0, 100.0)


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
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    r, v = read_state(sys.argv[1], TCA)
    radial = unit(r)
    r_obj = [r[i] + RADIAL_OFFSET_M * radial[i] for i in range(3)]
    v_obj = rotate(v, radial, math.radians(PLANE_TURN_DEG))
    tca = dt.datetime(2010, 7, 20, 12)
    lines = [
        "CCSDS_OEM_VERS = 2.0",
        "COMMENT planted object of examples/geo-screening.toml (examples/conjunctions/make_geo_screening.py):",
        f"COMMENT {RADIAL_OFFSET_M:g} m radially above the geo-default truth at {TCA} UTC, plane turned by",
        f"COMMENT {PLANE_TURN_DEG:g} deg about the radial axis; two-body motion",
        "CREATION_DATE = 2010-07-15T12:00:00.000",
        "ORIGINATOR = stationkeep-example",
        "",
        "META_START",
        "OBJECT_NAME = PLANTED-DEBRIS",
        "OBJECT_ID = 2010-900A",
        "CENTER_NAME = EARTH",
        "REF_FRAME = GCRF",
        "TIME_SYSTEM = UTC",
        f"START_TIME = {START.isoformat()}.000000",
        f"STOP_TIME = {STOP.isoformat()}.000000",
        "META_STOP",
        "",
    ]
    t = START
    while t <= STOP:
        p, w = kepler(r_obj, v_obj, (t - tca).total_seconds())
        rn = norm(p)
        acc = [-MU * x / rn**3 for x in p]
        vals = [x / 1e3 for x in p] + [x / 1e3 for x in w] + [x / 1e3 for x in acc]
        lines.append(t.isoformat() + ".000000 " + " ".join(f"{x:.12e}" for x in vals))
        t += dt.timedelta(seconds=STEP_S)
    lines += ["", "COVARIANCE_START", f"EPOCH = {TCA}", "COV_REF_FRAME = RTN"]
    var = [s * s / 1e6 for s in SIGMA_RTN_M]  # km^2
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
    with open(sys.argv[2], "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
