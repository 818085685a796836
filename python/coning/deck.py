"""Decks: ``Deck.load(path)``, ``Deck.from_dict({...})``, ``deck.set()``.

A Deck wraps the library's deck (coning_deck: the YAML tree that remembers
file:line:col of every value), so errors name the same place as the CLI.
It pickles as its text, name, base directory and the assignments made on
it, which is how sweeps send it to worker processes."""
import json
import math
import os
import re

from ._core import ffi, lib, raise_err, text

_PLAIN = re.compile(r"^[A-Za-z_][A-Za-z0-9_.+\-]*$")
_SPECIAL = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "~"}
_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\[\]]*$")


def _scalar(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ValueError("coning: a deck value must be finite, got %r" % v)
        return repr(v)  # the shortest text that reads back to v
    if v is None:
        return "null"
    s = str(v)
    if _PLAIN.match(s) and s.lower() not in _SPECIAL:
        return s
    return json.dumps(s)  # a double-quoted YAML scalar


def _key(k):
    k = str(k)
    return k if _KEY.match(k) else json.dumps(k)


def _flow(v):
    if isinstance(v, dict):
        return "{" + ", ".join("%s: %s" % (_key(k), _flow(x))
                               for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_flow(x) for x in v) + "]"
    return _scalar(v)


def _yaml(d, indent=0):
    """Block YAML, one value a line (so that messages name useful lines)."""
    pad = " " * indent
    out = []
    for k, v in d.items():
        if isinstance(v, dict) and v:
            out.append("%s%s:" % (pad, _key(k)))
            out.extend(_yaml(v, indent + 2))
        elif (isinstance(v, (list, tuple)) and v
              and any(isinstance(x, (dict, list, tuple)) for x in v)):
            out.append("%s%s:" % (pad, _key(k)))
            out.extend("%s  - %s" % (pad, _flow(x)) for x in v)
        else:
            out.append("%s%s: %s" % (pad, _key(k), _flow(v)))
    return out


def _yaml_text(d):
    """The YAML text Deck.from_dict parses."""
    return "\n".join(_yaml(d)) + "\n"


def _value_text(v):
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_scalar(x) for x in v) + "]"
    return _scalar(v) if not isinstance(v, str) else v


class Deck:
    """A run deck. Values are plain numbers (SI) or strings with units,
    exactly as in YAML."""

    def __init__(self, _ptr, source, name, base, sets=()):
        self._ptr = ffi.gc(_ptr, lib.coning_deck_free)
        self._source = source  # bytes
        self._name = name
        self._base = base
        self._sets = list(sets)

    # ---- construction ----------------------------------------------------
    @classmethod
    def load(cls, path):
        """Read a YAML deck file (relative file names in it are resolved
        against its directory)."""
        path = os.fspath(path)
        err = ffi.new("coning_err *")
        out = ffi.new("coning_deck **")
        if lib.coning_deck_load(out, path.encode(), err):
            raise_err(err)
        with open(path, "rb") as fh:
            source = fh.read()
        d = cls(out[0], source, path, None)
        d._base = d.base
        return d

    @classmethod
    def from_text(cls, source, name="<text>", base=None):
        """A deck from YAML text; base: the directory relative file names
        are resolved against (default: the working directory)."""
        if isinstance(source, str):
            source = source.encode("utf-8")
        err = ffi.new("coning_err *")
        out = ffi.new("coning_deck **")
        if lib.coning_deck_parse(out, name.encode(), source, len(source), err):
            raise_err(err)
        d = cls(out[0], source, name, None)
        if base is not None:
            d._set_base(base)
        d._base = base
        return d

    @classmethod
    def from_dict(cls, data, name="<dict>", base=None):
        """A deck from a dict shaped like the YAML: ``{"model": ...,
        "parameters": {"c": "25 N m s/rad", ...}, ...}``."""
        if not isinstance(data, dict):
            raise TypeError("coning: Deck.from_dict needs a dict")
        return cls.from_text(_yaml_text(data), name, base)

    def _set_base(self, base):
        err = ffi.new("coning_err *")
        if lib.coning_deck_set_base(self._ptr, os.fspath(base).encode(), err):
            raise_err(err)

    # ---- editing ---------------------------------------------------------
    def set(self, path, value=None):
        """Set a value as ``--set`` does: ``deck.set("parameters.c", "25 N
        m s/rad")``, ``deck.set("initial.w", [0.1, 0, 2])`` or
        ``deck.set("run.t_end=20 min")``. Returns the deck."""
        if value is None:
            assignment = str(path)
        else:
            assignment = "%s=%s" % (path, _value_text(value))
        err = ffi.new("coning_err *")
        if lib.coning_deck_set(self._ptr, assignment.encode(), err):
            raise_err(err)
        self._sets.append(assignment)
        return self

    def copy(self):
        return Deck._rebuild(*self._spec())

    # ---- what it is ------------------------------------------------------
    @property
    def name(self):
        return text(lib.coning_deck_file(self._ptr))

    @property
    def base(self):
        buf = ffi.new("char[]", 4096)
        return text(lib.coning_deck_base(self._ptr, buf, 4096))

    @property
    def source(self):
        return self._source.decode("utf-8", "replace")

    def _spec(self):
        return (self._source, self._name, self._base, tuple(self._sets))

    @staticmethod
    def _rebuild(source, name, base, sets):
        d = Deck.from_text(source, name, base)
        for s in sets:
            d.set(s)
        return d

    def __reduce__(self):
        return (Deck._rebuild, self._spec())

    def __repr__(self):
        return "<coning.Deck %s%s>" % (
            self._name, " +%d set" % len(self._sets) if self._sets else "")


def as_deck(deck):
    """A Deck from a Deck, a path or a dict."""
    if isinstance(deck, Deck):
        return deck
    if isinstance(deck, dict):
        return Deck.from_dict(deck)
    if isinstance(deck, (str, bytes, os.PathLike)):
        return Deck.load(deck)
    raise TypeError("coning: expected a Deck, a deck file name or a dict, "
                    "got %r" % type(deck).__name__)
