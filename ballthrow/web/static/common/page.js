// What every game page does the same way: JSON requests that throw the server's error, an error
// banner (kept in window.ballthrow.errors for the tests), the WebGL renderer and its resizing,
// the high-score table, the links to the server's other pages, the difficulty choices.
import { THREE } from "/static/common/field3d.js";
import { isMuted, setMuted } from "/static/common/audio.js";

export const $ = (id) => document.getElementById(id);

export async function request(method, url, body, raw = false) { // raw: the Response (a download)
  const res = await fetch(url, { method, headers: body !== undefined ? { "Content-Type": "application/json" } : {}, body: body !== undefined ? JSON.stringify(body) : undefined });
  if (!res.ok) { // the API's {"error", "field"}, or the status where a body is not JSON
    let data = {};
    try { data = await res.json(); } catch { data = { error: res.statusText }; }
    const err = new Error(data.error || res.statusText);
    err.field = data.field; err.status = res.status;
    throw err;
  }
  return raw ? res : res.json();
}

export function errorBanner(api, ms) { // -> showError(msg): the #error banner for ms milliseconds
  return (msg) => {
    const el = $("error"); el.textContent = msg; el.classList.remove("hidden");
    api.errors.push(msg);
    setTimeout(() => el.classList.add("hidden"), ms);
  };
}

// The renderer's quality: ?quality=high or ?quality=low forces it; otherwise (auto) a software
// renderer (SwiftShader, llvmpipe) starts low, and any screen whose frames come slower than
// SLOW_MS (median of the first FPS_FRAMES) steps down on its own: half the resolution, no
// shadows. Each step is said on screen (#quality-note); ?fps=slow makes the frame-rate check
// fail, for tests. window.ballthrow.quality says what was decided and why.
const SLOW_MS = 1000 / 15, FPS_FRAMES = 12;

export function softwareRenderer() { // the WebGL renderer's name when it is a software one, else ""
  try {
    const gl = document.createElement("canvas").getContext("webgl2") || document.createElement("canvas").getContext("webgl");
    if (!gl) return "";
    const ext = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    return /swiftshader|llvmpipe|softpipe|software|basic render/i.test(name) ? name : "";
  } catch { return ""; }
}

export function chooseQuality(params, api) { // -> {low, reason}; also api.quality
  const asked = params.get("quality") || "auto", soft = asked === "auto" ? softwareRenderer() : "";
  const q = api.quality = { asked, low: asked === "low" || !!soft, reason: asked === "low" ? "asked (?quality=low)" : soft ? `software graphics (${soft.split("(")[0].trim()})` : "", stepped: false, fps: null };
  if (q.low && soft) qualityNote(`Software graphics detected: low quality (no shadows, 1x resolution). ?quality=high forces full quality.`);
  return q;
}

export function frameRateGuard(renderer, params, api, onStep = () => {}) { // -> tick(now), called every frame
  const forced = params.get("fps") === "slow", times = [];
  let last = null;
  return (now) => {
    const q = api.quality;
    if (!q || q.stepped || q.asked === "high" && !forced) return;
    if (last !== null) times.push(now - last);
    last = now;
    if (times.length < FPS_FRAMES) return;
    const median = times.slice().sort((a, b) => a - b)[times.length >> 1];
    q.fps = 1000 / median;
    if (median > SLOW_MS || forced) {
      q.stepped = true; q.low = true;
      renderer.setPixelRatio(Math.max(0.5, renderer.getPixelRatio() / 2));
      renderer.shadowMap.enabled = false;
      onStep();
      qualityNote(`Slow frame rate (${q.fps.toFixed(1)} frames/s${forced ? ", forced by ?fps=slow" : ""}): lower resolution, no shadows.`);
    } else q.stepped = "checked";
  };
}

function qualityNote(text) {
  const el = $("quality-note");
  if (!el) return;
  el.textContent = text; el.classList.remove("hidden");
}

export function gameRenderer(canvas, low) { // shadows and antialiasing unless low (software GL)
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: !low, preserveDrawingBuffer: true });
  renderer.setPixelRatio(low ? 1 : Math.min(window.devicePixelRatio, 2));
  renderer.shadowMap.enabled = !low;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.toneMappingExposure = 1.05;
  return renderer;
}

