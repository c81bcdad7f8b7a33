#!/usr/bin/env python3
"""The report's plotting library against the other candidate, on a 1e5-sample
trace (docs/results.md, "The report"; issue 13): uPlot from the npm registry
(report/node_modules, the one the report inlines) against Chart.js as Debian
packages it (apt-get install libjs-chart.js; not a dependency of beltc),
with and without its min/max decimation. Each page is loaded REPEAT times
(default 5) in headless Chromium; printed: the median time from creating
the plot to the end of the first frame drawn, and of zooming to 1 % of the
trace. Not a test: speed is measured here, never asserted.
    bench/plot_libraries.py
"""
import json
import os
import statistics
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tests", "report"))
from report_test import Browser  # noqa: E402

UPLOT = os.path.join(here, "..", "report", "node_modules", "uplot", "dist")
CHART = "/usr/share/javascript/chart.js/chart.min.js"

TRACE = """
const n = 100000, x = new Float64Array(n), y = new Float64Array(n);
let seed = 1;
const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
for (let i = 0; i < n; ++i) {
  x[i] = i * 1e-5;
  y[i] = 400 + 150 * Math.sin(2 * Math.PI * 13.3 * x[i]) + 20 * (random() - 0.5);
}
y[54321] = 900;
const afterFrame = (f) => requestAnimationFrame(() => setTimeout(f, 0));
"""

UPLOT_PAGE = """<!DOCTYPE html><html><head><style>%s</style><script>%s</script></head>
<body><div id="p"></div><script>%s
const t0 = performance.now();
const u = new uPlot({width: 1000, height: 400, scales: {x: {time: false}},
                     series: [{}, {stroke: "red"}], cursor: {drag: {x: true}}},
                    [x, y], document.getElementById("p"));
afterFrame(() => {
  const t1 = performance.now();
  u.setScale("x", {min: 0.5, max: 0.51});
  afterFrame(() => {
    document.body.dataset.result = JSON.stringify({draw: t1 - t0,
                                                   zoom: performance.now() - t1});
  });
});
</script></body></html>"""

CHART_PAGE = """<!DOCTYPE html><html><head><script>%s</script></head>
<body><div style="width:1000px;height:400px"><canvas id="c"></canvas></div><script>%s
const points = Array.from(x, (v, i) => ({x: v, y: y[i]}));
const t0 = performance.now();
const c = new Chart(document.getElementById("c"), {type: "line",
  data: {datasets: [{data: points, borderColor: "red", pointRadius: 0, borderWidth: 1}]},
  options: {animation: false, parsing: false, normalized: true, responsive: false,
            scales: {x: {type: "linear"}},
            plugins: {decimation: {enabled: %s, algorithm: "min-max"}}}});
afterFrame(() => {
  const t1 = performance.now();
  c.options.scales.x.min = 0.5;
  c.options.scales.x.max = 0.51;
  c.update("none");
  afterFrame(() => {
    document.body.dataset.result = JSON.stringify({draw: t1 - t0,
                                                   zoom: performance.now() - t1});
  });
});
</script></body></html>"""


def read(path):
    with open(path) as f:
        return f.read()


def main():
    repeat = int(os.environ.get("REPEAT", "5"))
    pages = {"uPlot 1.6.32 (npm)": UPLOT_PAGE % (read(os.path.join(UPLOT, "uPlot.min.css")),
                                                  read(os.path.join(UPLOT, "uPlot.iife.min.js")),
                                                  TRACE)}
    if os.path.exists(CHART):
        for name, enabled in (("no decimation", "false"), ("min-max decimation", "true")):
            pages["Chart.js (Debian), " + name] = CHART_PAGE % (read(CHART), TRACE, enabled)
    else:
        print("no %s: apt-get install libjs-chart.js to compare" % CHART)
    work = tempfile.mkdtemp()
    browser = Browser(1200, 800)
    try:
        for name, text in pages.items():
            path = os.path.join(work, "page.html")
            with open(path, "w") as f:
                f.write(text)
            results = []
            for k in range(repeat):
                browser.evaluate("if (document.body) document.body.dataset.result = ''; 1")
                browser.page("Page.navigate", {"url": "file://%s?%d" % (path, k)})
                value = ""
                for _ in range(1200):
                    value = browser.evaluate(
                        "document.body ? document.body.dataset.result || '' : ''")
                    if value:
                        break
                    time.sleep(0.05)
                results.append(json.loads(value))
            print("%-40s draw %6.0f ms   zoom to 1 %%: %6.0f ms   (median of %d)" % (
                name, statistics.median(r["draw"] for r in results),
                statistics.median(r["zoom"] for r in results), repeat))
    finally:
        browser.close()


if __name__ == "__main__":
    main()
