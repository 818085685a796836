"""The catalogue as data: every model and analysis, from the same const
tables the deck reader binds against (``coning models --json``)."""
import json

from ._core import lib, take_text

_cache = {}


def models():
    """A list of dicts, one per model: name, cite, doc, parameters (key,
    section, type, unit (SI), default, min, max, required, choices, doc),
    derived and outputs (name, unit (SI), display_unit, doc)."""
    if "models" not in _cache:
        _cache["models"] = json.loads(take_text(lib.coning_models_json()))
    return json.loads(json.dumps(_cache["models"]))  # a copy to mutate


def analyses():
    """A list of dicts, one per analysis: name, cite, doc, models it applies
    to (None: any that simulates), settings (as parameters)."""
    if "analyses" not in _cache:
        _cache["analyses"] = json.loads(take_text(lib.coning_analyses_json()))
    return json.loads(json.dumps(_cache["analyses"]))


def model(name):
    for m in models():
        if m["name"] == name:
            return m
    raise KeyError("coning: unknown model %r" % name)
