#!/usr/bin/python3
"""Render every report.html in a real browser (issue 14): one headless
Chromium for all of them, driven over the DevTools protocol, so the batch
costs one browser start (about 2 s) and well under a second a page.

For each output directory given (or found under a root with --root):
  * load DIR/report.html from file://, wait for the load event;
  * no console error, no uncaught exception, no request that leaves the
    page (anything but file: and data: URLs is a failure: the report must
    open offline);
  * the DOM holds the results table (#results-table) and one inline
    <figure class="plot"><svg> for every DIR/*.svg the run wrote, each
    with a non-empty bounding box (drawn, not just present);
  * a sweep (DIR/results.csv) has its table of cases (#cases) with a row
    per case;
  * a screenshot (PNG) is taken and must be a real image of the page.
Prints one line per report; exit 1 if any check fails.

  report_check.py OUTDIR...          report_check.py --root DIR
"""
import base64
import csv
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket


def chromium():
    for c in ("chromium", "chromium-browser", "google-chrome"):
        p = shutil.which(c)
        if p:
            return p
    return None


class Browser:
    def __init__(self):
        self.prof = tempfile.mkdtemp(prefix="coning-chromium-")
        self.proc = subprocess.Popen(
            [chromium(), "--headless", "--no-sandbox", "--disable-gpu",
             "--no-first-run", "--disable-extensions",
             "--remote-debugging-port=0", "--user-data-dir=" + self.prof,
             "--window-size=1300,900", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.prof, "DevToolsActivePort")
        for _ in range(300):
            if os.path.exists(port_file) and open(port_file).read().strip():
                break
            time.sleep(0.05)
        port = open(port_file).read().split()[0]
        pages = []
        for _ in range(100):
            pages = json.load(urllib.request.urlopen(
                "http://127.0.0.1:%s/json/list" % port))
            pages = [p for p in pages if p.get("type") == "page"]
            if pages:
                break
            time.sleep(0.05)
        self.ws = websocket.create_connection(
            pages[0]["webSocketDebuggerUrl"], timeout=60)
        self.id = 0
        self.events = []
        for m in ("Page.enable", "Runtime.enable", "Log.enable",
                  "Network.enable"):
            self.call(m)

    def call(self, method, **params):
        self.id += 1
        me = self.id
        self.ws.send(json.dumps({"id": me, "method": method,
                                 "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == me:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m.get("result", {})
            self.events.append(m)

    def wait_event(self, name, timeout=60):
        t0 = time.time()
        while time.time() - t0 < timeout:
            for i, e in enumerate(self.events):
                if e.get("method") == name:
                    del self.events[i]
                    return e
            self.events.append(json.loads(self.ws.recv()))
        raise RuntimeError("timeout waiting for " + name)

    def close(self):
        try:
            self.ws.close()
        finally:
            self.proc.terminate()
            self.proc.wait()
            shutil.rmtree(self.prof, ignore_errors=True)


CHECK_JS = r"""
(() => {
  const figs = [...document.querySelectorAll('figure.plot')];
  return JSON.stringify({
    title: document.title,
    results: !!document.getElementById('results-table'),
    nresults: document.querySelectorAll('#results-table tr').length - 1,
    plots: figs.map(f => {
      const s = f.querySelector('svg');
      const b = s ? s.getBoundingClientRect() : {width: 0, height: 0};
      return {file: f.dataset.file, w: b.width, h: b.height};
    }),
    cases: document.querySelectorAll('#cases tr').length - 1,
    provenance: !!document.getElementById('provenance-table')
  });
})()
"""


def problems_of(events):
    """Console errors, exceptions and requests off the page."""
    bad = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.exceptionThrown":
            bad.append("exception: %s" % p["exceptionDetails"].get("text"))
        elif m == "Runtime.consoleAPICalled" and p.get("type") in (
                "error", "assert"):
            bad.append("console.%s" % p.get("type"))
        elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
            bad.append("console error: %s" % p["entry"].get("text"))
        elif m == "Network.requestWillBeSent":
            url = p["request"]["url"]
            if not (url.startswith("file:") or url.startswith("data:")):
                bad.append("network request: %s" % url)
    return bad


def check(br, d, shots):
    rep = os.path.join(os.path.abspath(d), "report.html")
    if not os.path.exists(rep):
        return ["no report.html"]
    br.events = []
    br.call("Page.navigate", url="file://" + rep)
    br.wait_event("Page.loadEventFired")
    r = json.loads(br.call("Runtime.evaluate", expression=CHECK_JS,
                           returnByValue=True)["result"]["value"])
    bad = problems_of(br.events)
    if not r["results"]:
        bad.append("no results table")
    if not r["provenance"]:
        bad.append("no provenance table")
    svgs = sorted(os.path.basename(p) for p in glob.glob(d + "/*.svg"))
    shown = sorted(p["file"] for p in r["plots"])
    if svgs != shown:
        bad.append("plots %s in the page, %s in the directory" % (shown, svgs))
    for p in r["plots"]:
        if not (p["w"] > 50 and p["h"] > 50):
            bad.append("plot %s not drawn (%gx%g)" % (p["file"], p["w"],
                                                     p["h"]))
    res = os.path.join(d, "results.csv")
    if os.path.exists(res):
        with open(res, newline="") as f:
            ncases = sum(1 for _ in csv.reader(f)) - 1
        if r["cases"] != min(ncases, 2000):
            bad.append("%d case rows in the page, %d in results.csv" %
                       (r["cases"], ncases))
    png = base64.b64decode(br.call("Page.captureScreenshot",
                                   format="png")["data"])
    if png[:8] != b"\x89PNG\r\n\x1a\n" or len(png) < 5000:
        bad.append("screenshot is not an image of the page")
    if shots:
        with open(os.path.join(shots, os.path.basename(d) + ".png"),
                  "wb") as f:
            f.write(png)
    return bad, r


def main(argv):
    shots = None
    if "--shots" in argv:
        i = argv.index("--shots")
        shots = argv[i + 1]
        del argv[i:i + 2]
        os.makedirs(shots, exist_ok=True)
    if argv and argv[0] == "--root":
        dirs = sorted(os.path.dirname(p) for p in
                      glob.glob(os.path.join(argv[1], "*", "report.html")))
    else:
        dirs = argv
    if not chromium():
        print("report_check: no chromium (scripts/install-deps.sh)")
        return 1
    if not dirs:
        print("report_check: no report.html found")
        return 1
    br = Browser()
    nbad = 0
    t0 = time.time()
    try:
        for d in dirs:
            out = check(br, d, shots)
            bad, r = out if isinstance(out, tuple) else (out, {})
            print("%s %s: %d results, %d plots, %d cases%s" % (
                "FAIL" if bad else "ok", d, r.get("nresults", 0),
                len(r.get("plots", [])), max(r.get("cases", 0), 0),
                "".join("\n    " + b for b in bad)))
            nbad += bool(bad)
    finally:
        br.close()
    print("report_check: %d reports, %d failed, %.1f s" %
          (len(dirs), nbad, time.time() - t0))
    return 1 if nbad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
