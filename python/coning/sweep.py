"""coning.sweep: the cases of a sweep deck on any concurrent.futures
executor, collected into a DataFrame (and, given out=, results.csv byte for
byte as ``coning run`` writes it: the same C code makes it from the same
records).

Each worker resolves the deck once per process, runs its cases through the
library (coning_sweep_case_record: the case deck, the run, the journal
record with exact numbers) and returns the records; the caller puts them in
case order. Nothing depends on which worker ran what, so the table is the
same for any executor, any number of workers and any completion order."""
import json
import math
import os
import threading
import concurrent.futures as cf

from ._core import ffi, lib, raise_err, take_text, units
from .deck import Deck, as_deck
from . import progress as _progress
from .result import series_frame

# the name the CLI gives the case template when it writes files: positions
# in failed cases' messages then read the same
TEMPLATE_NAME = b"sweep_case.yaml"


class _Plan:
    """A parsed sweep (plan and case template) of one deck, per process."""

    def __init__(self, deck):
        err = ffi.new("coning_err *")
        pp = ffi.new("coning_sweep_plan **")
        if lib.coning_sweep_plan_parse(pp, deck._ptr, units(), err):
            raise_err(err)
        self.deck = deck  # keeps the deck alive while the plan lives
        self.p = ffi.gc(pp[0], lib.coning_sweep_plan_free)
        tp = ffi.new("coning_deck **")
        txt = ffi.new("char **")
        if lib.coning_sweep_template(self.p, deck._ptr, TEMPLATE_NAME, tp, txt,
                                     err):
            raise_err(err)
        self.tmpl = ffi.gc(tp[0], lib.coning_deck_free)
        self.template_text = take_text(txt[0])
        self.n = lib.coning_sweep_plan_ncases(self.p)

    def shape(self):
        dims = ffi.new("size_t[]", 64)
        k = lib.coning_sweep_plan_shape(self.p, dims, 64)
        return tuple(int(dims[i]) for i in range(min(k, 64)))

    def paths(self):
        out = []
        for i in range(lib.coning_sweep_plan_npaths(self.p)):
            out.append((ffi.string(lib.coning_sweep_plan_path(self.p, i)).decode(),
                        ffi.string(lib.coning_sweep_plan_unit(self.p, i)).decode(),
                        bool(lib.coning_sweep_plan_numeric(self.p, i))))
        return out

    def value(self, k, i):
        buf = ffi.new("char[]", 512)
        num = ffi.new("double *")
        t = lib.coning_sweep_plan_value(self.p, k, i, buf, 512, num)
        return ffi.string(t).decode(), num[0]

    def results_wanted(self):
        r = lib.coning_sweep_plan_results(self.p)
        if r == ffi.NULL:
            return None
        out, i = [], 0
        while r[i] != ffi.NULL:
            out.append(ffi.string(r[i]).decode())
            i += 1
        return out

    def case(self, k, histories):
        err = ffi.new("coning_err *")
        rec = ffi.new("char **")
        st = ffi.new("int *")
        ts = lib.coning_timeseries_alloc() if histories else ffi.NULL
        try:
            if lib.coning_sweep_case_record(self.p, self.tmpl, units(), k, ts,
                                            st, rec, err):
                raise_err(err)
            hist = series_frame(ts) if histories else None
            if hist is not None and len(hist.columns) == 0 and not len(hist):
                hist = None
            return take_text(rec[0]), hist
        finally:
            if ts != ffi.NULL:
                lib.coning_timeseries_free(ts)

    def csv(self, records):
        err = ffi.new("coning_err *")
        keep = [ffi.new("char[]", r.encode()) if r is not None else ffi.NULL
                for r in records]
        arr = ffi.new("char *[]", keep) if keep else ffi.new("char *[]", 1)
        out = ffi.new("char **")
        if lib.coning_sweep_results_csv(self.p, arr, len(records), out, err):
            raise_err(err)
        return take_text(out[0])


_plans = {}
_plans_lock = threading.Lock()


def _plan_of(spec):
    """The plan of a deck spec, made once per process (workers reuse it)."""
    with _plans_lock:
        pl = _plans.get(spec)
        if pl is None:
            if len(_plans) > 8:
                _plans.clear()
            pl = _plans[spec] = _Plan(Deck._rebuild(*spec))
        return pl


def _run_cases(spec, ks, histories):
    """A worker's share: [(k, record text, history DataFrame or None)]."""
    pl = _plan_of(spec)
    return [(k,) + pl.case(k, histories) for k in ks]


