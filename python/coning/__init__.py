"""coning -- coning stability of spinning vehicles, in-process.

    import coning
    r = coning.run("examples/aec/aec_table1.yaml")
    r.summary["results"], r.timeseries            # dict, DataFrame (SI)
    df = coning.sweep("examples/aec/sweep.yaml",
                      executor=concurrent.futures.ProcessPoolExecutor())

A binding of libconing (cffi, API mode) built against its public headers.
Importing it maps no MPI and no PLplot: plots are drawn (by
libconing_plot, opened then) only when a run writes files. docs/python.md
has a worked example.
"""
from ._core import ffi as _ffi, lib as _lib
from .catalogue import analyses, model, models
from .deck import Deck
from .errors import (ConingError, ConingIOError, DeckError, Interrupted,
                     NumericalError, UnitError)
from .result import Quantity, Result, to_xarray
from .run import run
from .sweep import sweep

__version__ = _ffi.string(_lib.coning_version()).decode()

__all__ = ["run", "sweep", "Deck", "Result", "Quantity", "models", "model",
           "analyses", "to_xarray", "ConingError", "DeckError", "UnitError",
           "NumericalError", "ConingIOError", "Interrupted", "__version__"]
