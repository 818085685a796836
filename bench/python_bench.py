"""bench/python_bench.py -- the Python package against the CLI (issue 13).

1. In-process overhead of coning.run beyond the run itself, per case: the
   wall time of coning.run() minus the library's own wall time of the
   analysis (summary "wall_s", which the integration is inside of): deck
   load, case set-up, the runner, the summary text parsed, the time series
   copied into a DataFrame. Also against the integration alone
   (summary integrator.wall_s). A short simulate deck, so that the
   overhead is not lost in the integration; N runs, min/median/max.
2. A 100-case sweep (examples/aec/sweep.yaml on a 25 x 4 grid, 2 min
   each): coning.sweep (in-process threads, and a ProcessPoolExecutor of
   `workers` processes) writing results.csv, against `coning run DECK
   --out DIR` (OpenMP threads, a new process) -- as a user runs each.
   R repetitions, min/median/max; the results.csv files compared.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py
       [build dir] [N] [R]
"""
import concurrent.futures as cf
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(HERE)
os.chdir(SRC)
B = sys.argv[1] if len(sys.argv) > 1 else "build"
N = int(sys.argv[2]) if len(sys.argv) > 2 else 200
R = int(sys.argv[3]) if len(sys.argv) > 3 else 3
sys.path.insert(0, os.path.join(B, "python"))
import coning  # noqa: E402

CLI = os.path.join(B, "coning")


def mmm(xs, scale=1e3, unit="ms"):
    return "min %.3f  median %.3f  max %.3f %s" % (
        min(xs) * scale, statistics.median(xs) * scale, max(xs) * scale, unit)


def overhead():
    deck = coning.Deck.load("examples/aec/aec_table1.yaml")
    deck.set("run.t_end", "20 s").set("run.dt_out", "0.1 s")
    for ts in (True, False):
        tot, beyond_run, beyond_integ = [], [], []
        for i in range(N + 5):
            t0 = time.perf_counter()
            r = coning.run(deck, timeseries=ts, progress=False)
            t = time.perf_counter() - t0
            if i < 5:  # warm-up: udunits loaded once per process
                continue
            tot.append(t)
            beyond_run.append(t - r.summary["wall_s"])
            beyond_integ.append(t - r.summary["integrator"]["wall_s"])
        n = len(r.timeseries) if ts else 0
        print("coning.run, aec_table1 20 s (%d samples%s):" % (
            r.summary["integrator"]["samples"],
            ", DataFrame of %d rows" % n if ts else ", no time series"))
        print("  total                   ", mmm(tot))
        print("  beyond the analysis run ", mmm(beyond_run))
        print("  beyond the integration  ", mmm(beyond_integ))


def sweep_deck(d):
    text = open("examples/aec/sweep.yaml").read()
    text = text.replace('t_end: "20 min"', 't_end: "2 min"').replace(
        "n: 5, scale: log", "n: 25, scale: log").replace(
        'initial.cone: ["0.1 deg", "0.3 deg", "1 deg"]',
        'initial.cone: ["0.1 deg", "0.3 deg", "1 deg", "2 deg"]')
    p = os.path.join(d, "sweep100.yaml")
    with open(p, "w") as fh:
        fh.write(text)
    return p


def sweeps():
    workers = os.cpu_count() or 1
    with tempfile.TemporaryDirectory() as d:
        p = sweep_deck(d)
        deck = coning.Deck.load(p)
        print("100-case sweep (25 x 4, 2 min each), %d cores:" % workers)
        t_cli, t_thr, t_proc = [], [], []
        for i in range(R):
            t0 = time.perf_counter()
            subprocess.run([CLI, "run", p, "--out", os.path.join(d, "cli"),
                            "--quiet"], check=True)
            t_cli.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            coning.sweep(deck, out=os.path.join(d, "thr"), progress=False)
            t_thr.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            with cf.ProcessPoolExecutor(max_workers=workers) as ex:
                coning.sweep(deck, executor=ex, out=os.path.join(d, "proc"),
                             progress=False)
            t_proc.append(time.perf_counter() - t0)
        same = all(open(os.path.join(d, x, "results.csv"), "rb").read() ==
                   open(os.path.join(d, "cli", "results.csv"), "rb").read()
                   for x in ("thr", "proc"))
        print("  coning run (CLI, OpenMP)         ", mmm(t_cli, 1, "s"))
        print("  coning.sweep, threads (default)  ", mmm(t_thr, 1, "s"))
        print("  coning.sweep, ProcessPoolExecutor", mmm(t_proc, 1, "s"),
              "(pool start-up included)")
        print("  results.csv identical to the CLI's:", same)


if __name__ == "__main__":
    overhead()
    sweeps()
