// qvm explorer: the controls (built from /api/options), one run per change (/api/run), and the
// views that a law's slider does not change fetched once per key (/api/bound, /api/front).
"use strict";

const $ = (id) => document.getElementById(id);
const STEPS = 1000; // positions of every slider
let OPT = null;
const state = { params: {}, c_min: null, c_max: null, vehicle: {}, body: {}, speed: null, length: null };
let inflight = false, pending = false, t0 = null;
let shownBound = null, shownFront = null, fStar = null, last = null, frontData = null;

// A slider value is rounded to 4 significant digits, so that the command it gives is short and
// exact: the value shown is the value run.
const sig = (v) => Number(Number(v).toPrecision(4));
const fmt = (v) => (v === null || v === undefined ? "n/a" : String(sig(v)));

function slider(parent, spec, onValue) {
  const div = document.createElement("div");
  div.className = "slider";
  const label = document.createElement("label");
  label.htmlFor = spec.id;
  label.textContent = spec.label + (spec.unit && spec.unit !== "-" ? ` (${spec.unit})` : "");
  const shown = document.createElement("span");
  shown.className = "value";
  shown.id = spec.id + "-value";
  const input = document.createElement("input");
  Object.assign(input, { type: "range", min: 0, max: STEPS, step: 1, id: spec.id });
  const log = spec.log_reference !== null && spec.log_reference !== undefined && spec.upper > 0;
  const start = log ? Math.max(spec.lower, spec.log_reference) : spec.lower;
  const first = log && spec.lower < start ? 1 : 0; // position 0 is the lower bound itself
  const clamp = (v) => Math.min(spec.upper, Math.max(spec.lower, v));
  let home = null; // the default's position gives the default itself, exactly
  const toValue = (pos) => {
    if (pos === home) return spec.value;
    if (!log) return clamp(sig(spec.lower + ((spec.upper - spec.lower) * pos) / STEPS));
    if (first && pos === 0) return spec.lower;
    const u = (pos - first) / (STEPS - first);
    return clamp(sig(Math.exp(Math.log(start) + u * (Math.log(spec.upper) - Math.log(start)))));
  };
  const toPos = (v) => {
    if (!log) return Math.round(((v - spec.lower) / (spec.upper - spec.lower)) * STEPS);
    if (v < start) return 0;
    return Math.round(first + ((Math.log(v) - Math.log(start)) / (Math.log(spec.upper) - Math.log(start))) * (STEPS - first));
  };
  home = toPos(spec.value);
  input.value = home;
  shown.textContent = String(spec.value);
  input.addEventListener("input", () => {
    const v = toValue(Number(input.value));
    shown.textContent = String(v);
    onValue(v);
  });
  const note = document.createElement("span");
  note.className = "reads";
  label.append(note, shown);
  // Back to the default (its position, its exact value), as when the run stops reading it.
  input.addEventListener("reset", () => { input.value = home; shown.textContent = String(spec.value); });
  div.append(label, input);
  parent.appendChild(div);
}

function option(select, value, text) {
  const o = document.createElement("option");
  o.value = value;
  o.textContent = text || value;
  select.appendChild(o);
}

const law = () => OPT.laws.find((l) => l.name === $("law").value);
const hasLaw = () => ["active", "semi-active"].includes($("system").value);
const hasRange = () => hasLaw() && $("system").value === "semi-active" && law().variable_damper;

function buildLaws() {
  const system = $("system").value;
  const select = $("law");
  const keep = select.value;
  select.innerHTML = "";
  for (const l of OPT.laws.filter((l) => l.systems.includes(system))) option(select, l.name);
  $("law-row").hidden = !hasLaw();
  if (hasLaw()) {
    const names = Array.from(select.options).map((o) => o.value);
    select.value = names.includes(keep) ? keep : names.includes(OPT.default_law) ? OPT.default_law : names[0];
  }
  buildLawParams();
}

function buildLawParams() {
  state.params = {};
  state.c_min = state.c_max = null;
  const box = $("law-params");
  box.innerHTML = "";
  $("law-summary").textContent = hasLaw() ? law().summary : "";
  if (hasLaw()) {
    for (const p of law().parameters) {
      slider(box, { ...p, id: "param-" + p.name, label: p.name, value: p.default }, (v) => {
        state.params[p.name] = v;
        changed();
      });
    }
  }
  const range = $("damper-range");
  range.innerHTML = "";
  if (hasRange()) {
    const r = OPT.damper_range;
    for (const end of ["c_min", "c_max"]) {
      slider(range, { id: end.replace("_", "-"), label: end, unit: r.unit, lower: r.lower, upper: r.upper, value: r[end] },
        (v) => { state[end] = v; changed(); });
    }
  }
}

