#!/usr/bin/python3
"""Validate run output directories against their own descriptions (issue
14). For every DIR given (or every DIR/*/ of --root ROOT):

  * every CSV has NAME.columns.json; its columns are the CSV's header,
    label by label, in order; each has a name, a type, a unit (udunits2
    text; "1" dimensionless, "" for text) and a meaning; a numeric column
    has si_unit and to_si (udunits2 could convert it); "rows" is the CSV's
    row count;
  * units agree across the run's files: a CSV column and a summary.json
    result of the same quantity (the column's name N as result N, N_final,
    N_min, N_max) carry the same unit;
  * summary.json is strict JSON (no bare NaN/Infinity tokens), and
    non-finite numbers appear only as the strings "NaN", "Infinity",
    "-Infinity" (docs/outputs.md);
  * every NAME.nc read back through the netCDF C API (nc_csv) equals the
    CSV: same variables as columns, units and long_name as in columns.json,
    every number within the CSV's printed precision and every text equal;
    a sweep's results.nc the same per case, its grid coordinates equal to
    the swept values;
  * with python3-xarray installed, xarray opens every .nc and its values
    equal the CSV's the same way.

CSV numbers are printed with 10 significant digits ("%.10g"), so a value
read back from the CSV is within half a unit of the 10th digit of the
double in the .nc (rows compared: see sample()): |csv - nc| <= 5e-10 |nc| (+1e-300 for zeros). A sweep's
results.csv prints the shortest exact decimal, so there the tolerance is
only the same bound (never needed). Exit 1 on any failure.

  outputs_check.py NC_CSV_TOOL DIR...   outputs_check.py NC_CSV_TOOL --root R
"""
import csv
import glob
import json
import math
import os
import subprocess
import sys

try:
    import xarray  # noqa: F401
    HAVE_XR = True
except Exception:  # pragma: no cover - optional
    HAVE_XR = False

REL = 5e-10


def fnum(s):
    s = s.strip()
    if s == "":
        return float("nan")
    return float(s)


