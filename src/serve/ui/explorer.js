// The explorer page: asks /render.png and /explain.json for the moment and parameters
// chosen, a small quick picture first and then the full one; redraws on /events.
"use strict";

const state = { t: 0, sets: {}, lang: "", info: null, playing: false, generation: 0 };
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

async function fetchPicture(extra, generation) {
  const response = await fetch("/render.png?" + query(extra));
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

async function refreshNodes(generation) {
  const response = await fetch("/explain.json?" + query());
  if (generation !== state.generation || !response.ok) return;
  const explain = await response.json();
  const body = $("nodes").querySelector("tbody");
  body.replaceChildren();
  for (const node of explain.nodes) {
    const tr = document.createElement("tr");
    tr.append(cell(node.name), cell(fixed(node.world.q)), cell(fixed(node.world.axis)),
      cell(fixed(node.world.angle)),
      cell("[" + euler(node.world.matrix, $("order").value).map((a) => a.toFixed(2)).join(", ") + "]"),
      cell(fixed(node.local.q)), cell(fixed(node.world.position)));
    body.append(tr);
  }
  $("labels").replaceChildren(...explain.labels.map((l) => {
    const p = document.createElement("p");
    p.textContent = "label " + l.index + ": " + l.text;
    return p;
  }));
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
    input.value = p.value;
    out.textContent = p.value;
  } else {
    input = document.createElement("input");
    input.type = "text";
    input.value = Array.isArray(p.value) ? "[" + p.value.join(", ") + "]" : String(p.value);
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
  $("order").addEventListener("change", () => refreshNodes(state.generation));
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
