"""The extension module (cffi, API mode) and what every part shares: the
process's units system, the error record turned into exceptions."""
import re
import threading

from ._coning import ffi, lib
from .errors import (ConingError, ConingIOError, DeckError, Interrupted,
                     NumericalError, UnitError)

lib.coning_init()

_units = None
_units_lock = threading.Lock()


def units():
    """The udunits2 database, loaded once per process (about 20 ms): every
    run shares it (libconing serialises udunits2's parser itself)."""
    global _units
    if _units is None:
        with _units_lock:
            if _units is None:
                err = ffi.new("coning_err *")
                u = lib.coning_units_alloc(err)
                if u == ffi.NULL:
                    raise_err(err)
                _units = u
    return _units


def text(p):
    return ffi.string(p).decode("utf-8", "replace") if p != ffi.NULL else None


def take_text(p):
    """A malloc'ed C string, freed."""
    if p == ffi.NULL:
        raise MemoryError("coning: out of memory")
    try:
        return ffi.string(p).decode("utf-8", "replace")
    finally:
        lib.coning_free(p)


_UNIT = re.compile(r'unit "[^"]*" has the wrong dimension|unknown unit "')


def error_of(err, **extra):
    """The exception for a filled coning_err."""
    code = err.code
    kw = dict(code=code, file=text(err.file), line=err.line, column=err.col,
              key=text(err.key), expected=text(err.expected))
    msg = text(err.msg)
    if code == lib.CONING_EINPUT:
        cls = UnitError if _UNIT.search(msg) else DeckError
        return cls(msg, **kw)
    if code == lib.CONING_ENUMERIC:
        return NumericalError(msg, **extra, **kw)
    if code == lib.CONING_EIO:
        return ConingIOError(msg, **kw)
    if code == lib.CONING_ENOMEM:
        return MemoryError(msg)
    if code == lib.CONING_EINTR:
        return Interrupted(msg, **kw)
    return ConingError(msg, **kw)


def raise_err(err, **extra):
    raise error_of(err, **extra)
