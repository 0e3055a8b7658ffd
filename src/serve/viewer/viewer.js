// maip viewer: draws a served map from GET /v1/maps/{id}/geometry and plays a scene at 5 Hz,
// sending the last T_h frames to POST /v1/predict at every frame and drawing each vehicle's K
// sampled futures, their spread and, where the scene has it, the recorded future.
//
// Scenes come from the server's examples (GET /v1/examples/{id}: frames as clients send them),
// from an episode file of `maip dataset` / `maip simulate` (.frames.ndjson.gz or .ndjson: one
// recorded frame per line) or from a /v1/predict request body (.json). Everything is kept in
// the wire's JSON mapping (lowerCamelCase; zero values may be absent).
//
// For tests and scripts, `window.maip` exposes the state and `drawn`: what the last drawing
// put on the canvas (the vehicles of the frame, how many futures were stroked for each, and
// where each id label went, in CSS pixels).

const $ = (id) => document.getElementById(id);
const DT = 0.2;
const SEED = 1; // the same scene and K give the same futures: stepping back shows the same picture

const state = {
  model: null, // GetModelInfoResponse
  maps: [], // MapInfo[]
  examples: [], // ExampleInfo[]
  mapId: null,
  geometry: null, // MapGeometry
  scene: null, // { name, mapId, frames: wire Frame[] }
  index: 0, // the current frame
  playing: false,
  predictions: new Map(), // frame index -> { response, roundTripMs }
  inFlight: null, // frame index being predicted
  selected: null, // vehicle id
  view: { scale: 6, cx: 0, cy: 0 }, // px per m, and the world point at the canvas centre
  played: 0, // frames predicted and drawn since play was last pressed
};
const drawn = { frame: -1, vehicles: [], futures: {}, outside: [], labels: [], history: [] };
window.maip = { state, drawn };

// ---------------------------------------------------------------- the server's API

function headers(extra = {}) {
  const key = $("key").value.trim();
  return key ? { ...extra, authorization: `Bearer ${key}` } : extra;
}

class ApiError extends Error {}

async function api(path, init = {}) {
  let res;
  try {
    res = await fetch(path, { ...init, headers: headers(init.headers) });
  } catch (e) {
    throw new ApiError(`${path}: the server did not answer (${e.message})`);
  }
  const text = await res.text();
  let body = null;
  try {
    body = text ? JSON.parse(text) : null;
  } catch {
    /* an answer that is not JSON: reported below with its status */
  }
  if (!res.ok) {
    let msg = `${path}: HTTP ${res.status}`;
    if (body && body.code) msg += ` ${body.code}`;
    if (body && body.message) msg += `: ${body.message}`;
    if (res.status === 429) {
      // The body's hint in ms; Retry-After is it rounded up to whole seconds.
      const ms = body && body.retryAfterMs;
      const seconds = res.headers.get("retry-after");
      let after = null;
      if (ms) after = ms < 1000 ? `${ms} ms` : `${(ms / 1000).toFixed(1)} s`;
      else if (seconds) after = `${seconds} s`;
      msg += after ? ` (the server is overloaded; retry after ${after})` : " (the server is overloaded)";
    }
    if (res.status === 401) msg += " (enter the server's API key above)";
    throw new ApiError(msg);
  }
  if (body === null) throw new ApiError(`${path}: the answer is not JSON`);
  return body;
}

function showError(msg) {
  const el = $("error");
  el.textContent = msg;
  el.hidden = !msg;
}

function report(e) {
  console.error(e);
  showError(e instanceof Error ? e.message : String(e));
}

// ---------------------------------------------------------------- scenes

const num = (v) => (v === undefined || v === null ? 0 : Number(v));

// A frame of `maip dataset`'s episode files (crate::scene::Frame) as clients send it.
function episodeFrameToWire(f) {
  if (typeof f !== "object" || f === null || typeof f.time !== "number" || !Array.isArray(f.vehicles)) {
    throw new Error("not a recorded frame (it needs time and vehicles)");
  }
  return {
    timestamp: f.time,
    vehicles: f.vehicles.map((v) => ({
      id: v.id, x: v.x, y: v.y, yaw: v.yaw, speed: v.speed, acceleration: v.accel ?? 0,
      length: v.length, width: v.width,
    })),
    pedestrians: (f.pedestrians || []).map((p) => ({ id: p.id, x: p.x, y: p.y })),
    signals: Object.entries(f.signals || {}).map(([id, c]) => ({
      id, colour: `SIGNAL_COLOUR_${String(c).toUpperCase()}`,
    })),
  };
}