function buildRoad() {
  const r = OPT.roads;
  for (const c of r.classes) option($("road-class"), c);
  $("road-class").value = r.default_class;
  $("road-seed").value = r.seed.default;
  const box = $("road-sliders");
  slider(box, { id: "road-speed", label: "speed", ...r.speed, value: r.speed.default }, (v) => { state.speed = v; changed(); });
  slider(box, { id: "road-length", label: "length", ...r.length, value: r.length.default }, (v) => { state.length = v; changed(); });
  const showIso = () => { $("iso").hidden = $("road-kind").value !== "iso8608"; };
  showIso();
  $("road-kind").addEventListener("change", () => { showIso(); changed(); });
  $("road-class").addEventListener("change", changed);
  $("road-seed").addEventListener("input", changed);
}

function buildVehicle() {
  const box = $("vehicle");
  box.innerHTML = "";
  state.vehicle = {};
  state.body = {};
  for (const p of OPT.body[$("model").value]) { // the body's keys, of a model with a body
    slider(box, { ...p, id: "body-" + p.name, label: p.name, value: p.default }, (v) => {
      state.body[p.name] = v;
      changed();
    });
  }
  for (const p of OPT.vehicle[$("model").value]) {
    slider(box, { ...p, id: "vehicle-" + p.name, label: p.name, value: p.default }, (v) => {
      state.vehicle[p.name] = v;
      changed();
    });
  }
  markVehicle();
}

// The keys the design's run reads, and its passive reference's: a slider that neither reads
// is disabled and back at its default, one only the reference reads says so.
function markVehicle() {
  const byModel = OPT.reads[$("model").value];
  const design = byModel[$("system").value][hasLaw() ? $("law").value : ""];
  const passive = byModel.passive[""];
  for (const p of OPT.vehicle[$("model").value]) {
    const input = $("vehicle-" + p.name);
    if (!input) continue;
    const row = input.parentElement;
    const read = design.includes(p.name), reference = passive.includes(p.name);
    input.disabled = !read && !reference;
    row.classList.toggle("unread", input.disabled);
    row.title = read ? "" : reference ? "read by the passive reference only: this system does not use it"
      : "neither this system nor the passive reference reads it";
    if (input.disabled && p.name in state.vehicle) {
      delete state.vehicle[p.name];
      input.dispatchEvent(new Event("reset"));
    }
    row.querySelector(".reads").textContent = read ? "" : reference ? " (passive only)" : " (not read)";
  }
}

// The seed as typed: an integer, or what was typed for the server to refuse by name.
const seedOf = (text) => (/^\s*\d+\s*$/.test(text) ? Number(text) : text.trim() === "" ? null : text);

function settings() {
  const s = { model: $("model").value, system: $("system").value };
  if (hasLaw()) {
    s.law = $("law").value;
    s.params = { ...state.params };
    if (hasRange()) {
      if (state.c_min !== null) s.c_min = state.c_min;
      if (state.c_max !== null) s.c_max = state.c_max;
    }
  }
  if ($("road-kind").value === "iso8608") {
    const r = OPT.roads;
    s.road = { kind: "iso8608", class: $("road-class").value, speed: state.speed ?? r.speed.default,
      length: state.length ?? r.length.default, seed: seedOf($("road-seed").value) };
  } else {
    s.road = { kind: "double-bump" };
  }
  if (Object.keys(state.vehicle).length) s.vehicle = { ...state.vehicle };
  if (Object.keys(state.body).length) s.body = { ...state.body };
  return s;
}

const COLORS = { design: "#1f77b4", passive: "#888" };
const LEGEND = { orientation: "h", x: 0, xanchor: "left", y: -0.06, yanchor: "top", font: { size: 10 } };

let drawnPanels = "";

