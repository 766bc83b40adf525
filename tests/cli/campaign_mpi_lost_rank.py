#!/usr/bin/env python3
"""stationkeep campaign under `mpirun --enable-recovery -np 3` with rank 2 killed (SIGKILL) in the
middle of a case (issue #19): the coordinator hears nothing from it for --rank-timeout seconds,
declares it lost, re-issues its case to the surviving ranks and finishes the campaign with a note;
the tables equal those of the threaded run of the same campaign (timings aside)."""
import os, shutil, signal, sqlite3, subprocess, sys, time

from campaign_tables import tables

mpirun, binary, campaign, work = sys.argv[1:5]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
threaded, mpi = os.path.join(work, "threaded"), os.path.join(work, "mpi")
subprocess.run([binary, "campaign", campaign, "-o", threaded, "-j", "2", "-q"], check=True, stdout=subprocess.DEVNULL)


def rank_process(rank):
    """The PID of this test's stationkeep process of MPI rank `rank`, or None."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = f.read().split(b"\0")
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                cmd = f.read().split(b"\0")
        except OSError:
            continue
        if f"OMPI_COMM_WORLD_RANK={rank}".encode() in env and mpi.encode() in cmd and b"campaign" in cmd:
            return int(pid)
    return None


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


p = subprocess.Popen([mpirun, "--allow-run-as-root", "--oversubscribe", "--enable-recovery", "-np", "3", binary,
                      "campaign", campaign, "-o", mpi, "-q", "--rank-timeout", "5"],
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
killed = None
deadline = time.time() + 300
while killed is None and time.time() < deadline and p.poll() is None:
    time.sleep(0.05)
    pid = rank_process(2)
    try:
        # Reading the campaign and starting MPI cost about 0.05 s of CPU, a case about 1.1 s: rank 2 is in a case.
        if pid and cpu_seconds(pid) >= 0.25:
            os.kill(pid, signal.SIGKILL)
            killed = pid
    except OSError:
        continue
try:
    out, err = p.communicate(timeout=int(os.environ.get("SK_TEST_MPI_TIMEOUT", "600")))
except subprocess.TimeoutExpired:
    p.kill()
    out, err = p.communicate()
    print(out, err)
    sys.exit(f"FAIL: the MPI campaign did not end within {os.environ.get('SK_TEST_MPI_TIMEOUT', '600')} s after rank 2 was killed")
print(out, err)
if killed is None:
    sys.exit("FAIL: rank 2 was not seen running a case, so it was not killed")
if p.returncode != 0:
    sys.exit(f"FAIL: mpirun exited with {p.returncode} after rank 2 was killed")
if "note: rank 2 stopped answering (nothing for 5 s); its case" not in out or "was re-issued" not in out:
    sys.exit("FAIL: the coordinator did not report rank 2 lost and its case re-issued")




a, b = tables(os.path.join(threaded, "campaign.sqlite")), tables(os.path.join(mpi, "campaign.sqlite"))
for t in a:
    if a[t] != b[t]:
        sys.exit(f"FAIL: table {t} differs between the threaded campaign and the MPI campaign that lost rank 2")
with sqlite3.connect(os.path.join(mpi, "campaign.sqlite")) as c:
    workers = sorted(w for (w,) in c.execute("SELECT DISTINCT worker FROM timings"))
print(f"rank 2 killed; {len(a['cases'])} cases, tables equal to the threaded run's; workers {workers}")
if "rank 2" in workers:
    sys.exit("FAIL: a case is recorded as run by the killed rank 2")
