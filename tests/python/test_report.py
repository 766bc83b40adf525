"""The reports (issue #18), checked as a person would: each report.html is self-contained (plotly.js
of Debian python3-plotly inlined, no external resource), headless Chromium renders it with no console
message and no empty plot, and the numbers read back from the rendered page (what plotly holds for
each plot, written by the page itself when opened as report.html#plotted) are the numbers of the
files they came from, or of an independent computation from those files (NumPy on ephemeris.oem,
the CDM's own Mahalanobis distance).

Kinds: a 28-day run of the default scenario, a 28-day run of the four-satellite fleet
(examples/geo-fleet-4-inhomogeneous.toml), `stationkeep conjunction assess --report` on
examples/cam-leo-event1.cdm, and `stationkeep report` of a small `cam design` grid on examples/cam-leo-event1.cdm."""

import csv
import html
import json
import math
import os
import re
import shutil
import subprocess
import tomllib

import numpy as np
import pytest

import stationkeep as sk

from conftest import shared_data

PLOTLY_JS = "/usr/share/python3-plotly/plotly.js"
CHROMIUM = shutil.which("chromium")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="Debian chromium not installed (scripts/setup.sh)")


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def run_cli(cli, *args):
    return subprocess.run([cli, *map(str, args)], check=True, capture_output=True, text=True)


@pytest.fixture(scope="module")
def run_report(tmp_path_factory, cli):
    tmp = tmp_path_factory.mktemp("run")
    text = sk.default_scenario_text().replace("duration_days = 364", "duration_days = 28")
    (tmp / "short.toml").write_text(text)
    out = tmp / "out"
    run_cli(cli, "run", tmp / "short.toml", "-q", "-o", out)
    r = run_cli(cli, "report", out)
    assert "report.html" in r.stdout
    return out


@pytest.fixture(scope="module")
def fleet_report(tmp_path_factory, cli, source_dir):
    tmp = tmp_path_factory.mktemp("fleet")
    text = open(os.path.join(source_dir, "examples", "geo-fleet-4-inhomogeneous.toml")).read()
    assert "duration_days = 364" in text
    (tmp / "fleet.toml").write_text(text.replace("duration_days = 364", "duration_days = 28"))
    out = tmp / "out"
    run_cli(cli, "run", tmp / "fleet.toml", "-q", "-o", out, "--report")
    return out, tomllib.loads(text)


@pytest.fixture(scope="module")
def conjunction_report(tmp_path_factory, cli, source_dir):
    tmp = tmp_path_factory.mktemp("conjunction")
    cdm = os.path.join(source_dir, "examples", "cam-leo-event1.cdm")  # Dani 2022's LEO event 1, HBR in the message
    page = tmp / "report.html"
    r = run_cli(cli, "conjunction", "assess", cdm, "--json", "--method", "foster,chan,alfano,max,montecarlo",
                "--samples", "20000", "--report", page)
    return page, json.loads(r.stdout)


@pytest.fixture(scope="module")
def cam_report(tmp_path_factory, cli, source_dir):
    tmp = tmp_path_factory.mktemp("cam")
    out = tmp / "cam"
    run_cli(cli, "cam", "design", os.path.join(source_dir, "examples", "cam-leo-event1.cdm"), "--dtheta1", "0.25:1.5:0.25",
            "--dtheta2", "0.25:1:0.25", "-o", out)
    run_cli(cli, "report", out)
    return out


def rendered(page, tmp_path, screenshot=None, height=3000):
    """Opens page#plotted in headless Chromium: (console messages, the page's read-back plot list)."""
    common = [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
              f"--user-data-dir={tmp_path / 'chromium-profile'}", "--virtual-time-budget=20000"]
    r = subprocess.run(common + ["--dump-dom", f"file://{page}#plotted"], capture_output=True, text=True, timeout=300)
    console = [line for line in r.stderr.splitlines() if ":CONSOLE" in line]
    m = re.search(r'<pre id="plotted">(.*?)</pre>', r.stdout, re.S)
    assert m, "the page did not finish drawing its plots"
    if screenshot:
        subprocess.run(common + [f"--screenshot={screenshot}", f"--window-size=1200,{height}", f"file://{page}"],
                       capture_output=True, timeout=300, check=True)
        assert os.path.getsize(screenshot) > 10000
        # SK_REPORT_SCREENSHOTS=docs/img keeps them (how docs/img/report-*.png were made).
        if os.environ.get("SK_REPORT_SCREENSHOTS"):
            shutil.copy(screenshot, os.path.join(os.environ["SK_REPORT_SCREENSHOTS"], "report-" + os.path.basename(screenshot)))
    return console, {p["id"]: p for p in json.loads(html.unescape(m.group(1)))}