export function fillWindow(renderer, camera) { // -> resize(): keep the canvas the window's size
  const resize = () => {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  window.addEventListener("resize", resize);
  return resize;
}

// the top ten into the table #table: cells(row) gives a row's cells, the row whose id is
// highlight is marked, and a lone row says `empty` when there are none
export function fillScores(table, rows, highlight, empty, cells, cellClass = () => "") {
  const body = $(table).querySelector("tbody");
  body.innerHTML = "";
  if (!rows.length) {
    const tr = document.createElement("tr"), td = document.createElement("td");
    td.colSpan = body.closest("table").querySelectorAll("th").length || 1; td.textContent = empty;
    tr.appendChild(td); body.appendChild(tr);
  }
  for (const r of rows) {
    const tr = document.createElement("tr");
    if (r.id === highlight) tr.className = "me";
    cells(r).forEach((v, i) => { const td = document.createElement("td"); td.textContent = v; td.className = cellClass(i); tr.appendChild(td); });
    body.appendChild(tr);
  }
}

export async function linkPages() { // the server's other pages (GET /api/pages) into #pages
  const nav = $("pages");
  nav.innerHTML = "";
  for (const p of await request("GET", "/api/pages")) {
    if (p.path === location.pathname) continue;
    const a = document.createElement("a"); a.href = p.path; a.textContent = `${p.title} →`; nav.appendChild(a);
  }
}

export function difficultyChoices(difficulties, into = "difficulty", group = "difficulty", brief = false) {
  // radio labels into #into (radio group `group`), "normal" checked; brief: the names alone
  const fs = $(into);
  for (const [name, d] of Object.entries(difficulties)) {
    const l = document.createElement("label");
    l.innerHTML = `<input type="radio" name="${group}" value="${name}" ${name === "normal" ? "checked" : ""} hidden><b>${name}</b>`;
    if (!brief) l.append(d.description); else l.title = d.description;
    fs.appendChild(l);
  }
}

// The end screen's "play again": the name and level chosen there (#end-name, radio group
// end-difficulty), copied back to the start form; the end screen itself, filled from the round
export function nextChoice() {
  const name = $("end-name").value.trim() || $("name").value.trim() || "Player";
  const level = document.querySelector("input[name=end-difficulty]:checked");
  $("name").value = name;
  if (level) document.querySelector(`input[name=difficulty][value="${level.value}"]`).checked = true;
  return { name, difficulty: level ? level.value : document.querySelector("input[name=difficulty]:checked").value };
}

export function fillEnd(rows, total, perfect, name, difficulty) { // rows: [what, count, each, points]
  const body = $("end-breakdown").querySelector("tbody");
  body.innerHTML = "";
  for (const [what, count, each, pts] of rows) {
    const tr = document.createElement("tr");
    for (const v of [what, count, each, pts]) { const td = document.createElement("td"); td.textContent = v; tr.appendChild(td); }
    body.appendChild(tr);
  }
  const tr = document.createElement("tr"); tr.className = "total";
  tr.innerHTML = `<td>Total</td><td></td><td></td><td>${total}</td>`;
  body.appendChild(tr);
  $("end-perfect").textContent = `A perfect ${perfect.what} scores ${perfect.points.toLocaleString("en")}` +
    (total >= perfect.points ? ": that was it!" : ` (${(perfect.points - total).toLocaleString("en")} to go)`);
  $("end-name").value = name;
  const r = document.querySelector(`input[name=end-difficulty][value="${difficulty}"]`);
  if (r) r.checked = true;
}

// The toolbar (cameras, trail, sound) and the start and end screens, wired alike in every game:
// game.start() begins a new one, game.go() plays the next throw or kick (its button: game.goButton,
// disabled until a game starts), game.trail() draws or hides a flight's trail.
export function wireGame(game) {
  const toggleTrail = () => {
    game.state.trail = !game.state.trail;
    localStorage.setItem("ballthrow.trail", game.state.trail ? "1" : "0");
    $("trail").classList.toggle("on", game.state.trail);
    game.trail(game.state.trail);
  };
  const toggleMute = () => { setMuted(!isMuted()); showMuted(); };
  $(game.goButton).addEventListener("click", () => game.go());
  $("trail").addEventListener("click", toggleTrail);
  $("mute").addEventListener("click", toggleMute);
  document.querySelectorAll("[data-cam]").forEach((b) => b.addEventListener("click", () => game.setCamera(b.dataset.cam)));
  $("trail").classList.toggle("on", game.state.trail);
  showMuted();
  $("start-form").addEventListener("submit", game.start);
  $("again-form").addEventListener("submit", (e) => { e.preventDefault(); $("end").classList.add("hidden"); game.start(); });
  document.addEventListener("keydown", game.onKey);
  $(game.goButton).disabled = true;
  return { toggleTrail, toggleMute };
}

function showMuted() { $("mute").classList.toggle("on", !isMuted()); $("mute").textContent = isMuted() ? "M Muted" : "M Sound"; }