// Reads a file the user opened: a /v1/predict body (JSON with frames) or an episode (NDJSON,
// gzip or not). Throws with what is wrong.
async function readSceneFile(file) {
  let text;
  if (file.name.endsWith(".gz")) {
    try {
      const stream = file.stream().pipeThrough(new DecompressionStream("gzip"));
      text = await new Response(stream).text();
    } catch (e) {
      throw new Error(`${file.name}: not gzip (${e.message})`);
    }
  } else {
    text = await file.text();
  }
  const trimmed = text.trim();
  if (!trimmed) throw new Error(`${file.name}: the file is empty`);
  if (file.name.endsWith(".meta.json")) {
    throw new Error(`${file.name}: this is an episode's metadata; open its .frames.ndjson.gz`);
  }
  // One JSON document: a scene as /v1/predict takes it.
  let doc;
  try {
    doc = JSON.parse(trimmed);
  } catch {
    doc = undefined;
  }
  if (doc !== undefined) {
    if (typeof doc !== "object" || doc === null || Array.isArray(doc) || !Array.isArray(doc.frames)) {
      throw new Error(`${file.name}: a scene file is a /v1/predict request: an object with mapId and frames`);
    }
    if (doc.frames.length === 0) throw new Error(`${file.name}: the scene has no frames`);
    doc.frames.forEach((f, i) => {
      if (typeof f !== "object" || f === null || Array.isArray(f)) throw new Error(`${file.name}: frames[${i}] is not a frame`);
    });
    return { name: file.name, mapId: doc.mapId ?? doc.map_id ?? null, frames: doc.frames };
  }
  // Otherwise one recorded frame per line.
  const frames = [];
  trimmed.split("\n").forEach((line, i) => {
    if (!line.trim()) return;
    let f;
    try {
      f = JSON.parse(line);
    } catch (e) {
      throw new Error(`${file.name}, line ${i + 1}: not JSON (${e.message})`);
    }
    try {
      frames.push(episodeFrameToWire(f));
    } catch (e) {
      throw new Error(`${file.name}, line ${i + 1}: ${e.message}`);
    }
  });
  return { name: file.name, mapId: null, frames };
}

function setScene(scene) {
  state.scene = scene;
  state.predictions.clear();
  state.selected = null;
  state.index = Math.min(historyFrames() - 1, scene.frames.length - 1);
  $("scrub").max = String(scene.frames.length - 1);
  drawn.history = [];
  renderVehiclePanel();
  return goTo(state.index);
}

function historyFrames() {
  return state.model ? state.model.historyFrames : 10;
}

function horizonFrames() {
  return state.model ? state.model.horizonFrames : 15;
}

// ---------------------------------------------------------------- maps

async function selectMap(id) {
  if (!id) return;
  const g = await api(`/v1/maps/${encodeURIComponent(id)}/geometry`);
  state.mapId = id;
  state.geometry = g;
  $("map").value = id;
  document.body.dataset.map = id;
  fit();
  draw();
}

// The raster square: what the model sees of the map.
function square() {
  const m = (state.geometry && state.geometry.map) || {};
  const size = num(m.resolutionM) * num(m.cells);
  return { x0: num(m.originX), y0: num(m.originY), size };
}

function fit() {
  const c = $("canvas");
  const { x0, y0, size } = square();
  if (!size) return;
  const w = c.clientWidth || 800;
  const h = c.clientHeight || 600;
  state.view = { scale: Math.min(w, h) / (size * 1.04), cx: x0 + size / 2, cy: y0 + size / 2 };
}

// ---------------------------------------------------------------- prediction

function requestFor(index) {
  const frames = state.scene.frames;
  const from = Math.max(0, index - historyFrames() + 1);
  return {
    mapId: state.mapId,
    frames: frames.slice(from, index + 1),
    options: { samples: samples(), seed: String(SEED) },
  };
}

