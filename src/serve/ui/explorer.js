// The explorer page: asks /render.png and /explain.json for the moment and parameters
// chosen, a small quick picture first and then the full one; redraws on /events.
"use strict";

const state = { t: 0, sets: {}, lang: "", info: null, playing: false, generation: 0,
  selected: null, explain: null };
const $ = (id) => document.getElementById(id);

function query(extra) {
  const q = new URLSearchParams();
  q.set("t", state.t.toFixed(6));
  for (const [name, value] of Object.entries(state.sets)) q.set("set." + name, value);
  if (state.lang) q.set("lang", state.lang);
  for (const [k, v] of Object.entries(extra || {})) q.set(k, v);
  return q.toString();
}

function showErrors(text) {
  $("errors").hidden = !text;
  $("errors").textContent = text || "";
  $("status").textContent = text ? "the scene does not load" : "live";
  $("status").classList.toggle("bad", !!text);
}

/// This tab's name for the server: its renders take turns with other tabs' (a new one of
/// ours stops our older one), so many open tabs all get pictures.
const client = "tab-" + Math.random().toString(36).slice(2, 12);

async function fetchPicture(extra, generation) {
  const response = await fetch("/render.png?" + query(extra), { headers: { "X-Quatray-Client": client } });
  if (generation !== state.generation) return false;
  if (response.status === 503) return false;  // superseded by a newer request
  if (!response.ok) {
    showErrors(await response.text());
    return false;
  }
  const blob = await response.blob();
  if (generation !== state.generation) return false;
  const img = $("picture");
  const old = img.src;
  img.src = URL.createObjectURL(blob);
  if (old.startsWith("blob:")) URL.revokeObjectURL(old);
  showErrors("");
  return true;
}

async function refresh() {
  const generation = ++state.generation;
  updateCommand();
  refreshNodes(generation);
  const info = state.info;
  // First a quick look (a quarter of the size, 1 sample), then the scene's full picture.
  if (info) {
    const w = Math.max(1, Math.round(info.width / 4)), h = Math.max(1, Math.round(info.height / 4));
    await fetchPicture({ width: w, height: h, samples: 1 }, generation);
  }
  if (generation === state.generation && !state.playing) await fetchPicture({}, generation);
}

function cell(text) {
  const td = document.createElement("td");
  td.textContent = text;
  return td;
}

/// Angles (degrees) about X, Y and Z that turned in `order` about the fixed axes give the
/// rotation matrix (rows): the inverse quatray's euler(NODE, ORDER) uses (math/rotation.cpp).
function euler(matrix, order) {
  const i = order.charCodeAt(0) - 88, j = order.charCodeAt(1) - 88, k = order.charCodeAt(2) - 88;
  const s = (j - i + 3) % 3 === 1 ? 1 : -1;
  const r = (row, column) => matrix[row][column];
  const cosJ = Math.hypot(r(k, j), r(k, k));
  const angles = [0, 0, 0];
  angles[j] = Math.atan2(-s * r(k, i), cosJ);
  if (cosJ > 1e-9) {
    angles[i] = Math.atan2(s * r(k, j), r(k, k));
    angles[k] = Math.atan2(s * r(j, i), r(i, i));
  } else {
    angles[i] = Math.atan2(-s * r(j, k), r(j, j));
  }
  return angles.map((a) => a * 180 / Math.PI);
}

const fixed = (v) => Array.isArray(v) ? "[" + v.map((x) => x.toFixed(4)).join(", ") + "]" : v.toFixed(3);

const matrixText = (m) => m.map((row) => "[" + row.map((x) => x.toFixed(4)).join(", ") + "]").join("\n");
const eulerText = (m) => "[" + euler(m, $("order").value).map((a) => a.toFixed(2)).join(", ") + "]";

async function refreshNodes(generation) {
  const response = await fetch("/explain.json?" + query());
  if (generation !== state.generation || !response.ok) return;
  state.explain = await response.json();
  showNodes();
}

function showNodes() {
  const explain = state.explain;
  if (!explain) return;
  const body = $("nodes").querySelector("tbody");
  body.replaceChildren();
  explain.nodes.forEach((node, index) => {
    const tr = document.createElement("tr");
    tr.dataset.index = index;
    tr.dataset.name = node.name;
    tr.classList.toggle("selected", node.name === state.selected);
    tr.append(cell(node.name), cell(fixed(node.world.q)), cell(fixed(node.world.axis)),
      cell(fixed(node.world.angle)), cell(eulerText(node.world.matrix)),
      cell(fixed(node.local.q)), cell(fixed(node.world.position)));
    tr.addEventListener("click", () => select(node.name));
    body.append(tr);
  });
  showSelected();
  $("labels").replaceChildren(...explain.labels.map((l) => {
    const p = document.createElement("p");
    p.textContent = "label " + l.index + ": " + l.text;
    return p;
  }));
}