def _frame(plan, records):
    import pandas as pd
    recs = [json.loads(r) for r in records]
    paths = plan.paths()
    want = plan.results_wanted()
    # result columns as results.csv has them: the deck's results: list, else
    # the union over the records in case order
    cols, seen = [], set()
    for r in recs:
        for name, unit, _ in r.get("r", []):
            if name not in seen:
                seen.add(name)
                cols.append((name, unit, False))
        for name, _ in r.get("t", []):
            if name not in seen:
                seen.add(name)
                cols.append((name, "", True))
    if want is not None:
        by = {c[0]: c for c in cols}
        cols = [by.get(w, (w, "", False)) for w in want]
    data = {}
    for i, (path, unit, numeric) in enumerate(paths):
        vals = [plan.value(k, i) for k in range(plan.n)]
        data[path] = [v[1] if numeric else v[0] for v in vals]
    data["status"] = ["ok" if r.get("ok") else "failed" for r in recs]
    for name, unit, is_text in cols:
        col = []
        for r in recs:
            if not r.get("ok"):
                col.append(None if is_text else math.nan)
                continue
            if is_text:
                col.append(next((t for n, t in r.get("t", []) if n == name),
                                None))
            else:
                v = next((x for n, _, x in r.get("r", []) if n == name), None)
                col.append(math.nan if v is None else float(v))
        data[name] = col
    data["error"] = [None if r.get("ok") else "%s: %s" % (
        r.get("code", "error"), r.get("error", "")) for r in recs]
    df = pd.DataFrame(data, index=pd.RangeIndex(plan.n, name="case"))
    units = {p: u for p, u, _ in paths}
    units.update({n: u for n, u, _ in cols})
    df.attrs["units"] = units
    df.attrs["shape"] = plan.shape()
    df.attrs["paths"] = [p for p, _, _ in paths]
    df.attrs["analysis"] = ffi.string(
        lib.coning_sweep_plan_analysis(plan.p)).decode()
    return df


def _write(out, name, text):
    os.makedirs(out, exist_ok=True)
    tmp = os.path.join(out, ".%s.tmp.%d" % (name, os.getpid()))
    with open(tmp, "w") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, os.path.join(out, name))


def sweep(deck, *, executor=None, out=None, histories=False, progress=None,
          chunksize=None):
    """Run a sweep deck's cases and return a DataFrame: one row per case
    (index ``case``), the swept paths as columns, ``status``, the results,
    ``error``; ``df.attrs``: ``units`` per column, ``shape`` (the grid: the
    points of each axis, then the Monte Carlo samples; ``len(df)`` is their
    product), ``paths``.

    executor: any concurrent.futures.Executor (ProcessPoolExecutor, Dask's
    client.get_executor(), ...); None: threads on every core in this
    process. The result does not depend on it. histories: also return each
    case's time series, ``(df, [DataFrame or None per case])``. out: write
    results.csv (identical to ``coning run``'s) and sweep_case.yaml there.
    """
    deck = as_deck(deck)
    plan = _Plan(deck)  # input errors here, before any work
    spec = deck._spec()
    n = plan.n
    own = executor is None
    if own:
        executor = cf.ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    workers = getattr(executor, "_max_workers", None) or os.cpu_count() or 1
    if chunksize is None:
        # small chunks: the last ones do not leave a worker idle (a chunk
        # costs a future and a few pickled records, well under 1 ms)
        chunksize = max(1, min(64, n // (16 * workers) or 1))
    chunks = [list(range(i, min(n, i + chunksize)))
              for i in range(0, n, chunksize)]
    records = [None] * n
    hist = [None] * n if histories else None
    want = _progress.want(progress)
    bar = _progress.Bar(want, n, "sweep") if want else None
    done = 0
    try:
        futs = [executor.submit(_run_cases, spec, ks, histories)
                for ks in chunks]
        for f in cf.as_completed(futs):
            for k, rec, h in f.result():
                records[k] = rec
                if histories:
                    hist[k] = h
                done += 1
            if bar:
                bar.to(done, "sweep %d/%d" % (done, n))
    finally:
        if bar:
            bar.close()
        if own:
            executor.shutdown(wait=True)
    df = _frame(plan, records)
    if out is not None:
        _write(out, "sweep_case.yaml", plan.template_text)
        _write(out, "results.csv", plan.csv(records))
    return (df, hist) if histories else df
