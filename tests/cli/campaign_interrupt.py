#!/usr/bin/env python3
"""stationkeep campaign, interrupted and resumed (issue #19): a campaign killed with SIGKILL once it
has finished a case keeps every finished case in DIR/campaign.sqlite; `--resume` runs only the
others; the tables then equal those of the same campaign run without interruption (timings aside,
which hold wall and CPU times)."""
import os, shutil, signal, sqlite3, subprocess, sys, time

from campaign_tables import tables

binary, campaign, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
whole, cut = os.path.join(work, "whole"), os.path.join(work, "cut")

subprocess.run([binary, "campaign", campaign, "-o", whole, "-j", "2", "-q"], check=True, stdout=subprocess.DEVNULL)

p = subprocess.Popen([binary, "campaign", campaign, "-o", cut, "-j", "1", "-q"], stdout=subprocess.DEVNULL)
db = os.path.join(cut, "campaign.sqlite")
finished = 0
deadline = time.time() + 120
while time.time() < deadline and p.poll() is None:
    time.sleep(0.05)
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=1) as c:
            finished = c.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
    except sqlite3.Error:
        continue
    if finished >= 1:
        p.send_signal(signal.SIGKILL)
        break
p.wait()
with sqlite3.connect(db) as c:
    kept = c.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
    total = int(c.execute("SELECT value FROM campaign WHERE key = 'cases'").fetchone()[0])
print(f"killed after {kept} of {total} cases")
if not 1 <= kept < total:
    sys.exit(f"FAIL: the kill did not fall inside the campaign ({kept} of {total} cases kept)")

out = subprocess.run([binary, "campaign", campaign, "-o", cut, "--resume", "-j", "2", "-q"], check=True,
                     capture_output=True, text=True).stdout
expected = f"{total - kept} to run"
if expected not in out:
    sys.exit(f"FAIL: --resume did not run only the missing cases ('{expected}' not in: {out})")




a, b = tables(os.path.join(whole, "campaign.sqlite")), tables(db)
for t in a:
    if a[t] != b[t]:
        sys.exit(f"FAIL: table {t} differs between the whole and the interrupted-then-resumed campaign")
print(f"resumed: {total - kept} cases run; all tables equal to the uninterrupted campaign's "
      f"({len(a['satellite_summary'])} satellite rows, {len(a['burns'])} burns)")