function samples() {
  const max = state.model ? state.model.maxSamples : 100;
  const k = Math.round(Number($("samples").value));
  return Math.max(1, Math.min(max || 100, Number.isFinite(k) ? k : 6));
}

async function predict(index) {
  if (state.predictions.has(index)) return state.predictions.get(index);
  state.inFlight = index;
  const started = performance.now();
  try {
    const response = await api("/v1/predict", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(requestFor(index)),
    });
    const entry = { response, roundTripMs: performance.now() - started };
    state.predictions.set(index, entry);
    return entry;
  } finally {
    state.inFlight = null;
  }
}

async function goTo(index) {
  if (!state.scene) return;
  const last = state.scene.frames.length - 1;
  state.index = Math.max(0, Math.min(last, index));
  $("scrub").value = String(state.index);
  draw();
  if (!state.mapId) return;
  const wanted = state.index;
  const entry = await predict(wanted);
  if (state.index === wanted) {
    showError("");
    draw();
    renderVehiclePanel();
  }
  return entry;
}

// Plays at 5 Hz × speed; a frame waits for its prediction, so a slow server slows the play
// rather than skipping predictions.
async function play() {
  state.playing = true;
  state.played = 0;
  $("play").textContent = "❚❚";
  while (state.playing && state.scene) {
    const started = performance.now();
    if (state.index >= state.scene.frames.length - 1) break;
    try {
      await goTo(state.index + 1);
      state.played += 1;
    } catch (e) {
      report(e);
      break;
    }
    const interval = (DT * 1000) / Number($("speed").value);
    const wait = interval - (performance.now() - started);
    if (wait > 0) await new Promise((r) => setTimeout(r, wait));
  }
  pause();
}

function pause() {
  state.playing = false;
  $("play").textContent = "▶";
}

// ---------------------------------------------------------------- drawing

const COLOUR = {
  SIGNAL_COLOUR_RED: "#e5484d",
  SIGNAL_COLOUR_YELLOW: "#ffb224",
  SIGNAL_COLOUR_GREEN: "#30c060",
  SIGNAL_COLOUR_OFF: "#5f666d",
};

function vehicleHue(id) {
  let h = 0;
  for (const ch of id) h = (h * 31 + ch.codePointAt(0)) >>> 0;
  return h % 360;
}

// The canvas draws in metres from `at`, the world point at its centre, not in the map's own
// frame: Chromium's canvas (Skia) holds paths and its matrix in single precision, which at a
// UTM northing (5.8 million metres) resolves half a metre, and a transform that subtracts such
// numbers loses more. World → drawn coordinates in double precision here, per frame.
let at = { x: 0, y: 0 };
const lx = (x) => num(x) - at.x;
const ly = (y) => num(y) - at.y;

function draw() {
  const c = $("canvas");
  const dpr = window.devicePixelRatio || 1;
  const w = c.clientWidth;
  const h = c.clientHeight;
  if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
    c.width = Math.round(w * dpr);
    c.height = Math.round(h * dpr);
  }
  const ctx = c.getContext("2d");
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = "#6d8a62";
  ctx.fillRect(0, 0, c.width, c.height);
  const v = state.view;
  // Metres from the view's centre (x east, y north) to canvas pixels: y flips.
  at = { x: v.cx, y: v.cy };
  ctx.setTransform(dpr * v.scale, 0, 0, -dpr * v.scale, (dpr * w) / 2, (dpr * h) / 2);
  const px = 1 / v.scale; // one screen pixel in metres
  if (state.geometry) drawMap(ctx, px);
  const frame = state.scene && state.scene.frames[state.index];
  const entry = state.predictions.get(state.index);
  const record = { frame: state.index, vehicles: [], futures: {}, outside: [], labels: [] };
  if (frame) {
    drawSignals(ctx, frame);
    if (entry) drawPredictions(ctx, entry.response, frame, px, record);
    drawActors(ctx, frame, record);
    record.vehicles = (frame.vehicles || []).map((x) => x.id);
    record.outside = entry ? entry.response.vehiclesOutsideMap || [] : [];
  }
  Object.assign(drawn, record);
  if (entry && frame && (drawn.history.length === 0 || drawn.history[drawn.history.length - 1].frame !== record.frame)) {
    drawn.history.push({ frame: record.frame, vehicles: record.vehicles, futures: record.futures, outside: record.outside });
  }
  document.body.dataset.frame = String(state.index);
  document.body.dataset.drawnFutures = String(Object.keys(record.futures).length);
  renderStatus(frame, entry);
}

