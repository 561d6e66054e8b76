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

/// The first pass: at most 640 pixels wide (640x360 for the lecture scenes' 960x540), one
/// sample; then the scene's own size and samples.
const kFirstPassWidth = 640;

async function fetchPicture(extra, generation, pass) {
  const response = await fetch("/render.png?" + query(extra), { headers: { "X-Quatray-Client": client } });
  if (generation !== state.generation) return false;
  if (response.status === 503) return false;  // superseded by a newer request
  if (!response.ok) {
    showErrors(await response.text());
    $("picture").dispatchEvent(new CustomEvent("picture-error", { detail: { pass, status: response.status } }));
    return false;
  }
  const blob = await response.blob();
  if (generation !== state.generation) return false;
  const img = $("picture");
  const old = img.src;
  img.dataset.pass = pass;
  img.src = URL.createObjectURL(blob);
  // Decoded before it counts as shown: what the latency benchmark times, from the input
  // event to this "picture" event (bench/serve_browser_latency.py).
  try { await img.decode(); } catch (e) { /* replaced by a newer picture meanwhile */ }
  if (old.startsWith("blob:")) URL.revokeObjectURL(old);
  showErrors("");
  img.dispatchEvent(new CustomEvent("picture", { detail: { pass, url: response.url, at: performance.now() } }));
  return true;
}

async function refresh() {
  const generation = ++state.generation;
  updateCommand();
  const info = state.info;
  if (info && info.samples > 1) {
    const w = Math.min(kFirstPassWidth, info.width);
    const h = Math.max(1, Math.round(info.height * w / info.width));
    await fetchPicture({ width: w, height: h, samples: 1 }, generation, "first");
  }
  // After the first pass, not beside it: on two cores the two would share them, and the
  // server answers from the scene the first pass loaded.
  if (generation === state.generation) refreshNodes(generation);
  if (generation === state.generation && !state.playing) await fetchPicture({}, generation, "full");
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

/// Copies of a node listed in the panel: /api/nodes lists this many of each node's copies
/// (and the one selected), not the thousands a scatter makes (/explain.json has them all).
const kCopiesListed = 8;

async function refreshNodes(generation) {
  const extra = { copies: kCopiesListed };
  if (state.selected) extra.show = state.selected;
  const response = await fetch("/api/nodes?" + query(extra));
  if (generation !== state.generation || !response.ok) return;
  state.explain = await response.json();
  showNodes();
}

/// A row saying how many copies of `node` the panel leaves out, if any.
function moreCopiesRow(node, listed) {
  if (!node || node.copies <= listed) return null;
  const tr = document.createElement("tr");
  tr.className = "more";
  const td = cell("… " + (node.copies - listed) + " more copies of " + node.name +
    " (" + node.copies + " in all): click one in the picture to see it");
  td.colSpan = 8;
  tr.append(td);
  return tr;
}

/// Every node, as explain --json gives it: a world row and a local row, each rotation as
/// q, axis and angle, Euler angles in the order chosen, and matrix; of a node's copies,
/// those /api/nodes listed, then how many more there are.
function showNodes() {
  const explain = state.explain;
  if (!explain) return;
  for (const span of document.querySelectorAll("#nodes .order")) span.textContent = $("order").value;
  const body = $("nodes").querySelector("tbody");
  body.replaceChildren();
  let owner = null, listed = 0;  // the node whose copies follow, and how many came
  const endCopies = () => {
    const more = moreCopiesRow(owner, listed);
    if (more) body.append(more);
    owner = null;
  };
  explain.nodes.forEach((node, index) => {
    if (owner && node.name.startsWith(owner.name + "[")) listed++;
    else endCopies();
    if (node.copies !== undefined) {
      owner = node;
      listed = 0;
    }
    for (const frame of ["world", "local"]) {
      const r = node[frame];
      const tr = document.createElement("tr");
      tr.dataset.index = index;
      tr.dataset.name = node.name;
      tr.dataset.frame = frame;
      tr.classList.toggle("selected", node.name === state.selected);
      const matrix = cell("");
      const pre = document.createElement("pre");
      pre.textContent = matrixText(r.matrix);
      matrix.append(pre);
      const cells = [cell(frame), cell(fixed(r.q)), cell(fixed(r.axis)), cell(fixed(r.angle)),
        cell(eulerText(r.matrix)), matrix];
      if (frame === "world") {
        const name = cell(node.name), position = cell(fixed(node.world.position));
        name.rowSpan = position.rowSpan = 2;
        tr.append(name, ...cells, position);
      } else {
        tr.classList.add("local");
        tr.append(...cells);
      }
      tr.addEventListener("click", () => select(node.name));
      body.append(tr);
    }
  });
  endCopies();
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
  // A copy the panel does not list yet: ask for it.
  if (hit.hit && !(state.explain && state.explain.nodes.some((n) => n.name === hit.node)))
    refreshNodes(state.generation);
}

/// A word as a POSIX shell reads it: as it is when plain, else in single quotes (a vector
/// value's brackets would otherwise be a glob).
function shellWord(word) {
  return /^[A-Za-z0-9_.,\/=+:@%-]+$/.test(word) ? word : "'" + word.replace(/'/g, "'\\''") + "'";
}

function updateCommand() {
  const scene = state.info ? state.info.scene : "SCENE";
  const words = ["quatray", "render", scene, "--time", state.t.toFixed(6)];
  for (const [name, value] of Object.entries(state.sets)) words.push("--set", name + "=" + value);
  if (state.lang) words.push("--lang", state.lang);
  $("command").textContent = words.map(shellWord).join(" ");
}

/// Puts the command on the clipboard; where the browser refuses (no permission), selects
/// it so that Ctrl-C copies it.
async function copyCommand() {
  const text = $("command").textContent;
  try {
    await navigator.clipboard.writeText(text);
    $("copy").textContent = "copied";
  } catch (e) {
    const range = document.createRange();
    range.selectNodeContents($("command"));
    getSelection().removeAllRanges();
    getSelection().addRange(range);
    $("copy").textContent = "selected: press Ctrl-C";
  }
  setTimeout(() => { $("copy").textContent = "copy command"; }, 2000);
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

/// The language switch: the scene's own choice, then every language its labels have.
function showLanguages(languages) {
  const select = $("lang");
  const options = [new Option("scene's", "")].concat(languages.map((code) => new Option(code, code)));
  select.replaceChildren(...options);
  select.value = languages.includes(state.lang) ? state.lang : "";
  state.lang = select.value;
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
  showLanguages(state.info.languages || []);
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
    state.lang = $("lang").value;
    refresh();
  });
  $("play").addEventListener("click", () => {
    state.playing = !state.playing;
    $("play").textContent = state.playing ? "⏸" : "▶";
    if (state.playing) play(); else refresh();
  });
  $("copy").addEventListener("click", copyCommand);
  const events = new EventSource("/events");
  events.addEventListener("open", () => { if (!$("errors").textContent) $("status").textContent = "live"; });
  events.addEventListener("changed", async () => { await loadInfo(); refresh(); });
  events.addEventListener("error", (e) => { if (e.data) showErrors(e.data); });
  loadInfo().then(refresh);
}

start();
