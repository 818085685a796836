"""tests/cli/lib/golden.py -- the golden record of every example's summary.

Used by tests/cli/golden_summaries.sh (not a test itself). Run with Debian's
/usr/bin/python3 (standard library only).

  golden.py flatten OUTROOT > file      every OUTROOT/<stem>/summary.json as
                                        "stem<TAB>path<TAB>value" lines, and
                                        the exit status in OUTROOT/<stem>.rc
  golden.py compare GOLDEN NEW MODE     exit 1 listing every difference

A summary is flattened to one line per leaf: the JSON path (keys joined by
'.', list items by [i]) and the value as cJSON printed it (numbers are kept
as text, so "exact" means to the last printed digit; cJSON prints the
shortest of %.15g/%.17g that reads back to the same double).

Every CSV file the run wrote adds one leaf "csv:NAME" with its SHA-256:
the time series and tables are compared byte for byte too. A summary
with a key twice in one object (a section written twice) adds the leaf
"(duplicate keys)", which no golden file holds: it is always a failure.

Left out, because they are not results of the computation: wall-clock
times (keys `wall_s`, `wall`, `wall_*` such as the statistics analysis's
`wall_statistics`, and cr_map's `*_map_time`), the tool
`version`, `deck` (the path the deck was given as) and `doc` (a result's
description text).

MODE: `exact` (text equality of every kept leaf; the default) or
`rel:TOL` (numbers within relative TOL, or absolute TOL near zero;
strings and counts of leaves still exact; CSV digests not compared) for
a change that is meant to move the numbers, such as a new integrator.
"""
import hashlib
import json
import math
import os
import re
import sys

SKIP = re.compile(r"^(wall|wall_s|version|deck|doc)$|^wall_|_map_time$")


def leaves(node, path, out):
    if isinstance(node, dict):
        for k, v in node.items():
            if SKIP.search(k):
                continue
            leaves(v, path + "." + k if path else k, out)
    elif isinstance(node, list):
        if not node:
            out.append((path, "[]"))
        for i, v in enumerate(node):
            leaves(v, "%s[%d]" % (path, i), out)
    else:
        out.append((path, node))


def number_text(raw, dups):
    """JSON text of every number, as cJSON wrote it; keys an object holds
    twice (a summary section written twice) go into dups."""
    def obj(pairs):
        seen = set()
        for k, _ in pairs:
            if k in seen:
                dups.append(k)
            seen.add(k)
        return dict(pairs)
    return json.loads(raw, parse_float=lambda s: ("num", s),
                      parse_int=lambda s: ("num", s), object_pairs_hook=obj)


def fmt(v):
    if isinstance(v, tuple):
        return v[1]
    return json.dumps(v)


def flatten(root):
    for stem in sorted(os.listdir(root)):
        f = os.path.join(root, stem, "summary.json")
        if not os.path.isdir(os.path.join(root, stem)):
            continue
        out = []
        rc = os.path.join(root, stem + ".rc")
        if os.path.isfile(rc):
            with open(rc) as fh:
                out.append(("(exit status)", fh.read().strip()))
        if os.path.isfile(f):
            dups = []
            with open(f) as fh:
                leaves(number_text(fh.read(), dups), "", out)
            if dups:  # never in the golden file: always a difference
                out.append(("(duplicate keys)", ",".join(sorted(set(dups)))))
        for name in sorted(os.listdir(os.path.join(root, stem))):
            if name.endswith(".csv"):
                with open(os.path.join(root, stem, name), "rb") as fh:
                    out.append(("csv:" + name,
                                hashlib.sha256(fh.read()).hexdigest()))
        for p, v in out:
            sys.stdout.write("%s\t%s\t%s\n" % (stem, p, fmt(v)))


def load(path):
    d = {}
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            stem, p, v = line.rstrip("\n").split("\t", 2)
            d[(stem, p)] = v
    return d


def same(a, b, mode):
    if a == b:
        return True
    if mode == "exact":
        return False
    tol = float(mode.split(":", 1)[1])
    try:
        x, y = float(a), float(b)
    except ValueError:
        return False
    if math.isnan(x) or math.isnan(y):
        return False
    return abs(x - y) <= tol * max(abs(x), abs(y), 1.0)


def compare(golden, new, mode):
    g, n = load(golden), load(new)
    bad = 0
    stems = sorted({k[0] for k in g} | {k[0] for k in n})
    for stem in stems:
        gk = {k for k in g if k[0] == stem}
        nk = {k for k in n if k[0] == stem}
        if not nk:
            print("%s: no summary (the example did not run?)" % stem)
            bad += 1
            continue
        if not gk:
            print("%s: not in the golden record (regenerate it)" % stem)
            bad += 1
            continue
        for k in sorted(gk - nk):
            print("%s: %s: missing (golden %s)" % (stem, k[1], g[k]))
            bad += 1
        for k in sorted(nk - gk):
            print("%s: %s: new leaf %s" % (stem, k[1], n[k]))
            bad += 1
        for k in sorted(gk & nk):
            if mode != "exact" and k[1].startswith("csv:"):
                continue
            if not same(g[k], n[k], mode):
                print("%s: %s: golden %s, now %s" % (stem, k[1], g[k], n[k]))
                bad += 1
    print("%d examples, %d leaves compared (%s), %d differences"
          % (len(stems), len(g), mode, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "flatten":
        flatten(sys.argv[2])
    elif len(sys.argv) == 5 and sys.argv[1] == "compare":
        mode = sys.argv[4]
        if mode != "exact" and not re.match(r"^rel:[0-9.eE+-]+$", mode):
            sys.exit("golden.py: mode is exact or rel:TOL, not %s" % mode)
        sys.exit(compare(sys.argv[2], sys.argv[3], mode))
    else:
        sys.exit(__doc__)