function path(ctx, pts, close = false) {
  ctx.beginPath();
  pts.forEach((p, i) => (i ? ctx.lineTo(lx(p.x), ly(p.y)) : ctx.moveTo(lx(p.x), ly(p.y))));
  if (close) ctx.closePath();
}

function strip(ctx, s, colour) {
  if (!s || !s.centre || s.centre.length < 2) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = num(s.width);
  ctx.lineCap = "butt";
  ctx.lineJoin = "round";
  path(ctx, s.centre);
  ctx.stroke();
}

function drawMap(ctx, px) {
  const g = state.geometry;
  const { x0, y0, size } = square();
  ctx.fillStyle = "#7a9670"; // the raster square, a shade lighter
  ctx.fillRect(lx(x0), ly(y0), size, size);
  for (const s of g.sidewalks || []) strip(ctx, s, "#c4c4bd");
  ctx.fillStyle = "#c4c4bd";
  for (const w of g.walkingAreas || []) {
    path(ctx, w.points || [], true);
    ctx.fill();
  }
  ctx.fillStyle = "#45474b";
  for (const j of [g.junction, ...(g.otherJunctions || [])]) {
    if (!j || !j.points) continue;
    path(ctx, j.points, true);
    ctx.fill();
  }
  for (const l of g.lanes || []) if (l.role !== "LANE_ROLE_INTERNAL") strip(ctx, l.strip, "#45474b");
  // Lane centres, faint, by role; lane edges as thin light lines.
  for (const l of g.lanes || []) {
    const colour = { LANE_ROLE_INCOMING: "#d9b430", LANE_ROLE_INTERNAL: "#8a8f96", LANE_ROLE_OUTGOING: "#6f7a88" }[l.role] || "#6f7a88";
    ctx.save();
    ctx.globalAlpha = l.role === "LANE_ROLE_INTERNAL" ? 0.45 : 0.7;
    ctx.setLineDash(l.role === "LANE_ROLE_INTERNAL" ? [1.5, 1.5] : []);
    ctx.strokeStyle = colour;
    ctx.lineWidth = Math.max(0.15, 1.2 * px);
    path(ctx, (l.strip && l.strip.centre) || []);
    ctx.stroke();
    ctx.restore();
  }
  // Crosswalks as zebras: wide dashes across the walking direction.
  for (const cw of g.crosswalks || []) {
    const s = cw.strip;
    if (!s || !s.centre) continue;
    ctx.save();
    ctx.globalAlpha = 0.85;
    ctx.setLineDash([0.5, 0.5]);
    strip(ctx, s, "#ececec");
    ctx.restore();
  }
  ctx.strokeStyle = "#f5f5f5";
  ctx.lineWidth = 0.4;
  for (const l of g.lanes || []) {
    if (l.stopLine && l.stopLine.length === 2) {
      path(ctx, l.stopLine);
      ctx.stroke();
    }
  }
  // The raster square's edge.
  ctx.strokeStyle = "rgba(255,255,255,0.35)";
  ctx.lineWidth = 1.5 * px;
  ctx.setLineDash([6 * px, 4 * px]);
  ctx.strokeRect(lx(x0), ly(y0), size, size);
  ctx.setLineDash([]);
}

function drawSignals(ctx, frame) {
  const g = state.geometry;
  if (!g) return;
  const colours = {};
  for (const s of frame.signals || []) colours[s.id] = s.colour;
  for (const h of g.signalHeads || []) {
    const p = h.position || {};
    ctx.beginPath();
    ctx.arc(lx(p.x), ly(p.y), 0.8, 0, 2 * Math.PI);
    ctx.fillStyle = COLOUR[colours[h.group]] || COLOUR.SIGNAL_COLOUR_OFF;
    ctx.fill();
    ctx.lineWidth = 0.15;
    ctx.strokeStyle = "#111";
    ctx.stroke();
  }
}

