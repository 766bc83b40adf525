#!/usr/bin/env python3
"""stationkeep campaign under mpirun (issue #19): `mpirun -np 2` fills the same tables as the
threaded run of the same campaign (timings aside), with cases run on both ranks."""
import os, shutil, sqlite3, subprocess, sys

from campaign_tables import tables

mpirun, binary, campaign, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
threaded, mpi = os.path.join(work, "threaded"), os.path.join(work, "mpi")
subprocess.run([binary, "campaign", campaign, "-o", threaded, "-j", "2", "-q"], check=True, stdout=subprocess.DEVNULL)
r = subprocess.run([mpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", binary, "campaign", campaign,
                    "-o", mpi, "-q"], capture_output=True, text=True, timeout=600)
print(r.stdout, r.stderr)
if r.returncode != 0 or "on 2 MPI ranks" not in r.stdout:
    sys.exit("FAIL: the MPI campaign did not run on 2 ranks")




a, b = tables(os.path.join(threaded, "campaign.sqlite")), tables(os.path.join(mpi, "campaign.sqlite"))
for t in a:
    if a[t] != b[t]:
        sys.exit(f"FAIL: table {t} differs between the threaded and the MPI campaign")
with sqlite3.connect(os.path.join(mpi, "campaign.sqlite")) as c:
    workers = sorted(w for (w,) in c.execute("SELECT DISTINCT worker FROM timings"))
print(f"threaded and MPI tables equal ({len(a['satellite_summary'])} satellite rows, {len(a['burns'])} burns); "
      f"workers {workers}")
if workers != ["rank 0", "rank 1"]:
    sys.exit(f"FAIL: cases did not run on both ranks ({workers})")