// The time responses: one figure, a row per panel sharing the time axis (one redraw per move).
function drawPanels(out) {
  const n = out.panels.length;
  const traces = [];
  const layout = { margin: { l: 60, r: 10, t: 30, b: 80 }, legend: LEGEND, uirevision: "keep", annotations: [],
    xaxis: { title: { text: "t (s)" }, anchor: "y" + n } };
  const named = new Set(); // each name once in the legend
  out.panels.forEach((panel, i) => {
    const axis = i === 0 ? "" : String(i + 1);
    const lo = 1 - (i + 1) / n, hi = 1 - i / n;
    layout["yaxis" + axis] = { domain: [lo + 0.06, hi - 0.02], title: { text: panel.unit } };
    layout.annotations.push({ text: panel.title, showarrow: false, xref: "paper", yref: "paper", x: 0, y: hi,
      xanchor: "left", yanchor: "bottom", font: { size: 13 } });
    panel.traces.forEach((tr, j) => {
      traces.push({ x: tr.x, y: tr.y, name: tr.name, type: "scatter", mode: "lines", yaxis: "y" + axis,
        legendgroup: tr.name, showlegend: !named.has(tr.name) && Boolean(named.add(tr.name)),
        line: { width: tr.role === "design" ? 1.6 : 1.1,
          color: tr.role === "design" ? (j % 2 ? "#d62728" : COLORS.design) : COLORS.passive,
          dash: tr.role === "passive" ? (j % 2 ? "dot" : "dash") : "solid" } });
    });
  });
  const shape = JSON.stringify(traces.map((t) => t.name + t.yaxis));
  if (shape === drawnPanels) { // a slider's move: the same traces, new data
    return Plotly.restyle("responses", { x: traces.map((t) => t.x), y: traces.map((t) => t.y) });
  }
  drawnPanels = shape;
  return Plotly.react("responses", traces, layout, { displaylogo: false, responsive: true });
}

// The front's sweep changes once per key; a slider's move only moves the design's star.
let drawnFront = undefined, drawnStar = false;

function drawFront() {
  if (drawnFront === frontData && drawnStar && last && last.point) {
    return Plotly.restyle("pareto", { x: [[last.point.a_w]], y: [[last.point.road_holding]] }, [-1]);
  }
  drawnFront = frontData;
  const traces = [];
  const layout = { title: { text: "Pareto front of the law", font: { size: 13 }, x: 0.02, xanchor: "left" }, margin: { l: 55, r: 10, t: 30, b: 90 },
    xaxis: { title: { text: "a_w (m/s²)" } }, yaxis: { title: { text: "tire-load ratio" } },
    legend: LEGEND, uirevision: "keep", annotations: [] };
  if (frontData && frontData.points && frontData.points.a_w) {
    const failed = frontData.failed ? `, ${frontData.failed} failed` : "";
    traces.push({ x: frontData.points.a_w, y: frontData.points.road_holding, name: `sweep: ${frontData.ran} runs${failed}`,
      type: "scatter", mode: "markers", marker: { size: 4, color: "#bbb" }, hoverinfo: "skip" });
    const label = (p) => Object.entries(p).map(([k, v]) => `${k} = ${String(sig(v))}`).join("<br>");
    traces.push({ x: frontData.front.a_w, y: frontData.front.road_holding, name: "front", type: "scatter",
      mode: "lines+markers", line: { color: "#2ca02c" }, marker: { size: 6 },
      text: frontData.front.params.map(label), hovertemplate: "%{text}<br>a_w %{x:.4g}, ratio %{y:.4g}<extra></extra>" });
  } else {
    const note = frontData ? frontData.note : "computing the front…";
    layout.annotations.push({ text: note, showarrow: false, xref: "paper", yref: "paper", x: 0.5, y: 0.5 });
  }
  drawnStar = Boolean(last && last.point);
  if (drawnStar) {
    traces.push({ x: [last.point.a_w], y: [last.point.road_holding], name: "this design", type: "scatter",
      mode: "markers", marker: { size: 13, symbol: "star", color: "#d62728" } });
  }
  return Plotly.react("pareto", traces, layout, { displaylogo: false, responsive: true });
}

function showGap() {
  if (!last) return;
  if (fStar === null) { $("gap").textContent = "…"; $("f-star").textContent = "…"; return; }
  if (typeof fStar === "string") { $("gap").textContent = "n/a"; $("f-star").textContent = fStar; return; }
  if (!last.success) { $("gap").textContent = "n/a"; $("f-star").textContent = fmt(fStar); return; }
  const gap = (last.f_passive - last.f) / (last.f_passive - fStar);
  $("gap").textContent = `${(100 * gap).toPrecision(3)} %`;
  $("f-star").textContent = fmt(fStar);
}

async function post(path, body) {
  const resp = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const out = await resp.json();
  if (!resp.ok) throw new Error(out.error || resp.statusText);
  return out;
}