// The recorded positions of vehicle `id` after the current frame, while it stays in the scene.
function recordedFuture(id) {
  const frames = state.scene.frames;
  const out = [];
  for (let i = state.index + 1; i < frames.length && out.length < horizonFrames(); i++) {
    const v = (frames[i].vehicles || []).find((x) => x.id === id);
    if (!v) break;
    out.push({ x: num(v.x), y: num(v.y) });
  }
  return out;
}

function drawPredictions(ctx, response, frame, px, record) {
  const here = {};
  for (const v of frame.vehicles || []) here[v.id] = v;
  for (const vp of response.vehicles || []) {
    const now = here[vp.vehicleId];
    if (!now) continue;
    const hue = vehicleHue(vp.vehicleId);
    const selected = vp.vehicleId === state.selected;
    const samplesK = vp.samples || [];
    const start = { x: num(now.x), y: num(now.y) };
    if ($("spread").checked) {
      // Per step: the mean of the K positions and their spread (rms distance to the mean).
      const steps = samplesK.length ? samplesK[0].points.length : 0;
      ctx.fillStyle = `hsla(${hue}, 85%, 60%, ${selected ? 0.28 : 0.16})`;
      for (let j = 0; j < steps; j++) {
        const pts = samplesK.map((s) => s.points[j]).filter(Boolean);
        const mx = pts.reduce((a, p) => a + num(p.x), 0) / pts.length;
        const my = pts.reduce((a, p) => a + num(p.y), 0) / pts.length;
        const r = Math.sqrt(pts.reduce((a, p) => a + (num(p.x) - mx) ** 2 + (num(p.y) - my) ** 2, 0) / pts.length);
        ctx.beginPath();
        ctx.arc(lx(mx), ly(my), Math.max(r, 0.15), 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    let stroked = 0;
    ctx.lineWidth = (selected ? 2.5 : 1.6) * px;
    ctx.strokeStyle = selected ? "#ff9f1c" : `hsla(${hue}, 85%, 62%, 0.9)`;
    for (const s of samplesK) {
      if (!s.points || !s.points.length) continue;
      path(ctx, [start, ...s.points]);
      ctx.stroke();
      stroked += 1;
    }
    record.futures[vp.vehicleId] = stroked;
    if ($("truth").checked) {
      const truth = recordedFuture(vp.vehicleId);
      if (truth.length) {
        ctx.save();
        ctx.setLineDash([5 * px, 4 * px]);
        ctx.lineWidth = 2 * px;
        ctx.strokeStyle = "#ffffff";
        path(ctx, [start, ...truth]);
        ctx.stroke();
        ctx.restore();
      }
    }
  }
}

function drawActors(ctx, frame, record) {
  for (const p of frame.pedestrians || []) {
    ctx.beginPath();
    ctx.arc(lx(p.x), ly(p.y), 0.45, 0, 2 * Math.PI);
    ctx.fillStyle = "#ffd60a";
    ctx.fill();
    ctx.lineWidth = 0.1;
    ctx.strokeStyle = "#222";
    ctx.stroke();
  }
  for (const v of frame.vehicles || []) {
    const length = v.length ?? 5.0;
    const width = v.width ?? 1.8;
    ctx.save();
    ctx.translate(lx(v.x), ly(v.y));
    ctx.rotate(num(v.yaw));
    ctx.fillStyle = v.id === state.selected ? "#ff9f1c" : "#f2f2f2";
    ctx.strokeStyle = "#151515";
    ctx.lineWidth = 0.2;
    ctx.fillRect(-length / 2, -width / 2, length, width);
    ctx.strokeRect(-length / 2, -width / 2, length, width);
    // The front: a dark bar, so headings read at a glance.
    ctx.fillStyle = "#333";
    ctx.fillRect(length / 2 - 0.6, -width / 2, 0.6, width);
    ctx.restore();
  }
  if (state.view.scale >= 3) drawLabels(ctx, frame, record);
}

// Vehicle ids, placed in screen space (CSS pixels) so that none covers another id or a
// vehicle: each tries eight spots around its box — the selected vehicle first — and is left
// out where all are taken (zooming in makes room). `record.labels` keeps what was placed.
function drawLabels(ctx, frame, record) {
  const vehicles = frame.vehicles || [];
  const dpr = window.devicePixelRatio || 1;
  const m = ctx.getTransform(); // metres from `at` → device pixels
  const screen = (x, y) => [(m.a * x + m.c * y + m.e) / dpr, (m.b * x + m.d * y + m.f) / dpr];
  const scale = state.view.scale;
  const taken = []; // [x0, y0, x1, y1]
  const free = (r) => taken.every((t) => r[2] <= t[0] || r[0] >= t[2] || r[3] <= t[1] || r[1] >= t[3]);
  const centre = new Map();
  for (const v of vehicles) {
    const [cx, cy] = screen(lx(v.x), ly(v.y));
    const half = 0.5 * Math.hypot(v.length ?? 5.0, v.width ?? 1.8) * scale;
    centre.set(v.id, [cx, cy, half]);
    // The box's own bounds, a little inside its circle: a label may touch a corner's circle,
    // never the body.
    const c = Math.cos(num(v.yaw));
    const s = Math.sin(num(v.yaw));
    const hx = 0.5 * (Math.abs(c) * (v.length ?? 5.0) + Math.abs(s) * (v.width ?? 1.8)) * scale;
    const hy = 0.5 * (Math.abs(s) * (v.length ?? 5.0) + Math.abs(c) * (v.width ?? 1.8)) * scale;
    taken.push([cx - hx, cy - hy, cx + hx, cy + hy]);
  }
  ctx.save();
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.font = "12px system-ui, sans-serif";
  ctx.textBaseline = "middle";
  ctx.lineWidth = 3;
  ctx.lineJoin = "round";
  const order = [...vehicles].sort((a, b) => (b.id === state.selected) - (a.id === state.selected));
  for (const v of order) {
    const [cx, cy, r] = centre.get(v.id);
    const w = ctx.measureText(v.id).width + 4;
    const h = 14;
    const d = r * 0.75;
    const spots = [
      [cx + d, cy - d - h],
      [cx + d, cy + d],
      [cx - d - w, cy - d - h],
      [cx - d - w, cy + d],
      [cx - w / 2, cy - r - h],
      [cx - w / 2, cy + r],
      [cx + r, cy - h / 2],
      [cx - r - w, cy - h / 2],
    ];
    const spot = spots.map(([x, y]) => [x, y, x + w, y + h]).find(free);
    if (!spot) continue;
    taken.push(spot);
    record.labels.push({ id: v.id, rect: spot });
    ctx.fillStyle = v.id === state.selected ? "#ff9f1c" : "#ffffff";
    ctx.strokeStyle = "rgba(0,0,0,0.7)";
    ctx.strokeText(v.id, spot[0] + 2, spot[1] + h / 2);
    ctx.fillText(v.id, spot[0] + 2, spot[1] + h / 2);
  }
  ctx.restore();
}

// ---------------------------------------------------------------- panels

function fmt(x, digits = 2) {
  return Number.isFinite(x) ? x.toFixed(digits) : "–";
}

function renderStatus(frame, entry) {
  const frames = state.scene ? state.scene.frames.length : 0;
  $("frame").textContent = state.scene ? `${state.index + 1} / ${frames}` : "–";
  $("time").textContent = frame ? `${fmt(num(frame.timestamp), 1)} s` : "–";
  const outside = entry ? (entry.response.vehiclesOutsideMap || []).length : 0;
  $("vehicles").textContent = frame ? `${(frame.vehicles || []).length}${outside ? ` (${outside} outside the map)` : ""}` : "–";
  $("latency").textContent = entry ? `${fmt(entry.roundTripMs, 1)} ms` : state.inFlight !== null ? "…" : "–";
  const t = entry && entry.response.timings;
  $("server").textContent = t
    ? `${fmt(num(t.totalMs), 1)} ms (features ${fmt(num(t.featuresMs), 1)}, queue ${fmt(num(t.queueMs), 1)}, forward ${fmt(num(t.inferenceMs), 1)}; batch ${num(t.batchVehicles)})`
    : "–";
}

function renderVehiclePanel() {
  const panel = $("vehicle");
  const id = state.selected;
  const entry = state.predictions.get(state.index);
  const frame = state.scene && state.scene.frames[state.index];
  if (!id || !frame) {
    panel.innerHTML = '<p class="hint">Click a vehicle for its prediction. Drag to pan, wheel to zoom, double-click to fit.</p>';
    return;
  }
  const v = (frame.vehicles || []).find((x) => x.id === id);
  const vp = entry && (entry.response.vehicles || []).find((x) => x.vehicleId === id);
  panel.replaceChildren();
  const h = document.createElement("h3");
  h.textContent = id;
  panel.append(h);
  const facts = document.createElement("div");
  const outside = entry && (entry.response.vehiclesOutsideMap || []).includes(id);
  const lines = [
    ["now", v ? `${fmt(num(v.speed))} m/s, yaw ${fmt((num(v.yaw) * 180) / Math.PI, 1)}°` : "not in this frame"],
    ["history", vp ? `${num(vp.historyFrames)} of ${historyFrames()} frames` : outside ? "outside the map: not predicted" : "–"],
  ];
  if (entry) {
    const t = entry.response.timings || {};
    lines.push(["round trip", `${fmt(entry.roundTripMs, 1)} ms`]);
    lines.push(["server", `${fmt(num(t.totalMs), 2)} ms total, ${fmt(num(t.featuresMs), 2)} features, ${fmt(num(t.queueMs), 2)} queue, ${fmt(num(t.inferenceMs), 2)} forward`]);
  }
  for (const [k, val] of lines) {
    const d = document.createElement("div");
    const ks = document.createElement("span");
    ks.className = "k";
    ks.textContent = k;
    d.append(ks, " ", val);
    facts.append(d);
  }
  panel.append(facts);
  if (vp && vp.stats) {
    const table = document.createElement("table");
    table.innerHTML = "<thead><tr><th>t s</th><th>speed m/s</th><th>± σ</th><th>yaw °</th><th>± σ</th></tr></thead>";
    const body = document.createElement("tbody");
    for (const s of vp.stats) {
      const tr = document.createElement("tr");
      for (const x of [fmt(num(s.t), 1), fmt(num(s.speedMean)), fmt(num(s.speedStd)), fmt((num(s.yawMean) * 180) / Math.PI, 1), fmt((num(s.yawStd) * 180) / Math.PI, 1)]) {
        const td = document.createElement("td");
        td.textContent = x;
        tr.append(td);
      }
      body.append(tr);
    }
    table.append(body);
    panel.append(table);
  }
}

// ---------------------------------------------------------------- interaction

function toWorld(e) {
  const c = $("canvas");
  const r = c.getBoundingClientRect();
  const v = state.view;
  return { x: v.cx + (e.clientX - r.left - r.width / 2) / v.scale, y: v.cy - (e.clientY - r.top - r.height / 2) / v.scale };
}

function hit(p) {
  const frame = state.scene && state.scene.frames[state.index];
  if (!frame) return null;
  for (const v of frame.vehicles || []) {
    const dx = p.x - num(v.x);
    const dy = p.y - num(v.y);
    const c = Math.cos(-num(v.yaw));
    const s = Math.sin(-num(v.yaw));
    const lx = c * dx - s * dy;
    const ly = s * dx + c * dy;
    if (Math.abs(lx) <= (v.length ?? 5) / 2 + 0.5 && Math.abs(ly) <= (v.width ?? 1.8) / 2 + 0.5) return v.id;
  }
  return null;
}

function wire() {
  const c = $("canvas");
  let drag = null;
  c.addEventListener("pointerdown", (e) => {
    drag = { x: e.clientX, y: e.clientY, cx: state.view.cx, cy: state.view.cy, moved: false };
    c.setPointerCapture(e.pointerId);
  });
  c.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 3) {
      drag.moved = true;
      c.classList.add("dragging");
    }
    state.view.cx = drag.cx - dx / state.view.scale;
    state.view.cy = drag.cy + dy / state.view.scale;
    draw();
  });
  c.addEventListener("pointerup", (e) => {
    c.classList.remove("dragging");
    if (drag && !drag.moved) {
      state.selected = hit(toWorld(e));
      draw();
      renderVehiclePanel();
    }
    drag = null;
  });
  c.addEventListener("wheel", (e) => {
    e.preventDefault();
    const before = toWorld(e);
    state.view.scale = Math.max(0.5, Math.min(80, state.view.scale * Math.exp(-e.deltaY * 0.0015)));
    const after = toWorld(e);
    state.view.cx += before.x - after.x;
    state.view.cy += before.y - after.y;
    draw();
  }, { passive: false });
  c.addEventListener("dblclick", () => {
    fit();
    draw();
  });
  new ResizeObserver(() => draw()).observe(c);

  $("map").addEventListener("change", (e) => selectMap(e.target.value).then(() => state.scene && goTo(state.index)).catch(report));
  $("example").addEventListener("change", (e) => loadExample(e.target.value).catch(report));
  $("file").addEventListener("change", async (e) => {
    const file = e.target.files && e.target.files[0];
    e.target.value = "";
    if (!file) return;
    pause();
    try {
      const scene = await readSceneFile(file);
      if (scene.mapId && scene.mapId !== state.mapId) await selectMap(scene.mapId);
      $("example").value = "";
      await setScene(scene);
    } catch (err) {
      report(err);
    }
  });
  $("play").addEventListener("click", () => (state.playing ? pause() : play()));
  $("step").addEventListener("click", () => {
    pause();
    goTo(state.index + 1).catch(report);
  });
  $("back").addEventListener("click", () => {
    pause();
    goTo(state.index - 1).catch(report);
  });
  $("scrub").addEventListener("input", (e) => {
    pause();
    goTo(Number(e.target.value)).catch(report);
  });
  $("samples").addEventListener("change", () => {
    state.predictions.clear();
    goTo(state.index).catch(report);
  });
  for (const id of ["truth", "spread"]) $(id).addEventListener("change", () => draw());
  $("key").addEventListener("change", () => {
    sessionStorage.setItem("maip-key", $("key").value);
    init().catch(report);
  });
  document.addEventListener("keydown", (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.key === " ") {
      e.preventDefault();
      state.playing ? pause() : play();
    } else if (e.key === "ArrowRight") {
      pause();
      goTo(state.index + 1).catch(report);
    } else if (e.key === "ArrowLeft") {
      pause();
      goTo(state.index - 1).catch(report);
    }
  });
}

