// beltc's HTML report (docs/results.md, "The report"). The results are in
// the page (#beltc-data, written by runtime/src/report.cpp); this script
// builds the page from them: the drive, its layout, the plots over engine
// speed, the time traces, the design table, the Campbell diagram and the
// animated drive. Plots are uPlot's; the layout and animation are SVG.
// Hooks for the browser tests: data-* attributes (body[data-ready],
// body[data-errors], #points td[data-value], #trace-extremes, #layout-drawing).
"use strict";

(function () {
  const errors = [];
  window.addEventListener("error", (e) => {
    errors.push(String(e.message));
    document.body.dataset.errors = JSON.stringify(errors);
  });
  document.body.dataset.errors = "[]";

  const data = JSON.parse(document.getElementById("beltc-data").textContent);
  const summary = data.summary;
  const model = summary.model || {};
  const palette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                   "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"];
  const colour = (i) => palette[i % palette.length];

  // ---- small helpers -------------------------------------------------
  function el(tag, attributes, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes || {})) {
      if (k === "class") e.className = v;
      else if (k.startsWith("data-")) e.setAttribute(k, v);
      else if (k === "text") e.textContent = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) if (c != null) e.append(c);
    return e;
  }
  const svgNS = "http://www.w3.org/2000/svg";
  function svg(tag, attributes) {
    const e = document.createElementNS(svgNS, tag);
    for (const [k, v] of Object.entries(attributes || {})) e.setAttribute(k, v);
    return e;
  }
  function fmt(v, digits) {
    if (v === null || v === undefined) return "";
    if (typeof v !== "number") return String(v);
    return Number(v.toPrecision(digits || 4)).toString();
  }
  function decode(base64) {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    return new Float32Array(bytes.buffer);
  }
  function table(header, rows) {
    const t = el("table", {class: "grid"});
    t.append(el("thead", {}, el("tr", {}, ...header.map((h) => el("th", {text: h})))));
    const body = el("tbody");
    for (const r of rows) body.append(r);
    t.append(body);
    return t;
  }
  const pointLabel = (p) => p.analysis + " at " + p.speed_rpm + " rpm";

  // ---- the page's frame: a heading, tabs, sections -----------------------
  document.title = (summary.drive || "Drive") + ": beltc report";
  const tabs = el("nav", {class: "tabs"});
  const main = el("main");
  document.body.append(el("header", {},
    el("h1", {text: (summary.drive || "Drive") + " — beltc report"}),
    el("p", {class: "meta", text: summary.source + " (content hash " + summary.source_hash +
      ", identity " + summary.identity + "), beltc " + summary.beltc}), tabs), main);
  const sections = {};
  function section(id, title) {
    const s = el("section", {id: id, class: "page"}, el("h2", {text: title}));
    sections[id] = s;
    main.append(s);
    tabs.append(el("a", {href: "#tab=" + id, "data-tab": id, text: title}));
    return s;
  }
  function show(id) {
    for (const [k, s] of Object.entries(sections)) s.hidden = k !== id;
    for (const a of tabs.children) a.classList.toggle("current", a.dataset.tab === id);
    window.dispatchEvent(new Event("resize"));
  }
  function hashParameters() {
    const out = {};
    for (const part of location.hash.replace(/^#/, "").split("&")) {
      const [k, v] = part.split("=");
      if (k) out[decodeURIComponent(k)] = decodeURIComponent(v || "");
    }
    return out;
  }

  // ---- the drive: analyses, operating points, warnings --------------------
  const overview = section("drive", "Drive");
  const points = summary.operating_points || [];
  if ((data.warnings || []).length) {
    overview.append(el("div", {class: "warning", id: "report-warnings"},
      el("strong", {text: "Not everything is here: "}),
      el("ul", {}, ...data.warnings.map((w) => el("li", {text: w})))));
  }
  overview.append(el("h3", {text: "Analyses"}), table(
    ["analysis", "speeds [rpm]", "settle", "record", "output every [s]", "integrator", "rtol",
     "atol", "crank", "modes"],
    (summary.analyses || []).map((a) => el("tr", {},
      el("td", {text: a.name}), el("td", {text: a.speeds_rpm.map((s) => fmt(s, 6)).join(", ")}),
      el("td", {text: a.settle + " " + a.settle_unit}),
      el("td", {text: a.record + " " + a.record_unit}),
      el("td", {text: String(a.output_every_s)}), el("td", {text: a.integrator}),
      el("td", {text: String(a.relative_tolerance)}),
      el("td", {text: String(a.absolute_tolerance)}),
      el("td", {text: a.uniform_crank ? "uniform" : "excited"}),
      el("td", {text: a.modes ? "yes" : "no"})))));
  const pointRows = points.map((p, k) => el("tr", {"data-point": k, "data-analysis": p.analysis,
      "data-speed": p.speed_rpm},
    el("td", {text: p.analysis}), el("td", {text: String(p.speed_rpm)}),
    el("td", {class: p.status === "ok" ? "ok" : "bad", text: p.status}),
    el("td", {text: p.steps == null ? "" : String(p.steps)}),
    el("td", {text: p.events == null ? "" : String(p.events)}),
    el("td", {text: p.run_time_s == null ? "" : fmt(p.run_time_s, 3)}),
    el("td", {text: (p.warnings || []).join("; ")})));
  overview.append(el("h3", {text: "Operating points"}), table(
    ["analysis", "speed [rpm]", "status", "steps", "events", "run time [s]", "warnings"],
    pointRows));
  // Every summary figure, at full precision (what the tests compare with summary.csv).
  const columns = summary.columns || [];
  const figures = table(["analysis", "speed [rpm]"].concat(columns.map((c) =>
      c.name + " [" + c.unit + "]")),
    points.map((p) => el("tr", {"data-analysis": p.analysis, "data-speed": p.speed_rpm},
      el("td", {text: p.analysis}), el("td", {text: String(p.speed_rpm)}),
      ...columns.map((c) => {
        const v = p.values ? p.values[c.name] : null;
        return el("td", {"data-column": c.name, "data-value": v == null ? "" : String(v),
                         text: fmt(v, 5)});
      }))));
  figures.id = "points";
  overview.append(el("details", {}, el("summary", {text: "Every summary figure"}),
    el("div", {class: "scroll"}, figures)));

  // ---- geometry of the drawing (mm, y up) ---------------------------------
  const pulleys = model.pulleys || [];
  const tensioners = model.tensioners || [];
  const spans = model.spans || [];
  const pulleyByName = Object.fromEntries(pulleys.map((p) => [p.name, p]));
  const sense = (p) => (p.rotation === "counter-clockwise" ? 1 : -1);
  // The belt's tangent from pulley a (centre ca) to b: it leaves a at
  // ca + rho_a m and arrives at cb + rho_b m, rho the radius signed by the
  // sense of rotation and m the travel direction turned by -90 degrees
  // (physics.md §2: the same tangents as the model's, for drawing only).
  function tangent(a, ca, b, cb) {
    const ra = sense(a) * a.radius_mm, rb = sense(b) * b.radius_mm;
    const dx = cb[0] - ca[0], dy = cb[1] - ca[1];
    const L = Math.hypot(dx, dy);
    const s = (ra - rb) / L;
    if (!(Math.abs(s) <= 1)) return null;
    const phi = Math.atan2(dy, dx) + Math.asin(s);
    const m = [Math.sin(phi), -Math.cos(phi)];
    return [[ca[0] + ra * m[0], ca[1] + ra * m[1]], [cb[0] + rb * m[0], cb[1] + rb * m[1]]];
  }
  function armCentre(t, angleDeg) {
    const a = angleDeg * Math.PI / 180;
    return [t.pivot_mm[0] + t.arm_length_mm * Math.cos(a),
            t.pivot_mm[1] + t.arm_length_mm * Math.sin(a)];
  }
  // The extent of the drawing.
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  function extend(x, y, r) {
    minX = Math.min(minX, x - r); maxX = Math.max(maxX, x + r);
    minY = Math.min(minY, y - r); maxY = Math.max(maxY, y + r);
  }
  for (const p of pulleys) extend(p.centre_mm[0], p.centre_mm[1], p.radius_mm);
  for (const t of tensioners) {
    extend(t.pivot_mm[0], t.pivot_mm[1], 10);
    const p = pulleyByName[t.pulley];
    for (const a of (t.stops_deg || [])) {
      const c = armCentre(t, a);
      extend(c[0], c[1], p ? p.radius_mm : 0);
    }
    if (t.strut_anchor_mm) extend(t.strut_anchor_mm[0], t.strut_anchor_mm[1], 5);
  }
  const margin = 40;
  const X = (x) => x - minX + margin, Y = (y) => maxY - y + margin;

  // Draws the drive into `root` (an <svg>); returns an update(state)
  // function: state gives each pulley's turn (rad), each arm's angle (deg)
  // and each span's force (N) (null: nominal).
  function drawDrive(root) {
    root.setAttribute("viewBox", "0 0 " + (maxX - minX + 2 * margin) + " " +
                      (maxY - minY + 2 * margin));
    const layer = (name) => { const g = svg("g", {class: name}); root.append(g); return g; };
    const armLayer = layer("arms"), pulleyLayer = layer("pulleys"), spanLayer = layer("spans"),
          labelLayer = layer("labels");
    const arms = tensioners.map((t) => {
      const g = svg("g", {class: "arm"});
      g.append(svg("line", {class: "arm-line"}));
      if (t.strut_anchor_mm) g.append(svg("line", {class: "strut"}));
      for (const a of (t.stops_deg || [])) {
        const c = armCentre(t, a);
        g.append(svg("line", {class: "stop", x1: X(t.pivot_mm[0]), y1: Y(t.pivot_mm[1]),
                                x2: X(c[0]), y2: Y(c[1])}));
      }
      g.append(svg("circle", {class: "pivot", cx: X(t.pivot_mm[0]), cy: Y(t.pivot_mm[1]), r: 5}));
      const title = svg("title");
      title.textContent = "tensioner " + t.name + " (" + t.type + "): pivot (" +
        t.pivot_mm.map((v) => fmt(v, 5)).join(", ") + ") mm, arm " + fmt(t.arm_length_mm) +
        " mm, nominal angle " + fmt(t.nominal_angle_deg) + " deg" +
        (t.stops_deg ? ", stops " + t.stops_deg.map((v) => fmt(v)).join(" and ") + " deg" : "");
      g.append(title);
      armLayer.append(g);
      return g;
    });
    const spanLines = spans.map((s) => {
      const line = svg("line", {class: "span"});
      const title = svg("title");
      title.textContent = "span " + s.name;
      line.append(title);
      spanLayer.append(line);
      return line;
    });
    const arrows = spans.map(() => {
      const a = svg("polygon", {class: "arrow"});
      spanLayer.append(a);
      return a;
    });
    const wheels = pulleys.map((p) => {
      const g = svg("g", {class: "pulley " + p.side + (p.crank ? " crank" : "")});
      g.append(svg("circle", {class: "rim", r: p.radius_mm}));
      g.append(svg("circle", {class: "hub", r: Math.min(6, p.radius_mm / 4)}));
      g.append(svg("line", {class: "mark", x1: 0, y1: 0, x2: p.radius_mm, y2: 0}));
      const title = svg("title");
      title.textContent = "pulley " + p.name + ": " + (p.side === "back" ? "back side" :
        "inner side") + ", radius " + fmt(p.radius_mm) + " mm, centre (" +
        p.centre_mm.map((v) => fmt(v, 5)).join(", ") + ") mm, wrap " + fmt(p.wrap_deg) +
        " deg, turns " + p.rotation + (p.crank ? ", the crank" : "") +
        (p.tensioner ? ", on the arm of " + p.tensioner : "") +
        (p.slip !== "none" ? ", slip = " + p.slip : "");
      g.append(title);
      pulleyLayer.append(g);
      const label = svg("text", {class: "name"});
      label.textContent = p.name;
      labelLayer.append(label);
      return {g: g, label: label};
    });
    // The belt on each pulley: an arc from where it arrives to where it leaves.
    const wraps = pulleys.map(() => {
      const a = svg("path", {class: "wrap"});
      spanLayer.append(a);
      return a;
    });
    let forceScale = 1;
    function update(state) {
      update.wraps = {};
      const centres = pulleys.map((p) => p.centre_mm.slice());
      tensioners.forEach((t, i) => {
        const angle = state && state.arms ? state.arms[i] : t.nominal_angle_deg;
        const c = armCentre(t, angle);
        if (pulleyByName[t.pulley]) centres[pulleys.indexOf(pulleyByName[t.pulley])] = c;
        const line = arms[i].querySelector(".arm-line");
        line.setAttribute("x1", X(t.pivot_mm[0])); line.setAttribute("y1", Y(t.pivot_mm[1]));
        line.setAttribute("x2", X(c[0])); line.setAttribute("y2", Y(c[1]));
        const strut = arms[i].querySelector(".strut");
        if (strut) {
          const a = angle * Math.PI / 180;
          strut.setAttribute("x1", X(t.pivot_mm[0] + t.strut_attachment_mm * Math.cos(a)));
          strut.setAttribute("y1", Y(t.pivot_mm[1] + t.strut_attachment_mm * Math.sin(a)));
          strut.setAttribute("x2", X(t.strut_anchor_mm[0]));
          strut.setAttribute("y2", Y(t.strut_anchor_mm[1]));
        }
      });
      pulleys.forEach((p, i) => {
        const turn = state && state.turns ? state.turns[i] : 0;
        wheels[i].g.setAttribute("transform", "translate(" + X(centres[i][0]) + " " +
          Y(centres[i][1]) + ") rotate(" + (-turn * 180 / Math.PI) + ")");
        wheels[i].label.setAttribute("x", X(centres[i][0]));
        wheels[i].label.setAttribute("y", Y(centres[i][1] - p.radius_mm) + 14);
      });
      const arrives = {}, leaves = {};
      spans.forEach((s, i) => {
        const a = pulleyByName[s.from], b = pulleyByName[s.to];
        const ends = tangent(a, centres[pulleys.indexOf(a)], b, centres[pulleys.indexOf(b)]);
        if (!ends) return;
        leaves[s.from] = ends[0];
        arrives[s.to] = ends[1];
        const line = spanLines[i];
        line.setAttribute("x1", X(ends[0][0])); line.setAttribute("y1", Y(ends[0][1]));
        line.setAttribute("x2", X(ends[1][0])); line.setAttribute("y2", Y(ends[1][1]));
        const force = state && state.forces ? state.forces[i] : null;
        line.classList.toggle("slack", force !== null && force <= 0);
        line.style.stroke = force === null || force <= 0 ? "" : heat(force / forceScale);
        // The belt's direction of travel, at the span's middle.
        const mx = (ends[0][0] + ends[1][0]) / 2, my = (ends[0][1] + ends[1][1]) / 2;
        const dx = ends[1][0] - ends[0][0], dy = ends[1][1] - ends[0][1];
        const L = Math.hypot(dx, dy) || 1, ux = dx / L, uy = dy / L, h = 7;
        arrows[i].setAttribute("points", [
          [mx + ux * h, my + uy * h], [mx - ux * h - uy * h * 0.7, my - uy * h + ux * h * 0.7],
          [mx - ux * h + uy * h * 0.7, my - uy * h - ux * h * 0.7]]
          .map((q) => X(q[0]) + "," + Y(q[1])).join(" "));
      });
      pulleys.forEach((p, i) => {
        const from = arrives[p.name], to = leaves[p.name];
        if (!from || !to) { wraps[i].setAttribute("d", ""); return; }
        const c = centres[i];
        const turn = (Math.atan2(to[1] - c[1], to[0] - c[0]) -
                      Math.atan2(from[1] - c[1], from[0] - c[0])) * sense(p);
        const wrap = ((turn % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
        update.wraps[p.name] = wrap * 180 / Math.PI;
        // y is flipped on the screen: counter-clockwise is SVG's sweep 0.
        wraps[i].setAttribute("d", "M " + X(from[0]) + " " + Y(from[1]) + " A " + p.radius_mm +
          " " + p.radius_mm + " 0 " + (wrap > Math.PI ? 1 : 0) + " " + (sense(p) > 0 ? 0 : 1) +
          " " + X(to[0]) + " " + Y(to[1]));
      });
      return centres;
    }
    update.setForceScale = (f) => { forceScale = f > 0 ? f : 1; };
    update.spanTitle = (i, text) => { spanLines[i].firstChild.textContent = text; };
    return update;
  }
  // Blue (no force) to red (the greatest force of the run).
  function heat(x) {
    const f = Math.max(0, Math.min(1, x));
    return "hsl(" + Math.round(230 * (1 - f)) + ", 85%, 45%)";
  }

  // ---- the layout ----------------------------------------------------------
  const layoutSection = section("layout", "Layout");
  const layoutSvg = svg("svg", {id: "layout-drawing", class: "drive"});
  layoutSection.append(el("p", {class: "note", text: "To scale; the belt's direction on each " +
    "span; back-side pulleys dashed, arms with their pivot and stops. Hover an element for " +
    "its figures."}), layoutSvg);
  const drawLayout = drawDrive(layoutSvg);
  drawLayout(null);
  // The drawing's tangents against the compiler's (model.spans).
  let tangentError = 0;
  for (const s of spans) {
    const a = pulleyByName[s.from], b = pulleyByName[s.to];
    const ends = tangent(a, a.centre_mm, b, b.centre_mm);
    if (!ends) { tangentError = Infinity; continue; }
    const d = Math.max(Math.hypot(ends[0][0] - s.leaves_at_mm[0], ends[0][1] - s.leaves_at_mm[1]),
                       Math.hypot(ends[1][0] - s.arrives_at_mm[0], ends[1][1] - s.arrives_at_mm[1]));
    tangentError = Math.max(tangentError, d);
  }
  layoutSvg.dataset.tangentErrorMm = String(tangentError);
  // The drawn belt's wrap on each pulley against the compiler's.
  let wrapError = 0;
  for (const p of pulleys)
    if (p.name in drawLayout.wraps)
      wrapError = Math.max(wrapError, Math.abs(drawLayout.wraps[p.name] - p.wrap_deg));
  layoutSvg.dataset.wrapErrorDeg = String(wrapError);
  // The design's figures in the hover texts, at the first operating point.
  const design = data.design;
  if (design && design.operating_points && design.operating_points.length) {
    const d0 = design.operating_points[0];
    (d0.spans || []).forEach((s, i) => {
      if (i < spans.length) drawLayout.spanTitle(i, "span " + s.name + ": " + fmt(s.length_mm) +
        " mm, static tension " + fmt(s.tension_N) + " N (" + pointLabel({analysis: d0.analysis,
        speed_rpm: d0.speed_rpm}) + ")");
    });
  }

  // ---- plots ---------------------------------------------------------------
  function plot(parent, title, xLabel, yLabel, x, lines, options) {
    const box = el("div", {class: "plot"});
    parent.append(box);
    const series = [{label: xLabel}];
    const values = [x];
    const bands = [];
    lines.forEach((l) => {
      const one = {label: l.label, stroke: l.colour, width: l.width || 1.5, dash: l.dash,
                   points: {show: l.points || x.length < 40, size: l.points ? 7 : 5},
                   spanGaps: false};
      if (l.points) one.paths = () => null;  // points only
      series.push(one);
      values.push(l.values);
      // uPlot's band: [the upper series, the lower one]
      if (l.band) bands.push({series: [l.band, values.length - 1], fill: l.colour + "22"});
    });
    // Which summary column each line shows (for the browser test).
    box.dataset.columns = JSON.stringify(lines.map((l) => l.column || null));
    const width = Math.max(400, Math.min(1100, (parent.clientWidth || 1000) - 10));
    const u = new uPlot({
      title: title, width: width, height: (options && options.height) || 320,
      scales: {x: {time: false}, y: options && options.logY ? {distr: 3} : {}},
      series: series, bands: bands,
      axes: [{label: xLabel}, {label: yLabel, size: 70}],
      cursor: {drag: {x: true, y: false}},
      legend: {live: true},
    }, values, box);
    box.uplot = u;
    return u;
  }

  // ---- over engine speed (the paper's Figs 9-11 and 13) --------------------
  const speedSection = section("speed", "Over engine speed");
  const byAnalysis = {};
  points.forEach((p) => { (byAnalysis[p.analysis] = byAnalysis[p.analysis] || []).push(p); });
  const columnOf = (element, quantity, statistic) => columns.find((c) =>
    c.element === element && c.quantity === quantity && (c.statistic || null) === statistic);
  const elementsWith = (quantity, statistic, kind) => {
    const seen = [];
    for (const c of columns)
      if (c.quantity === quantity && (c.statistic || null) === statistic &&
          (!kind || c.kind === kind) && !seen.includes(c.element)) seen.push(c.element);
    return seen;
  };
  function speedPlot(parent, unsorted, title, yLabel, quantity, stats, kind, only) {
    const elements = elementsWith(quantity, stats.line, kind).filter((e) =>
      !only || only.includes(e));
    if (!elements.length) return;
    const list = unsorted.slice().sort((a, b) => a.speed_rpm - b.speed_rpm);
    const x = list.map((p) => p.speed_rpm);
    const value = (p, name) => (p.values && p.values[name] != null ? p.values[name] : null);
    const lines = [];
    elements.forEach((e, i) => {
      const c = colour(i);
      const main = columnOf(e, quantity, stats.line);
      lines.push({label: e + (stats.line ? " " + stats.line : ""), colour: c, width: 2,
                  column: main.name, values: list.map((p) => value(p, main.name))});
      const mainIndex = lines.length;
      for (const extra of stats.band || []) {
        const col = columnOf(e, quantity, extra);
        if (!col) continue;
        lines.push({label: e + " " + extra, colour: c, width: 0.75, dash: [4, 3],
                    column: col.name, values: list.map((p) => value(p, col.name))});
      }
      if ((stats.band || []).length === 2 && lines.length === mainIndex + 2)
        lines[mainIndex + 1].band = mainIndex + 1;
    });
    plot(parent, title, "crank speed [rpm]", yLabel, x, lines);
  }
  let speedPlots = 0;
  for (const [name, list] of Object.entries(byAnalysis)) {
    if (list.length < 2) continue;
    ++speedPlots;
    const part = el("div", {class: "analysis"}, el("h3", {text: "Analysis " + name}));
    speedSection.append(part);
    speedPlot(part, list, "Span forces (Fig. 9): mean, min and max", "force [N]", "force",
              {line: "mean", band: ["max", "min"]}, "span");
    speedPlot(part, list, "Hub loads (Fig. 10): max and min", "hub load [N]", "hub_load",
              {line: "max", band: ["min"]}, "pulley");
    speedPlot(part, list, "Tensioner arm angle (Fig. 11): mean", "angle [deg]", "angle",
              {line: "mean"}, "tensioner");
    speedPlot(part, list, "Tensioner arm angle (Fig. 11): amplitude", "angle [deg]", "angle",
              {line: "amplitude"}, "tensioner");
    speedPlot(part, list, "Tensioner pulley displacement amplitude (Fig. 11)", "[mm]",
              "displacement", {line: "amplitude"}, "tensioner");
    speedPlot(part, list, "Speed irregularity of every body", "(max - min) / mean [%]",
              "speed_irregularity", {line: null});
    speedPlot(part, list, "Clutches: engaged fraction (Fig. 13)", "engaged [%]", "engaged",
              {line: "fraction"}, "clutch");
    const clutches = (model.couplings || []).filter((c) => c.kind === "clutch");
    if (clutches.length)
      speedPlot(part, list, "Clutches: pulley and rotor mean speeds (Fig. 13)", "speed [rpm]",
                "speed", {line: "mean"}, null, clutches.flatMap((c) => [c.from, c.to]));
    speedPlot(part, list, "Slip: mean, min and max", "slip [%]", "slip",
              {line: "mean", band: ["max", "min"]}, "pulley");
    speedPlot(part, list, "Share of the time slipping", "[%]", "slipping", {line: "fraction"},
              "pulley");
  }
  if (!speedPlots)
    speedSection.append(el("p", {class: "note", text: "No analysis has two or more operating " +
      "points: nothing to plot over speed."}));

  // ---- time traces ---------------------------------------------------------
  const series = data.series || [];
  const seriesColumns = summary.series_columns || [];
  const decoded = series.map((s) => s.columns.map(decode));
  const seriesOf = (k) => series.findIndex((s) => s.point === k);
  // Each shown column's least and greatest sample (the tests compare them
  // with the series files: decimation keeps them).
  const extremes = table(["point", "column", "min", "max"], []);
  extremes.id = "trace-extremes";
  series.forEach((s, i) => {
    decoded[i].forEach((values, c) => {
      let lo = Infinity, hi = -Infinity;
      for (const v of values) { if (v < lo) lo = v; if (v > hi) hi = v; }
      extremes.tBodies[0].append(el("tr", {"data-point": s.point,
        "data-column": seriesColumns[c].name, "data-min": String(lo), "data-max": String(hi)},
        el("td", {text: pointLabel(points[s.point])}), el("td", {text: seriesColumns[c].name}),
        el("td", {text: fmt(lo, 6)}), el("td", {text: fmt(hi, 6)})));
    });
  });
  const traceSection = section("traces", "Time traces");
  if (!series.length) {
    traceSection.append(el("p", {class: "note", text: "No time series in the results (a run " +
      "with --no-series, or their files are missing)."}));
  } else {
    const pointSelect = el("select", {id: "trace-point"});
    series.forEach((s, i) => pointSelect.append(el("option", {value: i,
      text: pointLabel(points[s.point])})));
    // Picked by kind and quantity: the crank's angle is not on the arms' axis.
    const keyOf = (c) => (c.kind ? c.kind + " " : "") + c.quantity;
    const quantities = [];
    seriesColumns.slice(1).forEach((c) => {
      if (!quantities.includes(keyOf(c))) quantities.push(keyOf(c));
    });
    const quantitySelect = el("select", {id: "trace-quantity"});
    for (const q of quantities) quantitySelect.append(el("option", {value: q, text: q}));
    quantitySelect.value = quantities.includes("span force") ? "span force" : quantities[0];
    const picks = el("div", {class: "picks"});
    const box = el("div", {class: "trace"});
    const note = el("p", {class: "note"});
    traceSection.append(el("div", {class: "controls"}, el("label", {text: "operating point "}),
      pointSelect, el("label", {text: " quantity "}), quantitySelect), picks, box, note,
      el("p", {class: "note", text: "Drag across a plot to zoom in; double-click to zoom out."}),
      el("details", {}, el("summary", {text: "Least and greatest sample of every column"}),
        el("div", {class: "scroll"}, extremes)));
    let chosen = {};
    function columnsOfQuantity(q) {
      const list = [];
      seriesColumns.forEach((c, i) => { if (i > 0 && keyOf(c) === q) list.push(i); });
      return list;
    }
    function rebuildPicks() {
      picks.textContent = "";
      chosen = {};
      for (const i of columnsOfQuantity(quantitySelect.value)) {
        const box = el("input", {type: "checkbox", "data-column": seriesColumns[i].name});
        box.checked = true;
        chosen[i] = true;
        box.addEventListener("change", () => { chosen[i] = box.checked; drawTrace(); });
        picks.append(el("label", {}, box, " " + seriesColumns[i].element));
      }
    }
    function drawTrace() {
      box.textContent = "";
      const i = Number(pointSelect.value);
      const cols = Object.keys(chosen).filter((c) => chosen[c]).map(Number);
      const unit = cols.length ? seriesColumns[cols[0]].unit : "";
      plot(box, pointLabel(points[series[i].point]) + ": " + quantitySelect.value, "time [s]",
           quantitySelect.value + " [" + unit + "]", decoded[i][0],
           cols.map((c, k) => ({label: seriesColumns[c].element, colour: colour(k),
                                values: decoded[i][c]})), {height: 380});
      const s = series[i];
      note.textContent = s.decimated ? s.rows + " samples shown as " + s.shown + ": each run of " +
        "samples as its least and greatest value, so no peak is lost (docs/results.md)." :
        s.rows + " samples, all shown.";
    }
    pointSelect.addEventListener("change", drawTrace);
    quantitySelect.addEventListener("change", () => { rebuildPicks(); drawTrace(); });
    rebuildPicks();
    traceSection.drawTrace = drawTrace;
    if (series.length < (data.series_points || 0))
      traceSection.append(el("p", {class: "note", text: "Time traces of " + series.length +
        " of the " + data.series_points + " operating points with series (the report's size " +
        "limit); the others are in their files."}));
  }

  // ---- the design table ----------------------------------------------------
  const designSection = section("design", "Design");
  if (!design) {
    designSection.append(el("p", {class: "note", text: "No design.json in the results: " +
      "beltc run and beltc sim write it (a program run on its own does not; beltc design " +
      "prints it)."}));
  } else {
    const select = el("select", {id: "design-point"});
    design.operating_points.forEach((p, i) => select.append(el("option", {value: i,
      text: pointLabel(p)})));
    const out = el("div");
    designSection.append(el("p", {class: "note", text: "The static design at each operating " +
      "point (docs/design.md): belt " + (design.belt ? design.belt.name : "") + ", nominal " +
      "pitch length " + fmt(design.belt ? design.belt.nominal_pitch_length_mm : null, 6) +
      " mm."}), el("div", {class: "controls"}, select), out);
    const cell = (v) => el("td", {text: Array.isArray(v) ? "(" + v.map((x) => fmt(x, 5))
      .join(", ") + ")" : fmt(v, 5), "data-value": v == null ? "" : String(v)});
    const render = () => {
      const p = design.operating_points[Number(select.value)];
      out.textContent = "";
      out.append(el("p", {text: p.closes === false ? "The belt does not close here: " +
        (p.problems || []).join("; ") : "Belt speed " + fmt(p.belt_speed_m_per_s) + " m/s, m'v² " +
        fmt(p.centrifugal_tension_N) + " N, pitch length " + fmt(p.pitch_length_mm, 6) + " mm."}));
      const part = (title, list) => {
        if (!list || !list.length) return;
        const keys = Object.keys(list[0]);
        out.append(el("h3", {text: title}), el("div", {class: "scroll"},
          table(keys, list.map((r) => el("tr", {}, ...keys.map((k) => cell(r[k])))))));
      };
      part("Spans", p.spans);
      part("Pulleys", p.pulleys);
      part("Tensioners", p.tensioners);
    };
    select.addEventListener("change", render);
    render();
  }

  // ---- the Campbell diagram ------------------------------------------------
  const campbellSection = section("campbell", "Campbell");
  const modes = data.modes;
  if (!modes) {
    campbellSection.append(el("p", {class: "note", text: "No modes.json in the results: an " +
      "analysis with modes = true has beltc run and sim write it (docs/modes.md)."}));
  } else {
    for (const [name, unsorted] of Object.entries(groupBy(modes.operating_points, "analysis"))) {
      const list = unsorted.slice().sort((a, b) => a.speed_rpm - b.speed_rpm);
      // The modes at the operating points; the orders' lines over a fine
      // grid between them (straight on the log axis only piecewise).
      const at = list.map((p) => p.speed_rpm);
      const x = [];
      for (let i = 0; i < at.length; ++i) {
        x.push(at[i]);
        if (i + 1 < at.length)
          for (let k = 1; k < 20; ++k) x.push(at[i] + (at[i + 1] - at[i]) * k / 20);
      }
      const pointAt = (s) => list.find((p) => p.speed_rpm === s);
      const most = Math.max(0, ...list.map((p) => (p.arms_free ? p.arms_free.modes.length : 0)));
      const lines = [];
      for (let m = 0; m < most; ++m)
        lines.push({label: "mode " + (m + 1), colour: colour(m), points: true, values: x.map((s) => {
          const p = pointAt(s);
          return p && p.arms_free && p.arms_free.modes[m] ? p.arms_free.modes[m].frequency_Hz : null;
        })});
      for (const order of modes.excitation_orders || [])
        lines.push({label: "order " + order, colour: "#555555", width: 1, dash: [6, 4],
                    values: x.map((s) => order * s / 60)});
      plot(campbellSection, "Campbell diagram, analysis " + name +
        " (arms free): natural frequencies and engine orders", "crank speed [rpm]",
        "frequency [Hz] (log)", x, lines, {logY: true});
      const res = (modes.resonances || []).filter((r) => r.analysis === name);
      if (res.length)
        campbellSection.append(table(["set", "mode", "order", "speed [rpm]", "frequency [Hz]"],
          res.map((r) => el("tr", {}, el("td", {text: r.set}), el("td", {text: String(r.mode)}),
            el("td", {text: String(r.order)}), el("td", {text: fmt(r.speed_rpm, 5)}),
            el("td", {text: fmt(r.frequency_Hz, 5)})))));
    }
  }
  function groupBy(list, key) {
    const out = {};
    for (const x of list || []) (out[x[key]] = out[x[key]] || []).push(x);
    return out;
  }

  // ---- the animated drive --------------------------------------------------
  const animationSection = section("animation", "Animation");
  const controls = {};
  if (!series.length) {
    animationSection.append(el("p", {class: "note", text: "No time series to animate."}));
  } else {
    const pointSelect = el("select", {id: "animation-point"});
    series.forEach((s, i) => pointSelect.append(el("option", {value: i,
      text: pointLabel(points[s.point])})));
    const play = el("button", {id: "animation-play", text: "play"});
    const rate = el("select", {id: "animation-rate"});
    for (const r of [1, 0.1, 0.01, 0.001, 0.0001])
      rate.append(el("option", {value: r, text: r === 1 ? "real time" : r + " × real time"}));
    rate.value = "0.01";
    const slider = el("input", {id: "animation-time", type: "range", min: 0, max: 1,
                                value: 0, step: 1});  // a sample index
    const clock = el("span", {id: "animation-clock", class: "clock"});
    const readout = el("div", {class: "readout", id: "animation-readout"});
    const picture = svg("svg", {id: "animation-drawing", class: "drive"});
    const sampling = el("p", {class: "note", id: "animation-sampling"});
    animationSection.append(el("div", {class: "controls"}, pointSelect, play, rate, slider, clock),
      picture, readout, sampling, el("p", {class: "note", text: "Spans coloured by their force, blue " +
        "(none) to red (the greatest of the operating point); slack spans grey and dashed. " +
        "A mark on each pulley turns with it (its speed integrated over the samples)."}));
    const drawFrame = drawDrive(picture);
    const find = (name) => seriesColumns.findIndex((c) => c.name === name);
    let current = null;
    function prepare() {
      const i = Number(pointSelect.value);
      const cols = decoded[i];
      const t = cols[0];
      const n = t.length;
      const step = n > 1 ? (t[n - 1] - t[0]) / (n - 1) : 0;
      sampling.textContent = series[i].decimated ?
        "Drawn from the decimated series (" + series[i].shown + " of " + series[i].rows +
        " samples, each pair a run's least and greatest value): events shorter than " +
        fmt(2 * step * 1e3, 2) + " ms blur; the series file has every sample." :
        "Every sample, " + fmt(step * 1e3, 3) + " ms apart: the slider steps through them.";
      // Each pulley's turn: the crank's angle where there is one, else its
      // speed [rpm] integrated by trapezoids.
      const turns = pulleys.map((p) => {
        const angle = find(p.name + ".angle"), speed = find(p.name + ".speed");
        const out = new Float64Array(n);
        if (angle >= 0) {
          for (let k = 0; k < n; ++k) out[k] = sense(p) * cols[angle][k] * Math.PI / 180;
        } else if (speed >= 0) {
          for (let k = 1; k < n; ++k)
            out[k] = out[k - 1] + sense(p) * (cols[speed][k] + cols[speed][k - 1]) / 2 *
                     Math.PI / 30 * (t[k] - t[k - 1]);
        }
        return out;
      });
      const arms = tensioners.map((tt) => cols[find(tt.name + ".angle")] || null);
      const forces = spans.map((s) => cols[find(s.name + ".force")] || null);
      let top = 0;
      for (const f of forces) if (f) for (const v of f) top = Math.max(top, v);
      drawFrame.setForceScale(top);
      current = {t: t, turns: turns, arms: arms, forces: forces, time: t[0]};
      setTime(t[0]);
    }
    function indexAt(t, time) {
      let lo = 0, hi = t.length - 1;
      while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (t[mid] <= time) lo = mid; else hi = mid - 1; }
      return lo;
    }
    function setTime(time) {
      const c = current, t = c.t;
      c.time = Math.max(t[0], Math.min(t[t.length - 1], time));
      const k = indexAt(t, c.time);
      drawFrame({turns: c.turns.map((a) => a[k]),
                 arms: c.arms.map((a, i) => (a ? a[k] : tensioners[i].nominal_angle_deg)),
                 forces: c.forces.map((f) => (f ? f[k] : null))});
      slider.max = String(t.length - 1);
      slider.value = String(k);
      clock.textContent = "t = " + c.time.toFixed(5) + " s";
      picture.dataset.time = String(c.time);
      picture.dataset.sample = String(k);
      readout.textContent = spans.map((s, i) => s.name + " " +
        (c.forces[i] ? fmt(c.forces[i][k], 4) + " N" : "")).join(" · ");
    }
    let playing = false, last = null;
    function frame(now) {
      if (!playing) return;
      if (last !== null) {
        const t = current.t;
        let next = current.time + (now - last) / 1000 * Number(rate.value);
        if (next > t[t.length - 1]) next = t[0];
        setTime(next);
      }
      last = now;
      requestAnimationFrame(frame);
    }
    play.addEventListener("click", () => {
      playing = !playing;
      play.textContent = playing ? "pause" : "play";
      last = null;
      if (playing) requestAnimationFrame(frame);
    });
    slider.addEventListener("input", () => {
      const t = current.t;
      setTime(t[Math.min(t.length - 1, Number(slider.value))]);
    });
    pointSelect.addEventListener("change", prepare);
    prepare();
    controls.select = (k) => { pointSelect.value = String(k); prepare(); };
    controls.setTime = setTime;
    controls.setFraction = (f) => {
      const t = current.t;
      setTime(t[0] + f * (t[t.length - 1] - t[0]));
    };
  }

  // ---- which page: #tab=NAME, and for the animation &point=K (the K-th
  // series) and &t=SECONDS or &at=FRACTION of the recording ----
  function route() {
    const h = hashParameters();
    const tab = sections[h.tab] ? h.tab : "drive";
    show(tab);
    if (tab === "traces" && traceSection.drawTrace) traceSection.drawTrace();
    if (tab === "animation" && controls.setTime) {
      if (h.point !== undefined) controls.select(Number(h.point));
      if (Number.isFinite(Number(h.t)) && h.t !== "") controls.setTime(Number(h.t));
      if (Number.isFinite(Number(h.at)) && h.at !== "") controls.setFraction(Number(h.at));
    }
  }
  window.addEventListener("hashchange", route);
  route();
  // Milliseconds from the start of the page's loading until it is built.
  document.body.dataset.loadMs = String(Math.round(performance.now()));
  document.body.dataset.ready = "1";
})();
