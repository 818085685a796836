"""The exceptions of coning: the library's error record (coning_err) as
attributes -- file, line, column, key, expected -- besides the message,
which is exactly what the CLI prints after ``coning: error:``."""


class ConingError(Exception):
    """Any error from libconing. ``str(e)`` is the library's message."""

    def __init__(self, message, code=None, file=None, line=None, column=None,
                 key=None, expected=None):
        super().__init__(message)
        self.message = message
        self.code = code
        self.file = file or None
        self.line = line or None
        self.column = column or None
        self.key = key or None
        self.expected = expected or None

    def where(self):
        """``file:line:col`` as the message starts with it (or None)."""
        if not self.file:
            return None
        if self.line:
            return "%s:%d:%d" % (self.file, self.line, self.column or 0)
        return self.file


class DeckError(ConingError, ValueError):
    """Bad input (CLI exit status 2): a deck, a value, a key, a unit. The
    output directory, if one was given, is left as it was."""


class UnitError(DeckError):
    """A value whose unit is unknown or of the wrong dimension."""


class NumericalError(ConingError, ArithmeticError):
    """The integration failed (CLI exit status 3). ``time`` and ``state``
    (a dict, SI) say where it stopped; ``result`` is the partial Result,
    its summary and time series up to the failure."""

    def __init__(self, message, result=None, time=None, state=None, **kw):
        super().__init__(message, **kw)
        self.result = result
        self.time = time
        self.state = state or {}

    @property
    def timeseries(self):
        return self.result.timeseries if self.result is not None else None


class ConingIOError(ConingError, OSError):
    """A file-system error (CLI exit status 4)."""


class Interrupted(ConingError):
    """The run was cancelled."""