/// The selected node's local and world rotation in every form, the matrix included.
function showSelected() {
  const node = state.explain && state.explain.nodes.find((n) => n.name === state.selected);
  $("selected").hidden = !node;
  $("select-hint").hidden = !!node;
  if (!node) return;
  $("selected-name").textContent = node.name;
  for (const frame of ["local", "world"]) {
    const r = node[frame];
    $(frame + "-q").textContent = fixed(r.q);
    $(frame + "-axis-angle").textContent = fixed(r.axis) + " by " + r.angle.toFixed(3) + "°";
    $(frame + "-euler").textContent = eulerText(r.matrix) + " (" + $("order").value + ")";
    $(frame + "-matrix").textContent = matrixText(r.matrix);
  }
  $("world-position").textContent = fixed(node.world.position);
}

function select(name) {
  state.selected = name;
  for (const tr of $("nodes").querySelectorAll("tbody tr"))
    tr.classList.toggle("selected", tr.dataset.name === name);
  const row = name && $("nodes").querySelector("tbody tr.selected");
  if (row) row.scrollIntoView({ block: "nearest" });
  showSelected();
}

/// The node under the cursor: the server follows the camera ray through that point.
async function pickAt(event) {
  const img = $("picture");
  if (!state.info || !img.clientWidth) return;
  const x = event.offsetX / img.clientWidth * state.info.width;
  const y = event.offsetY / img.clientHeight * state.info.height;
  const response = await fetch("/api/pick?" + query({ x: x.toFixed(2), y: y.toFixed(2) }));
  if (!response.ok) return;
  const hit = await response.json();
  select(hit.hit ? hit.node : null);
}

function updateCommand() {
  const scene = state.info ? state.info.scene : "SCENE";
  let command = "quatray render " + scene + " --time " + state.t.toFixed(6);
  for (const [name, value] of Object.entries(state.sets)) command += " --set " + name + "=" + value;
  if (state.lang) command += " --lang " + state.lang;
  $("command").textContent = command;
}

function paramControl(p) {
  const row = document.createElement("div");
  row.className = "param";
  const label = document.createElement("label");
  label.textContent = p.label;
  const out = document.createElement("output");
  let input;
  if (p.kind === "number" && p.min !== null && p.max !== null) {
    input = document.createElement("input");
    input.type = "range";
    input.min = p.min;
    input.max = p.max;
    input.step = p.step !== null ? p.step : "any";
    // A value chosen here stays chosen when the scene is reloaded after an edit.
    input.value = p.name in state.sets ? state.sets[p.name] : p.value;
    out.textContent = input.value;
  } else {
    input = document.createElement("input");
    input.type = "text";
    input.value = p.name in state.sets ? state.sets[p.name]
      : Array.isArray(p.value) ? "[" + p.value.join(", ") + "]" : String(p.value);
  }
  input.addEventListener("input", () => {
    const value = input.type === "text" ? input.value.replace(/\s+/g, "") : input.value;
    out.textContent = input.type === "range" ? input.value : "";
    state.sets[p.name] = value;
    refresh();
  });
  row.append(label, input, out);
  return row;
}

async function loadInfo() {
  const response = await fetch("/api/params");
  if (!response.ok) {
    showErrors(await response.text());
    return;
  }
  state.info = await response.json();
  const box = $("params");
  if (state.info.params.length) box.replaceChildren(...state.info.params.map(paramControl));
  const time = $("time");
  time.max = state.info.duration > 0 ? state.info.duration : 0;
  time.step = 1 / state.info.fps;
}

function setTime(t) {
  state.t = t;
  $("time").value = t;
  $("time-value").textContent = "t = " + t.toFixed(3) + " s";
  refresh();
}

function play() {
  if (!state.playing || !state.info) return;
  const duration = state.info.duration;
  let t = state.t + 1 / state.info.fps;
  if (t > duration) t = 0;
  setTime(t);
  setTimeout(play, 1000 / state.info.fps);
}

function start() {
  $("time").addEventListener("input", () => setTime(Number($("time").value)));
  $("order").addEventListener("change", showNodes);
  $("picture").addEventListener("click", pickAt);
  $("lang").addEventListener("change", () => {
    state.lang = $("lang").value.trim();
    refresh();
  });
  $("play").addEventListener("click", () => {
    state.playing = !state.playing;
    $("play").textContent = state.playing ? "⏸" : "▶";
    if (state.playing) play(); else refresh();
  });
  $("copy").addEventListener("click", () => navigator.clipboard && navigator.clipboard.writeText($("command").textContent));
  const events = new EventSource("/events");
  events.addEventListener("open", () => { if (!$("errors").textContent) $("status").textContent = "live"; });
  events.addEventListener("changed", async () => { await loadInfo(); refresh(); });
  events.addEventListener("error", (e) => { if (e.data) showErrors(e.data); });
  loadInfo().then(refresh);
}

start();
