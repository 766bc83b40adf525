"""The tables of a campaign database that must be identical between two runs of one campaign
(serial, threaded, resumed, MPI): every table but `timings`, whose wall and CPU times differ."""
import sqlite3

COMPARED = ("campaign", "parameters", "cases", "satellite_summary", "burns", "cycles", "pairs")


def tables(database):
    """{table: rows in key order} of the compared tables of the campaign database at `database`."""
    with sqlite3.connect(database) as c:
        return {t: c.execute(f"SELECT * FROM {t} ORDER BY 1, 2, 3" if t not in ("campaign", "cases") else
                             f"SELECT * FROM {t} ORDER BY 1").fetchall() for t in COMPARED}
