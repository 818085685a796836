"""The result of a run: the summary (values with units and docs), the time
series as a pandas DataFrame in SI with each column's unit, the files."""
import html
import json
import os
from collections import namedtuple

from ._core import ffi, lib, text

Quantity = namedtuple("Quantity", "value unit doc")
Quantity.__doc__ = "A summary result: value (in unit), unit, doc."


def series_frame(ts):
    """A coning_timeseries as a DataFrame indexed by t (s), SI values;
    ``df.attrs["units"]`` (SI), ``["docs"]``, ``["display_units"]`` and
    ``["display_scale"]`` (display = SI * scale) per column."""
    import numpy as np  # imported here: `import coning` stays light
    import pandas as pd
    if ts == ffi.NULL:
        return None
    nc = lib.coning_timeseries_ncols(ts)
    nr = lib.coning_timeseries_nrows(ts)
    names = [text(lib.coning_timeseries_name(ts, j)) for j in range(nc)]
    units = [text(lib.coning_timeseries_unit(ts, j)) for j in range(nc)]
    docs = [text(lib.coning_timeseries_doc(ts, j)) for j in range(nc)]
    disp = [text(lib.coning_timeseries_display_unit(ts, j)) for j in range(nc)]
    scale = [lib.coning_timeseries_display_scale(ts, j) for j in range(nc)]
    p = lib.coning_timeseries_data(ts)
    if nr and p != ffi.NULL:
        a = np.frombuffer(ffi.buffer(p, nr * nc * 8), dtype=np.float64)
        a = a.reshape(nr, nc).copy()  # the runner owns (and reuses) p
    else:
        a = np.empty((0, nc))
    df = pd.DataFrame(a[:, 1:], columns=names[1:],
                      index=pd.Index(a[:, 0], name=names[0]))
    df.attrs["units"] = dict(zip(names, units))
    df.attrs["docs"] = dict(zip(names, docs))
    # what the CSV files and the summary show: display = SI * scale
    df.attrs["display_units"] = dict(zip(names, disp))
    df.attrs["display_scale"] = dict(zip(names, scale))
    return df


def to_xarray(df):
    """A time-series DataFrame as an xarray Dataset with ``units`` (and
    ``long_name``) attributes."""
    import xarray as xr  # optional
    ds = xr.Dataset.from_dataframe(df)
    units = df.attrs.get("units", {})
    docs = df.attrs.get("docs", {})
    for name in list(ds.variables):
        if name in units:
            ds[name].attrs["units"] = units[name]
        if docs.get(name):
            ds[name].attrs["long_name"] = docs[name]
    return ds


class Result:
    """One run. ``summary``: the summary as summary.json holds it (a dict);
    ``results``: its results as Quantity(value, unit, doc); ``timeseries``:
    the main time series (DataFrame, SI) or None; ``files``: name -> path
    of the files written (when run with out=)."""

    def __init__(self, summary_text, timeseries=None, out=None):
        self.summary_text = summary_text
        self.summary = json.loads(summary_text) if summary_text else {}
        self.timeseries = timeseries
        self.out = os.fspath(out) if out is not None else None
        self.files = {}
        if self.out:
            man = os.path.join(self.out, "manifest.json")
            names = []
            if os.path.exists(man):
                with open(man) as fh:
                    m = json.load(fh)
                names = m.get("files", [])
                names = [f if isinstance(f, str) else f.get("name")
                         for f in names]
            if not names:
                names = sorted(os.listdir(self.out))
            self.files = {n: os.path.join(self.out, n) for n in names if n}
            self.files.setdefault("summary.json",
                                  os.path.join(self.out, "summary.json"))

    @property
    def status(self):
        return self.summary.get("status")

    @property
    def model(self):
        return self.summary.get("model")

    @property
    def analysis(self):
        return self.summary.get("analysis")

    @property
    def results(self):
        out = {}
        for k, v in self.summary.get("results", {}).items():
            if isinstance(v, dict):
                val = v.get("value", v.get("text"))
                # non-finite numbers are "NaN", "Infinity", "-Infinity" in
                # summary.json (docs/outputs.md): a number here
                if "value" in v and val in ("NaN", "Infinity", "-Infinity"):
                    val = float(val)
                out[k] = Quantity(val, v.get("unit", ""), v.get("doc", ""))
            else:
                out[k] = Quantity(v, "", "")
        return out

    def __getitem__(self, name):
        """``result["coning_rate_end"]``: a result's value."""
        return self.results[name].value

    def to_xarray(self):
        if self.timeseries is None:
            raise ValueError("coning: this run has no time series")
        return to_xarray(self.timeseries)

    def __repr__(self):
        n = 0 if self.timeseries is None else len(self.timeseries)
        return "<coning.Result %s/%s %s: %d results, %d samples>" % (
            self.model, self.analysis, self.status, len(self.results), n)

    def _repr_html_(self):
        rows = []
        for k, q in self.results.items():
            if isinstance(q.value, list):
                v = "[%d values]" % len(q.value)
            elif isinstance(q.value, float):
                v = "%.10g" % q.value
            else:
                v = html.escape(str(q.value))
            rows.append("<tr><td><code>%s</code></td><td>%s</td><td>%s</td>"
                        "<td>%s</td></tr>" % (
                            html.escape(k), v, html.escape(q.unit or ""),
                            html.escape(q.doc or "")))
        n = 0 if self.timeseries is None else len(self.timeseries)
        head = ("<p><b>coning</b> %s / %s: <b>%s</b>; %d samples%s</p>" % (
            html.escape(str(self.model)), html.escape(str(self.analysis)),
            html.escape(str(self.status)), n,
            (" in " + html.escape(self.out)) if self.out else ""))
        return (head + "<table><tr><th>result</th><th>value</th><th>unit"
                "</th><th>meaning</th></tr>" + "".join(rows) + "</table>")