async function fetchBound(body, key) {
  try {
    const b = await post("/api/bound", body);
    if (key !== shownBound) return;
    fStar = b.f_star === null ? b.note : b.f_star;
  } catch (e) {
    if (key === shownBound) fStar = String(e.message);
  }
  showGap();
}

async function fetchFront(body, key) {
  try {
    const f = await post("/api/front", body);
    if (key !== shownFront) return;
    frontData = f;
  } catch (e) {
    if (key === shownFront) frontData = { note: String(e.message) };
  }
  await drawFront();
  document.body.dataset.fronts = Number(document.body.dataset.fronts || 0) + 1;
}

const REST_MS = 300;
const later = (f) => setTimeout(f, REST_MS);

async function render(out, body) {
  last = out;
  const t = performance.now();
  await drawPanels(out);
  document.body.dataset.lastPanelsMs = (performance.now() - t).toFixed(2);
  $("f").textContent = out.f_text;
  $("f-passive").textContent = out.f_passive_text;
  $("a-w").textContent = out.a_w_text;
  $("a-w-passive").textContent = fmt(out.a_w_passive);
  $("command").textContent = out.command;
  $("python").textContent = out.python;
  $("compute-ms").textContent = `${out.compute_ms.toFixed(1)} ms`;
  $("error").textContent = out.success ? "" : `the run failed, so its numbers are n/a: ${out.message}`;
  $("views").classList.remove("stale");
  // The bound and the front take seconds: asked for once the settings rest, so that a vehicle
  // slider's sweep through its range does not start one per step.
  if (out.bound_key !== shownBound) {
    shownBound = out.bound_key;
    fStar = null;
    later(() => out.bound_key === shownBound && fetchBound(body, out.bound_key));
  }
  showGap();
  if (out.front_key !== shownFront) {
    shownFront = out.front_key;
    frontData = null;
    later(() => out.front_key === shownFront && fetchFront(body, out.front_key));
  }
  const t2 = performance.now();
  await drawFront();
  document.body.dataset.lastFrontMs = (performance.now() - t2).toFixed(2);
}

// One request at a time; moves made meanwhile are served by one more request with the latest
// settings. The update time runs from the first move a request serves to its figures drawn.
function changed() {
  if (t0 === null) t0 = performance.now();
  if (inflight) { pending = true; return; }
  send();
}

async function send() {
  inflight = true;
  do {
    const started = t0;
    t0 = null;
    pending = false;
    const body = settings();
    try {
      const out = await post("/api/run", body);
      const fetched = performance.now();
      await render(out, body);
      const ms = performance.now() - started;
      document.body.dataset.lastFetchMs = (fetched - started).toFixed(2);
      $("update-ms").textContent = `${ms.toFixed(0)} ms`;
      document.body.dataset.lastUpdateMs = ms.toFixed(2);
      document.body.dataset.updates = Number(document.body.dataset.updates) + 1;
    } catch (e) {
      // The settings shown are refused: the figures and numbers are the last accepted ones'.
      $("error").textContent = `${e.message} (the views show the last settings that ran)`;
      $("views").classList.add("stale");
      for (const id of ["f", "a-w", "gap"]) $(id).textContent = "n/a";
      document.body.dataset.errors = Number(document.body.dataset.errors || 0) + 1;
    }
  } while (pending);
  inflight = false;
}

function copier(button, pre) {
  $(button).addEventListener("click", async () => {
    const text = $(pre).textContent;
    try {
      await navigator.clipboard.writeText(text);
      $(button).textContent = "Copied";
    } catch (e) {
      window.getSelection().selectAllChildren($(pre)); // no clipboard: the text is selected to copy
      $(button).textContent = "Selected: press Ctrl-C";
    }
    setTimeout(() => { $(button).textContent = button === "copy-command" ? "Copy as command" : "Copy as Python"; }, 1500);
  });
}

async function init() {
  OPT = await (await fetch("/api/options")).json();
  for (const m of OPT.models) option($("model"), m);
  for (const s of OPT.systems) option($("system"), s);
  $("system").value = OPT.default_system;
  buildLaws();
  buildRoad();
  buildVehicle();
  $("model").addEventListener("change", () => { buildVehicle(); changed(); });
  $("system").addEventListener("change", () => { buildLaws(); markVehicle(); changed(); });
  $("law").addEventListener("change", () => { buildLawParams(); markVehicle(); changed(); });
  copier("copy-command", "command");
  copier("copy-python", "python");
  changed();
}

init();