def same(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= REL * max(abs(a), abs(b)) + 1e-300


def sample(n):
    """Rows compared: the first 5000 and the last 100 of each file. The
    writer buffers 4096 rows and writes them with one call per column, so
    this crosses a chunk boundary and covers the final partial chunk; the
    rows between are written by the same code (every row of the examples
    is 5 M values, 40 s of Python on the CI machine)."""
    if n <= 5100:
        return range(n)
    return list(range(5000)) + list(range(n - 100, n))


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def strict_json(path, bad):
    def no_const(c):
        raise ValueError("bare %s token" % c)
    try:
        with open(path) as f:
            j = json.load(f, parse_constant=no_const)
    except ValueError as e:
        bad.append("%s: not strict JSON: %s" % (path, e))
        return None
    return j


def check_columns(d, name, bad, stats):
    path = os.path.join(d, name)
    desc_path = path + ".columns.json"
    if not os.path.exists(desc_path):
        # a table written without the CSV writer and not described yet
        # (listed in --known as NAME:*)
        if name + ":*" in stats["known"]:
            stats["undescribed"].add(name + ":*")
        else:
            bad.append("%s: no %s.columns.json" % (path, name))
        return None
    desc = strict_json(desc_path, bad)
    if desc is None:
        return None
    head, rows = read_csv(path)
    cols = desc.get("columns", [])
    labels = [c.get("label") for c in cols]
    if labels != head:
        bad.append("%s: columns.json labels %s != CSV header %s" %
                   (name, labels[:6], head[:6]))
    if desc.get("rows") != len(rows):
        bad.append("%s: columns.json says %s rows, CSV has %d" %
                   (name, desc.get("rows"), len(rows)))
    for c in cols:
        stats["columns"] += 1
        for k in ("name", "type", "unit", "meaning"):
            if k not in c:
                bad.append("%s: column %s has no %s" % (name, c.get("label"),
                                                        k))
        if not c.get("meaning"):
            stats["undescribed"].add("%s:%s" % (name, c.get("label")))
        if c.get("type") == "number":
            if not c.get("unit"):
                bad.append("%s: numeric column %s has no unit" %
                           (name, c.get("label")))
            if "to_si" not in c or "si_unit" not in c:
                bad.append("%s: column %s: unit %r not convertible to SI" %
                           (name, c.get("label"), c.get("unit")))
    return desc, head, rows


def check_units_vs_summary(d, descs, summary, bad, stats):
    res = (summary or {}).get("results", {})
    if not isinstance(res, dict):
        return
    for name, (desc, _, _) in descs.items():
        for c in desc.get("columns", []):
            if c.get("type") != "number":
                continue
            n = c.get("name")
            for key in (n, n + "_final", n + "_min", n + "_max"):
                r = res.get(key)
                if not isinstance(r, dict) or "unit" not in r:
                    continue
                stats["unit_pairs"] += 1
                # "" and "1" both say dimensionless (a summary result of a
                # bare count or ratio has unit "")
                if (r["unit"] or "1") != (c.get("unit") or "1"):
                    bad.append("%s: column %s in %s but summary.json result "
                               "%s in %s" % (name, n, c.get("unit"), key,
                                             r["unit"]))


def check_nonfinite(obj, where, bad):
    if isinstance(obj, float) and not math.isfinite(obj):
        bad.append("%s: bare non-finite number" % where)
    elif isinstance(obj, dict):
        for k, v in obj.items():
            check_nonfinite(v, where + "." + k, bad)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            check_nonfinite(v, "%s[%d]" % (where, i), bad)


def nc_read(tool, path):
    out = subprocess.run([tool, path], capture_output=True, text=True)
    if out.returncode:
        raise RuntimeError(out.stderr.strip())
    lines = out.stdout.split("\n")
    attrs = {}
    i = 0
    while i < len(lines) and lines[i].startswith("#attr "):
        rest = lines[i][6:]
        nm, _, tail = rest.partition(" ")
        a = {}
        # "units=..." then " long_name=..." (long_name last: it may hold
        # spaces)
        if tail.startswith("units="):
            u, _, tail2 = tail[6:].partition(" long_name=")
            a["units"] = u
            a["long_name"] = tail2
        elif tail.startswith("long_name="):
            a["long_name"] = tail[len("long_name="):]
        attrs[nm] = a
        i += 1
    body = []
    coords = {}
    j = i
    while j < len(lines) and lines[j] != "":
        body.append(lines[j])
        j += 1
    for ln in lines[j:]:
        if "=" in ln:
            k, _, v = ln.partition("=")
            coords[k] = v.split(";") if v else []
    rows = list(csv.reader(body))
    return attrs, rows[0], rows[1:], coords


def nc_name(n):
    return n.replace("/", "_")


def check_nc(tool, d, csvname, desc, head, rows, bad, stats):
    stem = csvname[:-4]
    ncp = os.path.join(d, stem + ".nc")
    if not os.path.exists(ncp):
        return False
    try:
        attrs, nhead, nrows, coords = nc_read(tool, ncp)
    except RuntimeError as e:
        bad.append("%s: nc_csv: %s" % (ncp, e))
        return True
    cols = desc["columns"]
    sweep = csvname == "results.csv"
    index = {nc_name(c["name"]): k for k, c in enumerate(cols)}
    if sweep:
        # results.nc: no case variable (the dimension is the case number)
        want = [nc_name(c["name"]) for c in cols if c["name"] != "case"]
    else:
        want = [nc_name(c["name"]) for c in cols]
    per_case = [v for v in nhead]
    missing = [w for w in want if w not in per_case and w not in coords]
    if missing:
        bad.append("%s: variables %s missing (has %s)" % (ncp, missing,
                                                          per_case))
        return True
    if len(nrows) != len(rows):
        bad.append("%s: %d rows, CSV %d" % (ncp, len(nrows), len(rows)))
        return True
    for v in per_case:
        if v not in index:
            bad.append("%s: variable %s is no CSV column" % (ncp, v))
            continue
        c = cols[index[v]]
        a = attrs.get(v, {})
        if c["type"] == "number" and a.get("units") != c["unit"]:
            bad.append("%s: %s units %r, columns.json %r" %
                       (ncp, v, a.get("units"), c["unit"]))
        if not sweep and a.get("long_name") != (c["meaning"] or c["name"]):
            bad.append("%s: %s long_name %r != meaning %r" %
                       (ncp, v, a.get("long_name"), c["meaning"]))
        ci = index[v]
        ni = per_case.index(v)
        for r in sample(len(rows)):
            crow, nrow = rows[r], nrows[r]
            cv, nv = crow[ci], nrow[ni]
            stats["nc_values"] += 1
            if c["type"] == "number":
                if not same(fnum(cv), fnum(nv)):
                    bad.append("%s: %s row %d: CSV %s, netCDF %s" %
                               (ncp, v, r, cv, nv))
                    break
            elif cv != nv:
                bad.append("%s: %s row %d: CSV %r, netCDF %r" %
                           (ncp, v, r, cv, nv))
                break
    # grid coordinates: the distinct swept values, in order of first use
    for k, vals in coords.items():
        if k not in index:
            bad.append("%s: coordinate %s is no CSV column" % (ncp, k))
            continue
        ci = index[k]
        seen = []
        for row in rows:
            if row[ci] not in seen:
                seen.append(row[ci])
        if cols[ci]["type"] == "number":
            ok = len(seen) == len(vals) and all(
                same(fnum(a), fnum(b)) for a, b in zip(seen, vals))
        else:
            ok = seen == vals
        if not ok:
            bad.append("%s: coordinate %s = %s, CSV values %s" %
                       (ncp, k, vals[:5], seen[:5]))
    if HAVE_XR and not sweep:
        import xarray as xr
        with xr.open_dataset(ncp) as ds:
            for k, c in enumerate(cols):
                if c["type"] != "number":
                    continue
                x = ds[nc_name(c["name"])].values
                for r in sample(len(rows)):
                    row = rows[r]
                    if not same(fnum(row[k]), float(x[r])):
                        bad.append("%s (xarray): %s row %d: CSV %s, %r" %
                                   (ncp, c["name"], r, row[k], x[r]))
                        break
            stats["xr_files"] += 1
    return True


def check_dir(tool, d, stats):
    bad = []
    sp = os.path.join(d, "summary.json")
    summary = strict_json(sp, bad) if os.path.exists(sp) else None
    if summary is not None:
        check_nonfinite(summary, "summary.json", bad)
    descs = {}
    for p in sorted(glob.glob(os.path.join(d, "*.csv"))):
        name = os.path.basename(p)
        stats["csv"] += 1
        r = check_columns(d, name, bad, stats)
        if r:
            descs[name] = r
    check_units_vs_summary(d, descs, summary, bad, stats)
    for name, (desc, head, rows) in descs.items():
        if check_nc(tool, d, name, desc, head, rows, bad, stats):
            stats["nc"] += 1
    for p in glob.glob(os.path.join(d, "*.nc")):
        if not os.path.exists(p[:-3] + ".csv"):
            bad.append("%s: no CSV of that name" % p)
    return bad


def main(argv):
    known = None
    if "--known" in argv:
        i = argv.index("--known")
        with open(argv[i + 1]) as f:
            known = set(ln.strip() for ln in f
                        if ln.strip() and not ln.startswith("#"))
        del argv[i:i + 2]
    tool = argv[0]
    if len(argv) > 1 and argv[1] == "--root":
        dirs = sorted(p for p in glob.glob(os.path.join(argv[2], "*"))
                      if os.path.isdir(p))
    else:
        dirs = argv[1:]
    stats = {"csv": 0, "columns": 0, "undescribed": set(), "unit_pairs": 0,
             "nc": 0, "nc_values": 0, "xr_files": 0, "known": known or set()}
    nbad = 0
    for d in dirs:
        bad = check_dir(tool, d, stats)
        if bad:
            nbad += 1
            print("FAIL %s" % d + "".join("\n    " + b for b in bad[:20]))
    und = sorted(stats["undescribed"])
    print("outputs_check: %d directories, %d CSV files, %d columns "
          "(%d without a meaning), %d unit pairs with summary.json, %d "
          "netCDF files (%d values compared; xarray: %s), %d failed" %
          (len(dirs), stats["csv"], stats["columns"], len(und),
           stats["unit_pairs"], stats["nc"], stats["nc_values"],
           "%d files" % stats["xr_files"] if HAVE_XR else "not installed",
           nbad))
    # the columns still without a meaning are listed in --known: a column
    # missing from the list fails (a new file must be described), and so
    # does one on the list that has its meaning now (keep the list true)
    new = [u for u in und if known is None or u not in known]
    gone = sorted(known - set(und)) if known is not None else []
    if new:
        print("columns without a meaning (describe them with "
              "coning_csv_describe):\n    " + "\n    ".join(new))
        nbad += 1
    if gone and len(dirs) > 1:
        print("described now, remove from the known list:\n    " +
              "\n    ".join(gone))
        nbad += 1
    return 1 if nbad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