def check_drawn(console, plots, expected_ids):
    assert console == []
    assert sorted(plots) == sorted(expected_ids)
    for pid, p in plots.items():
        assert p["marks"] > 0, f"plot {pid} is empty"
        assert all(len(t.get("x") or t.get("y") or t.get("z") or []) > 0 for t in p["traces"]), f"plot {pid} has an empty trace"


def trace(plot, name):
    found = [t for t in plot["traces"] if t["name"] == name]
    assert len(found) == 1, (name, [t["name"] for t in plot["traces"]])
    return found[0]


def circle(t):
    """Centre and radius of a window polygon; asserts it is a circle to 1e-12 relative."""
    x, y = np.array(t["x"]), np.array(t["y"])
    c = np.array([x[:-1].mean(), y[:-1].mean()])
    r = np.hypot(x - c[0], y - c[1])
    assert np.ptp(r) <= 1e-12 * r.mean()
    return c, r.mean()


def test_self_contained(run_report):
    text = (run_report / "report.html").read_text()
    with open(PLOTLY_JS) as f:
        plotly = f.read()
    assert plotly.replace("</script", "<\\/script") in text  # inlined whole
    assert not re.search(r"<(script|link|img|iframe)[^>]*\b(src|href)\s*=", text, re.I)


def test_bad_results_directory_is_an_input_error(tmp_path, cli):
    (tmp_path / "summary.json").write_text("{}")
    r = subprocess.run([cli, "report", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 2 and "summary.json" in r.stderr and "satellites" in r.stderr


def test_bad_safety_distance_is_refused(run_report, cli):
    for bad in ["nan", "0", "-1", "1e9", "5km", ""]:
        r = subprocess.run([cli, "report", str(run_report), "--safety-distance-km", bad], capture_output=True, text=True)
        assert r.returncode != 0 and "--safety-distance-km" in r.stderr, bad


def test_bad_timeline_row_names_file_line_and_column(run_report, tmp_path, cli):
    bad = tmp_path / "bad"
    shutil.copytree(run_report, bad)
    lines = (bad / "timeline.csv").read_text().splitlines()
    fields = lines[5].split(",")
    fields[4] = "nan"  # dn_rad_s is not plotted; ex (column 5) is
    fields[5] = "nan"
    lines[5] = ",".join(fields)
    (bad / "timeline.csv").write_text("\n".join(lines) + "\n")
    r = subprocess.run([cli, "report", str(bad)], capture_output=True, text=True)
    assert r.returncode == 2
    assert f"{bad / 'timeline.csv'}:6" in r.stderr and "ex" in r.stderr and "'nan' is not a finite number" in r.stderr


def test_run_report_flag_writes_the_same_report(run_report, tmp_path, cli):
    # `stationkeep run --report` writes, beside the results, the page `stationkeep report` makes of
    # them: the same bytes, once the directory name (printed in the page) is the same.
    html_text = (run_report / "report.html").read_text()
    second = tmp_path / "out"
    r = run_cli(cli, "run", run_report.parent / "short.toml", "-q", "-o", second, "--report")
    assert "report.html" in r.stdout
    own = (second / "report.html").read_text()
    assert own.replace(str(second), "DIR") == html_text.replace(str(run_report), "DIR")


@needs_chromium
def test_run_report_plots_the_csv_numbers(run_report, tmp_path):
    console, plots = rendered(run_report / "report.html", tmp_path, tmp_path / "run.png")
    check_drawn(console, plots, ["box-0", "dv-0", "ontime-0", "e-0", "i-0"])
    tl = rows(run_report / "timeline.csv")
    mv = rows(run_report / "maneuvers.csv")
    epochs = [r["epoch_utc"] for r in tl]
    lon = trace(plots["box-0"], "longitude deviation [deg]")
    assert lon["x"] == epochs and lon["y"] == [float(r["longitude_deg"]) for r in tl]
    assert trace(plots["box-0"], "latitude [deg]")["y"] == [float(r["latitude_deg"]) for r in tl]
    # The box lines are the default scenario's slot (0.1° half-widths).
    slot = sk.default_scenario().slots[0].slot
    deg = math.pi / 180
    lines = sorted({s["y0"] for s in plots["box-0"]["shapes"]})
    assert lines == sorted({-slot.longitude_half_width / deg, slot.longitude_half_width / deg,
                            -slot.latitude_half_width / deg, slot.latitude_half_width / deg})
    # ΔV per burn by purpose, cumulative sums, and every burn on the on-time timeline.
    for purpose in {r["purpose"] for r in mv}:
        mine = [r for r in mv if r["purpose"] == purpose]
        bars = trace(plots["dv-0"], f"ΔV {purpose} [m/s]")
        assert bars["x"] == [r["start_utc"] for r in mine] and bars["y"] == [float(r["dv_mps"]) for r in mine]
        cumulative = trace(plots["dv-0"], f"cumulative {purpose} [m/s]")["y"]
        assert cumulative == pytest.approx(np.cumsum([float(r["dv_mps"]) for r in mine]), rel=1e-12)
    on = plots["ontime-0"]["traces"]
    assert sum(len(t["x"]) for t in on) == len(mv)
    for t in on:
        mine = [r for r in mv if r["thruster"] == t["name"]]
        assert t["base"] == [r["start_utc"] for r in mine]
        assert t["x"] == [float(r["duration_s"]) * 1e3 for r in mine]  # ms on the date axis
    # e and i paths are timeline.csv's columns; the SPP circle is the default planner's r = 2e-4
    # about the origin, the latitude box |i| = 0.1°.
    e = trace(plots["e-0"], "e vector (osculating)")
    assert e["x"] == [float(r["ex"]) for r in tl] and e["y"] == [float(r["ey"]) for r in tl]
    i = trace(plots["i-0"], "i vector (osculating) [rad]")
    assert i["x"] == [float(r["ix_rad"]) for r in tl] and i["y"] == [float(r["iy_rad"]) for r in tl]
    c, r = circle(trace(plots["e-0"], "SPP circle, r = 0.0002"))
    assert np.allclose(c, 0, atol=1e-18) and r == pytest.approx(2e-4, rel=1e-12)
    [box] = [t for t in plots["i-0"]["traces"] if t["name"].startswith("latitude box")]
    c, r = circle(box)
    assert np.allclose(c, 0, atol=1e-18) and r == pytest.approx(slot.latitude_half_width, rel=1e-12)
    # The summary table is summary.json's.
    summary = json.loads((run_report / "summary.json").read_text())
    assert f"{summary['satellites'][0]['dv_total_mps']:.3f}" in (run_report / "report.html").read_text()


@needs_chromium
def test_fleet_report_pair_distances_and_sensor_angles(fleet_report, tmp_path):
    out, scenario = fleet_report
    console, plots = rendered(out / "report.html", tmp_path, tmp_path / "fleet.png", height=1900)  # the fleet section
    names = [s["name"] for s in scenario["satellite"]]
    per_sat = [f"{k}-{i}" for i in range(4) for k in ["box", "dv", "ontime", "e", "i"]]
    followers = [f"relative-{i}" for i in range(1, 4)]
    check_drawn(console, plots, per_sat + followers + ["pairs-distance", "pairs-radial-normal", "boresight-0"])
    oem = sk.read_oem(str(out / "ephemeris.oem"))
    seg = {s.object_name: s for s in oem.segments}
    pairs = {(r["first"], r["second"]): r for r in rows(out / "pairs.csv")}
    safety = [s["y0"] for s in plots["pairs-radial-normal"]["shapes"]]
    assert safety == [5.0]  # de Bruijn 2017 Table 3.1 C2
    for a in range(4):
        for b in range(a + 1, 4):
            pa, pb = seg[names[a]].states, seg[names[b]].states
            assert seg[names[a]].epochs == seg[names[b]].epochs
            d = np.linalg.norm(pa[:, :3] - pb[:, :3], axis=1) / 1e3
            t3 = trace(plots["pairs-distance"], f"{names[a]}–{names[b]}")
            # The OEM prints km to 9 decimals (1 µm): the page computed from those very numbers.
            assert t3["y"] == pytest.approx(d, abs=1e-8)
            # RTN of the first: R along r, N along r × v, T = N × R.
            r_hat = pa[:, :3] / np.linalg.norm(pa[:, :3], axis=1)[:, None]
            n_vec = np.cross(pa[:, :3], pa[:, 3:])
            n_hat = n_vec / np.linalg.norm(n_vec, axis=1)[:, None]
            rel = pb[:, :3] - pa[:, :3]
            rn = np.hypot(np.sum(rel * r_hat, axis=1), np.sum(rel * n_hat, axis=1)) / 1e3
            assert trace(plots["pairs-radial-normal"], f"{names[a]}–{names[b]}")["y"] == pytest.approx(rn, abs=1e-8)
            # pairs.csv's minimum is over the 600 s metric grid, which holds every hourly OEM epoch.
            assert min(t3["y"]) >= float(pairs[(names[a], names[b])]["min_distance_km"]) - 1e-5
    # The leader's two sensors (the scenario file's boresights and half-angles) against F1..F3.
    summary = json.loads((out / "summary.json").read_text())
    metrics = {m["name"]: m for m in summary["satellites"][0]["sensors"]}
    leader = seg[names[0]].states
    r_hat = leader[:, :3] / np.linalg.norm(leader[:, :3], axis=1)[:, None]
    n_vec = np.cross(leader[:, :3], leader[:, 3:])
    n_hat = n_vec / np.linalg.norm(n_vec, axis=1)[:, None]
    t_hat = np.cross(n_hat, r_hat)
    assert sorted(s["y0"] for s in plots["boresight-0"]["shapes"]) == sorted(
        s["half_angle_deg"] for s in scenario["satellite"][0]["sensor"])
    for sensor in scenario["satellite"][0]["sensor"]:
        b = np.array(sensor["boresight_rtn"]) / np.linalg.norm(sensor["boresight_rtn"])
        smallest = 180.0
        for other in names[1:]:
            rel = seg[other].states[:, :3] - leader[:, :3]
            rho = np.stack([np.sum(rel * r_hat, 1), np.sum(rel * t_hat, 1), np.sum(rel * n_hat, 1)], 1)
            ang = np.degrees(np.arccos(np.clip(rho @ b / np.linalg.norm(rho, axis=1), -1, 1)))
            plotted = trace(plots["boresight-0"], f"{sensor['name']} → {other}")["y"]
            assert plotted == pytest.approx(ang, abs=1e-6)  # mm states at ≥ 5 km: < 1e-5 deg
            smallest = min(smallest, min(plotted))
        assert smallest >= metrics[sensor["name"]]["min_off_boresight_deg"] - 1e-6
    # A follower's relative e window: the scenario's offset and radius.
    f1 = scenario["satellite"][1]["strategy"]["follow"]
    c, r = circle(trace(plots["relative-1"], f"Δe window, r = {f1['e_radius']:g}"))
    assert c == pytest.approx(f1["e_offset"], abs=1e-18) and r == pytest.approx(f1["e_radius"], rel=1e-12)


@needs_chromium
def test_conjunction_report_encounter_plane_and_pc(conjunction_report, tmp_path):
    page, assessed = conjunction_report
    console, plots = rendered(page, tmp_path, tmp_path / "conjunction.png", height=1400)
    check_drawn(console, plots, ["encounter-0", "pc-0"])
    [a] = assessed
    pc = plots["pc-0"]["traces"][0]
    assert dict(zip(pc["x"], pc["y"])) == {k: v for k, v in a["pc"].items()}
    miss = trace(plots["encounter-0"], f"miss vector, {a['miss_distance_m']:.1f} m")
    b = np.array([miss["x"][1], miss["y"][1]])
    assert np.linalg.norm(b) == pytest.approx(a["miss_distance_m"], rel=1e-9)
    # The 1σ ellipse b + L(cos t, sin t), LLᵀ = C, sampled evenly in t: C = 2 mean((p−b)(p−b)ᵀ). Its
    # squared Mahalanobis distance bᵀC⁻¹b is the assessment's (computed from the CDM, not the page).
    e1 = trace(plots["encounter-0"], "1σ combined covariance")
    p = np.stack([e1["x"][:-1], e1["y"][:-1]], 1) - b
    cov = 2 * p.T @ p / len(p)
    assert b @ np.linalg.solve(cov, b) == pytest.approx(a["mahalanobis_sq"], rel=1e-9)
    _, hbr = circle(trace(plots["encounter-0"], f"hard-body circle, {a['hard_body_radius_m']:g} m"))
    assert hbr == pytest.approx(a["hard_body_radius_m"], rel=1e-12)


@needs_chromium
def test_cam_report_dv_map_and_chosen_manoeuvre(cam_report, tmp_path):
    console, plots = rendered(cam_report / "report.html", tmp_path, tmp_path / "cam.png", height=1400)
    check_drawn(console, plots, ["cam-dv-map", "cam-thrust"])
    grid = rows(cam_report / "grid.csv")
    summary = json.loads((cam_report / "summary.json").read_text())
    heat = trace(plots["cam-dv-map"], "Δv [m/s]")
    x, y = heat["x"], heat["y"]
    assert sorted({float(g["dtheta1_deg"]) for g in grid}) == x
    assert sorted({float(g["dtheta2_deg"]) for g in grid}) == y
    for g in grid:
        z = heat["z"][y.index(float(g["dtheta2_deg"]))][x.index(float(g["dtheta1_deg"]))]
        assert z == (float(g["dv_mps"]) if g["constraint_met"] == "1" else None)
    # The chosen manoeuvre is the grid's cheapest point that meets the Pc limit.
    met = [g for g in grid if g["constraint_met"] == "1"]
    best = min(met, key=lambda g: float(g["dv_mps"]))
    star = [t for t in plots["cam-dv-map"]["traces"] if t["name"].startswith("chosen")][0]
    assert (star["x"][0], star["y"][0]) == (float(best["dtheta1_deg"]), float(best["dtheta2_deg"]))
    assert summary["dv_total_mps"] == pytest.approx(float(best["dv_mps"]), rel=1e-8)
    thrust = rows(cam_report / "thrust.csv")
    assert trace(plots["cam-thrust"], "|a| [m/s²]")["y"] == [float(r["a_norm_mps2"]) for r in thrust]


def test_conjunction_report_bad_path_is_refused_before_the_work(tmp_path, cli, source_dir):
    cdm = os.path.join(source_dir, "examples", "cam-leo-event1.cdm")
    for bad in [str(tmp_path / "missing" / "x.html"), "", str(tmp_path) + "/"]:
        r = subprocess.run([cli, "conjunction", "assess", cdm, "--report", bad], capture_output=True, text=True)
        assert r.returncode == 2, bad
        assert f"option --report '{bad}': expected a file name in an existing directory" in r.stderr
        assert r.stdout == ""  # nothing assessed


def test_bad_cam_directory_names_file_line_and_column(cam_report, tmp_path, cli):
    bad = tmp_path / "bad"
    shutil.copytree(cam_report, bad)
    lines = (bad / "grid.csv").read_text().splitlines()
    lines[2] = "nan" + lines[2][lines[2].index(","):]
    (bad / "grid.csv").write_text("\n".join(lines) + "\n")
    r = subprocess.run([cli, "report", str(bad)], capture_output=True, text=True)
    assert r.returncode == 2
    assert f"{bad / 'grid.csv'}:3: key 'dtheta1_deg': 'nan' is not a finite number" in r.stderr
    (bad / "thrust.csv").unlink()
    r = subprocess.run([cli, "report", str(bad)], capture_output=True, text=True)
    assert r.returncode == 2 and "thrust.csv" in r.stderr


@pytest.fixture(scope="module")
def campaign_report(tmp_path_factory, cli, source_dir):
    """`stationkeep campaign --report` of tests/cli/campaign/four.toml (2 slots × 2 runs of 28 days)."""
    out = tmp_path_factory.mktemp("campaign") / "out"
    r = run_cli(cli, "campaign", os.path.join(source_dir, "tests", "cli", "campaign", "four.toml"), "-o", out, "-q",
                "--report")
    assert f"report written to {out / 'report.html'}" in r.stdout
    return out


@needs_chromium
def test_campaign_report_boxes_hold_the_database_runs(campaign_report, tmp_path, cli):
    import sqlite3
    console, plots = rendered(campaign_report / "report.html", tmp_path, screenshot=tmp_path / "campaign.png")
    figures = ["dv_total_mps", "dv_ns_mps", "dv_ew_mps", "firings_total", "propellant_kg",
               "max_abs_longitude_offset_deg", "max_abs_latitude_deg", "time_outside_box_s"]
    check_drawn(console, plots, ["campaign-" + f for f in figures])
    with sqlite3.connect(campaign_report / "campaign.sqlite") as db:
        for f in figures:
            by_case = {}
            for p, v in db.execute(f"SELECT c.parameter_case, s.{f} FROM satellite_summary s "
                                   "JOIN cases c ON c.case_index = s.case_index"):
                by_case.setdefault(p, []).append(v)
            longitude = dict(db.execute("SELECT parameter_case, value FROM parameters WHERE path = 'slot.longitude_deg'"))
            plot = plots["campaign-" + f]
            assert [t["type"] for t in plot["traces"]] == ["box"] * 4
            for p, values in by_case.items():
                assert len(values) == 2  # two Monte Carlo runs per parameter case
                assert sorted(trace(plot, f"case {p}")["y"]) == sorted(values)
                # The marginal box of this case's slot longitude pools the cases with that value.
                pooled = sorted(v for q, vs in by_case.items() if longitude[q] == longitude[p] for v in vs)
                assert sorted(trace(plot, f"slot.longitude_deg = {longitude[p]} (all)")["y"]) == pooled
    # `stationkeep report DIR` of the campaign directory writes the same page.
    first = (campaign_report / "report.html").read_text()
    r = run_cli(cli, "report", campaign_report)
    assert "report.html" in r.stdout
    assert (campaign_report / "report.html").read_text() == first


def test_campaign_statistics_from_python_match_numpy(campaign_report):
    """stationkeep.campaign_statistics: each parameter case's figures are the database's rows, with
    NumPy's mean, sample standard deviation, median and 90th percentile (numpy.percentile's default is
    Hyndman and Fan's definition 7, as ours)."""
    import sqlite3
    st = sk.campaign_statistics(str(campaign_report / "campaign.sqlite"))
    assert (st["cases"], st["finished"], st["failed"]) == (4, 4, 0)
    with sqlite3.connect(campaign_report / "campaign.sqlite") as db:
        for row in st["rows"]:
            if not row["group"].startswith("case "):
                continue
            p = int(row["group"].split(":")[0].split()[1])
            v = np.array([x for (x,) in db.execute(
                f"SELECT s.{row['figure']} FROM satellite_summary s JOIN cases c ON c.case_index = s.case_index "
                "WHERE c.parameter_case = ?", (p,))], dtype=float)
            assert sorted(v) == row["values"] and row["count"] == len(v) == 2
            assert row["mean"] == pytest.approx(v.mean(), rel=1e-14, abs=1e-300)
            assert row["std"] == pytest.approx(v.std(ddof=1), rel=1e-12, abs=1e-12)
            assert row["median"] == pytest.approx(np.percentile(v, 50), rel=1e-14, abs=1e-300)
            assert row["p90"] == pytest.approx(np.percentile(v, 90), rel=1e-14, abs=1e-300)
            assert (row["min"], row["max"]) == (v.min(), v.max())
