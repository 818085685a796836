"""coning.run: one deck in-process."""
import os

from ._core import ffi, lib, raise_err, error_of, units
from .deck import as_deck
from .errors import NumericalError
from . import progress as _progress
from .result import Result, series_frame


@ffi.def_extern()
def coning_py_progress(ctx, frac, what):
    bar = ffi.from_handle(ctx)
    try:
        bar.to(round(frac * 1000), ffi.string(what).decode() if what else "")
    except Exception:  # never raise through C
        pass


def run(deck, out=None, *, timeseries=True, threads=0, progress=None,
        max_output=None):
    """Run a deck (a Deck, a file name or a dict) and return a Result.

    out: an output directory -- then exactly the files ``coning run DECK
    --out DIR`` writes (summary.json, CSVs, plots, manifest.json); None:
    nothing is written. timeseries: keep the main time series in memory
    (Result.timeseries, SI). threads: worker threads of sweeps and maps (0:
    all cores). progress: None (a tqdm bar in a notebook or on a terminal),
    True, False or callable(frac, what).

    Raises DeckError / UnitError for bad input (as the CLI's exit 2, with
    the same file:line:col and key), NumericalError when the integration
    fails (its .result holds what was computed, its time series too).
    """
    deck = as_deck(deck)
    err = ffi.new("coning_err *")
    rp = ffi.new("coning_runner **")
    if lib.coning_runner_alloc(rp, deck._ptr, units(), err):
        raise_err(err)
    r = rp[0]
    try:
        if timeseries and lib.coning_runner_keep_series(r, 1, err):
            raise_err(err)
        lib.coning_runner_set_threads(r, int(threads))
        if max_output is not None:
            lib.coning_runner_set_limit(r, int(max_output))
        want = _progress.want(progress)
        bar = handle = None
        if want:
            bar = _progress.Bar(want, 1000, text_of(lib.coning_runner_analysis(r)))
            handle = ffi.new_handle(bar)
            lib.coning_runner_set_progress(r, lib.coning_py_progress, handle)
        outb = os.fspath(out).encode() if out is not None else ffi.NULL
        try:
            rc = lib.coning_runner_run(r, outb, err)
        finally:
            if bar is not None:
                bar.close()
        s = lib.coning_runner_summary(r)
        summary = ffi.string(s).decode() if s != ffi.NULL else None
        ts = series_frame(lib.coning_runner_series(r)) if timeseries else None
        result = Result(summary, ts, out)
        if rc == lib.CONING_ENUMERIC:
            f = result.summary.get("failure", {})
            state = dict(zip(f.get("state_names", []), f.get("state", [])))
            t = f.get("t_s")
            if t is None and ts is not None and len(ts):
                t = float(ts.index[-1])
            raise error_of(err, result=result, time=t, state=state)
        if rc:
            raise_err(err)
        return result
    finally:
        lib.coning_runner_free(r)


def text_of(p):
    return ffi.string(p).decode() if p != ffi.NULL else ""
