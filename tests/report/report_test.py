#!/usr/bin/env python3
"""The HTML report of one example in a real browser (docs/results.md, "The report").

Runs the drive with `beltc run --report`, opens DIR/report.html in headless
Chromium and checks, from the page's DOM:
  - no JavaScript error (window.onerror collects them in body[data-errors]) and
    none on the console;
  - every summary figure the page shows equals summary.csv's (the same double);
  - each time series column's least and greatest sample in the page equals the
    CSV file's, to a 32-bit float's precision (decimation keeps the extremes);
  - the drawing's span tangents equal the compiler's to 1e-6 mm;
  - the report is under 5 MB.
It writes a screenshot of each page and of the animation at three instants
into --shots, for a reviewer to look at (not compared).
"""
import argparse
import base64
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

FLOAT32_EPSILON = 2.0 ** -23
BELTC = []  # the beltc under test


class Browser:
    """Headless Chromium driven over its DevTools protocol on a pipe (fds 3 and 4):
    one browser for the page's checks and all its screenshots."""

    def __init__(self, width, height):
        commands_read, self._commands = os.pipe()
        self._replies, replies_write = os.pipe()

        def child():
            os.dup2(commands_read, 3)
            os.dup2(replies_write, 4)

        self.process = subprocess.Popen(
            ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
             "--remote-debugging-pipe", "about:blank"],
            pass_fds=(3, 4), preexec_fn=child, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)
        os.close(commands_read)
        os.close(replies_write)
        self.buffer = b""
        self.last = 0
        self.events = []
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.send("Target.attachToTarget",
                                 {"targetId": target, "flatten": True})["sessionId"]
        self.page("Runtime.enable")
        self.page("Page.enable")
        self.page("Log.enable")  # Chromium's own errors (an SVG attribute it cannot take)
        self.page("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    def _message(self):
        while b"\0" not in self.buffer:
            chunk = os.read(self._replies, 1 << 16)
            if not chunk:
                raise RuntimeError("Chromium closed its pipe")
            self.buffer += chunk
        text, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(text)

    def send(self, method, params=None, session=None):
        self.last += 1
        message = {"id": self.last, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._commands, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._message()
            if reply.get("id") == self.last:
                if "error" in reply:
                    raise RuntimeError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def page(self, method, params=None):
        return self.send(method, params, self.session)

    def evaluate(self, expression):
        r = self.page("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        if "exceptionDetails" in r:
            raise RuntimeError("%s: %s" % (expression, r["exceptionDetails"]))
        return r["result"].get("value")

    def open(self, url, timeout=60):
        # (a page still open says it is not ready until the new one is built)
        self.evaluate("if (document.body) document.body.dataset.ready = ''; 1")
        self.page("Page.navigate", {"url": url})
        deadline = time.monotonic() + timeout
        while self.evaluate("document.body ? document.body.dataset.ready || '' : ''") != "1":
            if time.monotonic() > deadline:
                raise RuntimeError("the page did not finish building in %d s" % timeout)
            time.sleep(0.05)

    def screenshot(self, path):
        data = self.page("Page.captureScreenshot", {"format": "png"})["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))

    def console_errors(self):
        found = []
        for e in self.events:
            if e.get("method") == "Runtime.exceptionThrown":
                found.append(json.dumps(e["params"]["exceptionDetails"])[:500])
            elif (e.get("method") == "Runtime.consoleAPICalled" and
                  e["params"]["type"] in ("error", "assert")):
                found.append(json.dumps(e["params"]["args"])[:500])
            elif (e.get("method") == "Log.entryAdded" and
                  e["params"]["entry"]["level"] == "error"):
                found.append(json.dumps(e["params"]["entry"])[:500])
        return found

    def close(self):
        try:
            self.send("Browser.close")
        except RuntimeError:
            pass
        self.process.wait(timeout=30)


# What the checks read from the page, as JSON.
READ_PAGE = """JSON.stringify({
  errors: document.body.dataset.errors,
  loadMs: document.body.dataset.loadMs,
  tangent: document.getElementById("layout-drawing").dataset.tangentErrorMm,
  wrap: document.getElementById("layout-drawing").dataset.wrapErrorDeg,
  plots: [...document.querySelectorAll("#speed .plot")].map((box) => ({
    columns: JSON.parse(box.dataset.columns), data: box.uplot.data,
    bands: box.uplot.bands.map((b) => b.series)})),
  figures: [...document.querySelectorAll("#points td[data-column]")].map((td) =>
    [td.parentNode.dataset.analysis, td.parentNode.dataset.speed, td.dataset.column,
     td.dataset.value]),
  extremes: [...document.querySelectorAll("#trace-extremes tr[data-min]")].map((tr) =>
    [Number(tr.dataset.point), tr.dataset.column, Number(tr.dataset.min),
     Number(tr.dataset.max)]),
})"""


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--beltc", required=True)
    p.add_argument("--drive", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--shots", required=True)
    p.add_argument("--decimate", help="then report again with --series-bytes DECIMATE")
    o = p.parse_args()
    if not shutil.which("chromium"):
        fail("chromium is not installed (the README's set-up command installs it)")
    shutil.rmtree(o.work, ignore_errors=True)
    os.makedirs(o.work)
    out = os.path.join(o.work, "results")
    env = dict(os.environ, BELTC_CACHE_DIR=os.path.join(o.work, "cache"))
    started = time.monotonic()
    r = subprocess.run([o.beltc, "run", o.drive, "--out", out, "--report", "-j2"],
                       capture_output=True, text=True, env=env)
    if r.returncode not in (0, 2):
        fail("beltc run --report exited with %d:\n%s%s" % (r.returncode, r.stdout, r.stderr))
    print("beltc run --report: %.1f s" % (time.monotonic() - started))
    report = os.path.join(out, "report.html")
    size = os.path.getsize(report)
    print("report.html: %.2f MB" % (size / 1e6))
    if size >= 5e6:
        fail("report.html is %d bytes, not under 5 MB" % size)
    url = "file://" + os.path.abspath(report)

    BELTC.append(o.beltc)
    started = time.monotonic()
    browser = Browser(1200, 1300)
    try:
        check_page(browser, url, out, o.shots, started,
                   (o.beltc, o.decimate) if o.decimate else None)
    finally:
        browser.close()


def check_page(browser, url, out, shots_directory, started, decimated):
    browser.open(url)
    page = json.loads(browser.evaluate(READ_PAGE))
    print("headless Chromium: the page built %s ms after its loading began (%.2f s with "
          "Chromium's start)" % (page["loadMs"], time.monotonic() - started))
    if page["errors"] != "[]":
        fail("JavaScript errors: " + page["errors"])

    # Summary figures against summary.csv.
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header = [h.rsplit(" [", 1)[0] for h in rows[0]]
    csv_values = {}
    for row in rows[1:]:
        for name, cell in zip(header[3:-1], row[3:-1]):
            csv_values[(row[0], row[1], name)] = cell
    if not page["figures"]:
        fail("the page shows no summary figures")
    for analysis, speed, column, value in page["figures"]:
        speed_label = format(float(speed), ".3f").rstrip("0").rstrip(".")
        cell = csv_values.get((analysis, speed_label, column))
        if cell is None:
            fail("the page shows %s of %s at %s rpm, summary.csv has no such cell" %
                 (column, analysis, speed))
        if (cell == "") != (value == "") or (cell and float(cell) != float(value)):
            fail("%s of %s at %s rpm: the page shows %r, summary.csv has %r" %
                 (column, analysis, speed, value, cell))
    shown = {(a, format(float(sp), ".3f").rstrip("0").rstrip("."), c)
             for a, sp, c, _ in page["figures"]}
    if shown != set(csv_values):
        fail("the page shows %d summary figures, summary.csv has %d (missing, e.g.: %s)" %
             (len(shown), len(csv_values), sorted(set(csv_values) - shown)[:3]))
    print("%d summary figures equal summary.csv's, all of them" % len(page["figures"]))

    # The plots over speed show the summary's columns, bands upper over lower.
    by_point = {(a, format(float(sp), ".3f").rstrip("0").rstrip(".")): None
                for a, sp, _, _ in page["figures"]}
    plotted = 0
    for plot in page["plots"]:
        x = plot["data"][0]
        for line, column in enumerate(plot["columns"]):
            if column is None:
                continue
            values = plot["data"][line + 1]
            # The analysis is the one whose points have these speeds and values.
            for speed, value in zip(x, values):
                label = format(float(speed), ".3f").rstrip("0").rstrip(".")
                cells = [csv_values[(a, sp, column)] for (a, sp) in by_point
                         if sp == label and (a, sp, column) in csv_values]
                expected = [float(c) if c else None for c in cells]
                if value not in expected:
                    fail("a plot over speed shows %r for %s at %s rpm; summary.csv has %s" %
                         (value, column, speed, expected))
                plotted += 1
        for upper, lower in plot["bands"]:
            for u, l in zip(plot["data"][upper], plot["data"][lower]):
                if u is not None and l is not None and u < l:
                    fail("a band's upper line %s lies below its lower one %s" %
                         (plot["columns"][upper - 1], plot["columns"][lower - 1]))
    print("%d points of %d plots over speed are summary.csv's" % (plotted, len(page["plots"])))

    check_extremes(page, out)

    error = float(page["tangent"] or "inf")
    if not error < 1e-6:
        fail("the drawing's span tangents are %g mm from the compiler's" % error)
    print("the drawing's tangents are within %.2g mm of the compiler's" % error)
    wrap = float(page["wrap"] or "inf")
    if not wrap < 1e-6:
        fail("the drawing's wraps are %g deg from the compiler's" % wrap)
    print("the drawing's wraps are within %.2g deg of the compiler's" % wrap)

    # Screenshots for a reviewer, and every page visited without an error.
    shutil.rmtree(shots_directory, ignore_errors=True)
    os.makedirs(shots_directory)
    tabs = ["drive", "layout", "speed", "traces", "design", "campbell"]
    shots = [(tab, "tab=" + tab) for tab in tabs]
    shots += [("animation-%s" % at, "tab=animation&point=0&at=%s" % at)
              for at in ("0", "0.37", "1")]
    for name, fragment in shots:
        browser.evaluate("location.hash = %s; 1" % json.dumps(fragment))
        time.sleep(0.3)
        browser.screenshot(os.path.join(shots_directory, name + ".png"))
    # Playback: at real time the clock advances.
    if browser.evaluate("document.getElementById('animation-play') !== null"):
        before = float(browser.evaluate(
            "document.getElementById('animation-drawing').dataset.time"))
        browser.evaluate("document.getElementById('animation-rate').value = '1';"
                         "document.getElementById('animation-play').click(); 1")
        time.sleep(0.6)
        after = float(browser.evaluate(
            "document.getElementById('animation-drawing').dataset.time"))
        browser.evaluate("document.getElementById('animation-play').click(); 1")
        if after == before:
            fail("the animation did not advance while playing (t = %g s)" % before)
        print("playing, the animation went from t = %.4f s to %.4f s" % (before, after))
    errors = browser.evaluate("document.body.dataset.errors")
    if errors != "[]":
        fail("JavaScript errors on the pages: " + errors)
    console = browser.console_errors()
    if console:
        fail("errors on the console:\n" + "\n".join(console))
    print("screenshots in " + shots_directory)

    if decimated:
        # The same results in a report of a tenth of the samples: decimated, and
        # every peak still there.
        r = subprocess.run([decimated[0], "report", out, "--series-bytes", decimated[1]],
                           capture_output=True, text=True)
        if r.returncode != 0:
            fail("beltc report --series-bytes: " + r.stdout + r.stderr)
        browser.open(url + "?decimated")
        page = json.loads(browser.evaluate(READ_PAGE))
        if page["errors"] != "[]":
            fail("JavaScript errors in the decimated report: " + page["errors"])
        shown = browser.evaluate("JSON.stringify(JSON.parse(document.getElementById("
                                 "'beltc-data').textContent).series.map((s) => "
                                 "[s.rows, s.shown, s.decimated]))")
        series = json.loads(shown)
        if not any(d for _, _, d in series):
            fail("--series-bytes %s decimated nothing: %s" % (decimated[1], series))
        print("decimated (rows, shown): %s" % [(r, s) for r, s, _ in series])
        check_extremes(page, out)
        browser.evaluate("location.hash = 'tab=traces'; 1")
        time.sleep(0.3)
        browser.screenshot(os.path.join(shots_directory, "traces-decimated.png"))
        if browser.console_errors():
            fail("errors on the console:\n" + "\n".join(browser.console_errors()))

    # A directory with a series missing: a report of the rest, the warning
    # on the page, no error.
    series = [p["series"] for p in json.load(open(os.path.join(out, "summary.json")))[
        "operating_points"] if p["series"]]
    if series:
        os.remove(os.path.join(out, series[0]))
        r = subprocess.run([BELTC[0], "report", out], capture_output=True, text=True)
        if r.returncode != 0 or (series[0] + " is missing") not in r.stderr:
            fail("beltc report on a directory without %s: %d\n%s%s" %
                 (series[0], r.returncode, r.stdout, r.stderr))
        browser.open(url + "?damaged")
        warning = browser.evaluate("(document.getElementById('report-warnings') || {})"
                                   ".textContent || ''")
        if series[0] + " is missing" not in warning:
            fail("the page does not say %s is missing: %r" % (series[0], warning))
        for tab in ("traces", "animation"):
            browser.evaluate("location.hash = 'tab=%s'; 1" % tab)
            time.sleep(0.2)
        if browser.evaluate("document.body.dataset.errors") != "[]" or browser.console_errors():
            fail("errors on the page of the damaged directory: %s %s" % (
                browser.evaluate("document.body.dataset.errors"), browser.console_errors()))
        browser.screenshot(os.path.join(shots_directory, "damaged.png"))
        print("without %s: the report of the rest, and its warning on the page" % series[0])


def check_extremes(page, out):
    """Each series column's least and greatest sample in the page against the file."""
    with open(os.path.join(out, "summary.json")) as f:
        points = json.load(f)["operating_points"]
    columns = {}
    for point, column, lo, hi in page["extremes"]:
        columns.setdefault(point, {})[column] = (lo, hi)
    checked = 0
    for point, shown in columns.items():
        with open(os.path.join(out, points[point]["series"]), newline="") as f:
            reader = csv.reader(f)
            names = [h.rsplit(" [", 1)[0] for h in next(reader)]
            names[0] = "time"
            data = [[float(v) for v in row] for row in reader]
        for c, name in enumerate(names):
            values = [row[c] for row in data]
            for shown_value, exact in zip(shown[name], (min(values), max(values))):
                if abs(shown_value - exact) > 2 * FLOAT32_EPSILON * abs(exact) + 1e-37:
                    fail("%s of %s: the page's extreme %r, the file's %r" %
                         (name, points[point]["series"], shown_value, exact))
            checked += 1
    if points and any(p["series"] for p in points) and not checked:
        fail("the page shows no time series")
    print("%d series columns' least and greatest samples equal the files'" % checked)


if __name__ == "__main__":
    main()