async function loadExample(id) {
  if (!id) return;
  pause();
  const ex = await api(`/v1/examples/${encodeURIComponent(id)}`);
  const info = ex.info || {};
  if (info.mapId !== state.mapId) await selectMap(info.mapId);
  $("example").value = id;
  await setScene({ name: id, mapId: info.mapId, frames: ex.frames || [] });
}

function option(select, value, text) {
  const o = document.createElement("option");
  o.value = value;
  o.textContent = text;
  select.append(o);
}

async function init() {
  showError("");
  const [model, maps, examples] = await Promise.all([api("/v1/model"), api("/v1/maps"), api("/v1/examples")]);
  state.model = model;
  state.maps = maps.maps || [];
  state.examples = examples.examples || [];
  $("samples").max = String(model.maxSamples || 100);
  const mapSelect = $("map");
  mapSelect.replaceChildren();
  for (const m of state.maps) option(mapSelect, m.id, m.trained ? m.id : `${m.id} (not trained on)`);
  const exSelect = $("example");
  exSelect.replaceChildren();
  option(exSelect, "", "—");
  for (const e of state.examples) option(exSelect, e.id, `${e.id} (${fmt(num(e.durationS), 0)} s${e.trainedMap ? "" : ", held-out map"})`);
  const wanted = new URLSearchParams(location.search);
  const example = wanted.get("example");
  if (example) {
    await loadExample(example);
  } else {
    await selectMap(wanted.get("map") || (state.maps[0] && state.maps[0].id));
  }
  document.body.dataset.ready = "true";
}

$("key").value = sessionStorage.getItem("maip-key") || "";
wire();
window.maip.ready = init().catch((e) => {
  report(e);
  document.body.dataset.ready = "error";
});
