// The pitcher game's page. It draws the field, the board and the pitcher from the server's
// compiled models, plays the pitcher's delivery, then the ball along the trajectory the server
// returned, in real time. It never decides a call: the board, score and statistics shown are
// the server's (window.ballthrow.responses keeps them, for tests and the benchmark).
import { THREE, buildModel, addSky, addLights, applyCamera, animator, sampleIndex, placeBall, flightTrail } from "/static/common/field3d.js";
import { $, request, errorBanner, gameRenderer, fillWindow, fillScores, linkPages, difficultyChoices, wireGame, nextChoice, fillEnd, chooseQuality, frameRateGuard } from "/static/common/page.js";
import * as sound from "/static/pitcher/sound.js";

const params = new URLSearchParams(location.search);
const TEMPO = Math.max(0.25, Math.min(20, Number(params.get("tempo")) || 1)); // >1 plays faster (demos, tests)
let LOW = false; // no shadows or antialiasing: asked (?quality=low), or a software renderer (page.js)
const PLATE_FRONT_Y = 17 * 0.0254;
const IN = 0.0254;
const BALL_R = 1.45 * IN;
const SLOW = 0.2; // the replay's speed: a fifth of real time
const REPLAY_LEAD = 0.3; // s of flight the replay shows before the crossing
const REPLAY_HOLD = 1.4; // s the replay holds the ball at the crossing
const REPLAY_MIN_FRAMES = 3; // frames of the ball coming in, however slow the machine
const SHAKE_MS = 280, SHAKE_M = 0.035; // a hit panel's camera shake: how long, how far (at the start)

const state = {
  config: null, game: null, busy: false, finished: false, camera: "broadcast",
  trail: localStorage.getItem("ballthrow.trail") !== "0",
  aim: { x: 0, z: 30 }, preset: "four-seam", unit: "mph", pitched: 0,
};
const api = window.ballthrow = { state, responses: [], errors: [], flights: [], ready: false, calls: [], replays: [], shakes: 0 };

let toggleTrail = () => {}, toggleMute = () => {}; // the toolbar's, once wireGame has run
const showError = errorBanner(api, 5000);

// ---------------------------------------------------------------- 3D
LOW = chooseQuality(params, api).low;
const renderer = gameRenderer($("canvas"), LOW);
const guardFps = frameRateGuard(renderer, params, api, () => { LOW = true; resize(); });
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(30, 1, 0.2, 4000);
camera.up.set(0, 0, 1);
let field = null, pitcher = null, anim = null, ball = null, trail = null, aimMarker = null, cams = {};
let crossMarker = null, missLine = null, shake = null, replay = null;
const panels = {}; // number -> {mesh, frame, falling}
let figureOffset = new THREE.Vector3();

const resize = fillWindow(renderer, camera);

function numberTexture(n) {
  const c = document.createElement("canvas"); c.width = c.height = 128;
  const g = c.getContext("2d");
  g.fillStyle = "rgba(255,255,255,0.78)"; g.fillRect(0, 0, 128, 128);
  g.strokeStyle = "#0f1c3a"; g.lineWidth = 8; g.strokeRect(4, 4, 120, 120);
  g.fillStyle = "#0f1c3a"; g.font = "bold 84px system-ui, sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
  g.fillText(String(n), 64, 70);
  const t = new THREE.CanvasTexture(c); t.colorSpace = THREE.SRGBColorSpace;
  return t;
}

function setupPanels() {
  for (let n = 1; n <= 9; n++) {
    const mesh = field.byName[`board/p${n}`];
    if (!mesh) continue;
    const p = mesh.geometry.parameters; // box: width (x), height (y = thickness), depth (z)
    const face = new THREE.Mesh(new THREE.PlaneGeometry(p.width * 0.96, p.depth * 0.96),
      new THREE.MeshBasicMaterial({ map: numberTexture(n), transparent: true, opacity: 0.55, depthWrite: false, side: THREE.DoubleSide }));
    face.rotation.x = Math.PI / 2; // into the x-z plane, facing the catcher and the pitcher
    mesh.material = new THREE.MeshStandardMaterial({ color: 0xffffff, transparent: true, opacity: 0.12, depthWrite: false });
    mesh.add(face);
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(p.width, p.height, p.depth)),
      new THREE.LineBasicMaterial({ color: 0xffc83d, transparent: true, opacity: 0 }));
    edges.position.copy(mesh.position); edges.quaternion.copy(mesh.quaternion);
    field.root.add(edges);
    panels[n] = { mesh, face, edges, fall: null };
  }
}

function setPanels(standing, animate) {
  for (const [n, p] of Object.entries(panels)) {
    const up = standing.includes(Number(n));
    if (up) {
      p.mesh.visible = true; p.mesh.rotation.set(0, 0, 0); p.mesh.position.copy(p.edges.position);
      p.edges.material.opacity = 0; p.fall = null;
    } else if (p.mesh.visible && animate) {
      p.fall = { t0: performance.now() };
      sound.clack();
    } else if (!animate) {
      p.mesh.visible = false; p.edges.material.opacity = 0.9;
    }
  }
}

function animatePanels(now) {
  for (const p of Object.values(panels)) {
    if (!p.fall) continue;
    const s = Math.min(1, (now - p.fall.t0) / (450 / TEMPO));
    p.mesh.rotation.x = -s * s * Math.PI / 2; // tips over backward, away from the pitcher
    p.mesh.position.copy(p.edges.position);
    p.mesh.material.opacity = 0.12 + 0.6 * (1 - s);
    p.mesh.material.color.setHex(0xffc83d);
    p.edges.material.opacity = 0.9 * s;
    if (s >= 1) { p.mesh.visible = false; p.fall = null; p.mesh.material.color.setHex(0xffffff); p.mesh.material.opacity = 0.12; }
  }
}

async function loadScene() {
  const [desc, prop] = await Promise.all([
    request("GET", "/api/scene/field?judges=strike_board"), request("GET", "/api/props/pitcher"),
  ]);
  field = buildModel(desc);
  scene.add(field.root);
  ball = field.bodies[desc.ball.body];
  ball.visible = false;
  addSky(scene, desc);
  addLights(scene, desc, new THREE.Vector3(0, 9, 0));
  cams = desc.cameras;
  setupPanels();
  pitcher = buildModel(prop);
  scene.add(pitcher.root);
  anim = animator(prop, pitcher.bodies);
  anim.pose(0);
  trail = flightTrail(scene, 4096, 0xffe9a8, 0.85);
  aimMarker = new THREE.Mesh(new THREE.RingGeometry(0.028, 0.04, 32), new THREE.MeshBasicMaterial({ color: 0xff5a36, transparent: true, opacity: 0.9, side: THREE.DoubleSide, depthTest: false }));
  aimMarker.rotation.x = Math.PI / 2;
  aimMarker.renderOrder = 10;
  scene.add(aimMarker);
  // where the last pitch crossed the board: a ring the ball's size, and a line from the aim point
  crossMarker = new THREE.Mesh(new THREE.RingGeometry(BALL_R * 0.8, BALL_R * 1.25, 32), new THREE.MeshBasicMaterial({ color: 0x36e0ff, transparent: true, opacity: 0.95, side: THREE.DoubleSide, depthTest: false }));
  crossMarker.rotation.x = Math.PI / 2;
  crossMarker.renderOrder = 11; crossMarker.visible = false;
  scene.add(crossMarker);
  missLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
    new THREE.LineBasicMaterial({ color: 0x36e0ff, transparent: true, opacity: 0.8, depthTest: false }));
  missLine.renderOrder = 11; missLine.visible = false;
  scene.add(missLine);
  // the batter: a shaded, see-through figure, not a flat black cut-out over the catcher's view
  for (const [name, mesh] of Object.entries(field.byName)) {
    if (!name.startsWith("silhouette/")) continue;
    mesh.material = new THREE.MeshStandardMaterial({ color: 0x3a4a6e, roughness: 0.8, transparent: true, opacity: 0.38, depthWrite: false });
    mesh.castShadow = false;
  }
  // the side view framed on the flight, the plate in the open middle of the screen (the model's
  // own side camera put it at the left edge, under the statistics box)
  // (31 m off the line, level with its middle: the plate at 30% of the width, the pitcher at 66%,
  // clear of the controls; the horizontal field of view kept on a narrow screen)
  cams.side = { ...cams.side, look: { pos: [31, 10.6, 2.5], target: [0, 10.6, 0.9], fovy: 50, wide: 16 / 9 } };
  window.addEventListener("resize", () => { if (!replay) setCamera(state.camera); });
  resize(); // the window's aspect first: a camera may widen for it
  setCamera(state.camera);
}

function setCamera(name) {
  if (!cams[name]) return;
  state.camera = name;
  if (cams[name].look) lookFrom(cams[name].look);
  else { applyCamera(camera, cams[name]); fitFov(cams[name].fovy); }
  if (pitcher) pitcher.root.visible = name !== "pitcher"; // his view is over his shoulder: he is not in it
  document.querySelectorAll("[data-cam]").forEach((b) => b.classList.toggle("on", b.dataset.cam === name));
}

function placeFigure(release) {
  // the figure stands where its hand, at the release keyframe, is at the pitch's release point
  figureOffset.set(release[0] - anim.releaseHand[0], release[1] - anim.releaseHand[1], release[2] - anim.releaseHand[2]);
  figureOffset.z = Math.max(-0.12, Math.min(0.12, figureOffset.z)); // keep his feet on the mound
  pitcher.root.position.copy(figureOffset);
}

function lookFrom({ pos, target, fovy, wide }) { // a camera of the page's own: from pos, at target, z up
  camera.position.set(...pos);
  camera.up.set(0, 0, 1);
  camera.lookAt(...target);
  fitFov(fovy, wide);
}

// the camera's vertical field of view, widened on a screen narrower than `wide` (width / height)
// so that what it shows across is kept: a phone held upright still sees the board and the flight
const PORTRAIT = 1.2;
function fitFov(fovy, wide = PORTRAIT) {
  camera.fov = camera.aspect < wide ? Math.min(150, 360 / Math.PI * Math.atan(Math.tan(fovy * Math.PI / 360) * wide / camera.aspect)) : fovy;
  camera.updateProjectionMatrix();
}

// a world point's place on the screen (CSS px from the page's top left), for tests and the layout
const _p = new THREE.Vector3();
api.project = ([x, y, z]) => {
  camera.updateMatrixWorld(); _p.set(x, y, z).project(camera);
  const r = renderer.domElement.getBoundingClientRect();
  return [r.left + (_p.x + 1) / 2 * r.width, r.top + (1 - _p.y) / 2 * r.height, _p.z < 1];
};

const _v = new THREE.Vector3();
function ballInHand() {
  const hand = pitcher.bodies[anim.hand.body];
  hand.updateMatrixWorld(true);
  _v.set(...anim.hand.pos).applyMatrix4(hand.matrixWorld);
  ball.position.copy(_v);
}

// ---------------------------------------------------------------- the throw
let play = null; // {t0, phase, response, ...}

// the page's fields, by the API's keys: a refused value marks its field and says why beside it
const FIELD_OF = { speed_mph: "speed", speed_kmh: "speed", spin_rpm: "spin", spin_axis_deg: "clock", aim_x_in: "aim", aim_z_in: "aim" };

function markField(key, message) {
  const id = FIELD_OF[key];
  if (!id) return;
  const el = $(id);
  el.classList.add("invalid"); el.setAttribute("aria-invalid", "true");
  const note = $("field-error"); note.textContent = message; note.dataset.field = id; note.classList.remove("hidden");
}

function clearField(id) {
  const el = $(id);
  if (!el || !el.classList.contains("invalid")) return;
  el.classList.remove("invalid"); el.removeAttribute("aria-invalid");
  if ($("field-error").dataset.field === id) $("field-error").classList.add("hidden");
}

// a number typed in a field, or null after marking it: never a silent 0 for "" or "abc"
function readNumber(id, key, unit) {
  const el = $(id), raw = el.value.trim(), [lo, hi] = state.config.limits[key];
  const label = state.config.labels[key];
  const v = raw === "" || el.validity.badInput ? NaN : Number(raw);
  if (!Number.isFinite(v)) { markField(key, `${label}: enter a number of ${unit} (${lo} .. ${hi})`); return null; }
  if (v < lo || v > hi) { markField(key, `${label}: ${v} ${unit} is outside ${lo} .. ${hi} ${unit}`); return null; }
  return v;
}

function currentChoice() {
  const speedKey = state.unit === "mph" ? "speed_mph" : "speed_kmh";
  const speed = readNumber("speed", speedKey, state.unit === "mph" ? "mph" : "km/h");
  const spin = readNumber("spin", "spin_rpm", "rpm");
  if (speed === null || spin === null) return null;
  return { pitch: state.preset, [speedKey]: speed, spin_rpm: spin, spin_axis_deg: axisDeg(), aim_x_in: state.aim.x, aim_z_in: state.aim.z };
}

function throwPitch() {
  if (!state.game || state.busy || state.finished || !anim) return;
  const body = currentChoice();
  if (!body) return; // the field says why; nothing is sent
  endReplay();
  state.busy = true;
  $("throw").disabled = true;
  $("replay").disabled = true;
  crossMarker.visible = missLine.visible = false;
  body.pitch_number = state.pitched + 1; // asked again after a lost answer, the server answers the same pitch
  const started = performance.now();
  play = { t0: started, phase: "windup", response: null, i: 0, events: [], crossed: false };
  ball.visible = true;
  trail.clear();
  request("POST", `/api/games/${state.game}/pitches`, body).then((r) => {
    api.responses.push(r);
    state.pitched = r.pitch_number;
    if (play) { play.response = r; play.latency = performance.now() - started; }
  }).catch((e) => {
    if (e.field) markField(e.field, e.message);
    showError(e.message); state.busy = false; $("throw").disabled = false; play = null; anim.pose(0); ball.visible = false;
  });
}

const speedText = (mph) => state.unit === "mph" ? `${mph.toFixed(1)} mph` : `${(mph * 1.609344).toFixed(1)} km/h`;

function frame(now) {
  requestAnimationFrame(frame);
  guardFps(now);
  if (!field) return;
  if (play && play.phase === "flight") play.flightFrames = (play.flightFrames || 0) + 1;
  if (play) step(now);
  else if (replay) replayStep(now);
  animatePanels(now);
  if (aimMarker) aimMarker.position.set(state.aim.x * IN, PLATE_FRONT_Y - 0.025, state.aim.z * IN);
  if (aimMarker) aimMarker.visible = !play || play.phase === "windup" || play.phase === "done";
  const shaken = shakeCamera(now);
  renderer.render(scene, camera);
  if (shaken) camera.position.sub(shaken);
}

// a small shake of the camera when a panel is hit: an offset decaying over SHAKE_MS, drawn in
// whatever frames come (one or two on a slow machine, it costs nothing)
const _shake = new THREE.Vector3();
function shakeCamera(now) {
  if (!shake) return null;
  const s = (now - shake.t0) / (SHAKE_MS / Math.min(TEMPO, 4));
  if (s >= 1) { shake = null; return null; }
  const a = SHAKE_M * (1 - s) * (1 - s);
  _shake.set(Math.sin(now * 0.09) * a, 0, Math.cos(now * 0.071) * a * 0.7);
  camera.position.add(_shake);
  return _shake;
}

function step(now) {
  const t = (now - play.t0) / 1000 * TEMPO; // seconds of the delivery
  if (play.phase === "windup") {
    if (t < anim.releaseT || !play.response) {
      anim.pose(Math.min(t, anim.releaseT - 1e-3));
      if (play.response && !play.placed) { placeFigure(play.response.release); play.placed = true; }
      ballInHand();
      return;
    }
    placeFigure(play.response.release);
    play.phase = "flight";
    play.tf = now; // the flight starts now, in real time
    sound.whoosh();
    play.events = (play.response.events || []).filter((e) => e.kind === "ground" || e.kind === "mound").map((e) => e.t);
  }
  const r = play.response, tr = r.trajectory;
  const tf = (now - play.tf) / 1000 * TEMPO;
  anim.pose(anim.releaseT + tf);
  if (play.phase === "flight") {
    const end = tr.t[tr.t.length - 1];
    const [i, s] = sampleIndex(tr.t, Math.min(tf, end), play);
    placeBall(ball, tr, i, s);
    if (state.trail) trail.show(tr, i, ball.position);
    while (play.events.length && play.events[0] <= tf) { play.events.shift(); sound.thud(); }
    const crossed = !play.crossed && r.plate_x_in !== null && ball.position.y < PLATE_FRONT_Y;
    if (crossed || tf >= end) {
      // the call is shown with the ball where it crossed the board, not where the frame caught
      // it (past the board, nearer the catcher's camera: drawn over a lower panel than the one called)
      play.crossed = true;
      if (r.plate_x_in !== null) ballAtCrossing(r);
      if (crossed) sound.pop();
      setTimeout(() => sound.umpire(r.call), 180 / TEMPO);
      setPanels(r.panels, true);
      hitJuice(r);
      showCall(r);
      play.phase = "done";
      play.td = now;
      api.flights.push({ ms: now - play.tf, frames: play.flightFrames || 0, latency_ms: play.latency });
      updateHud(r);
    }
  } else if (play.phase === "done" && (now - play.td) / 1000 * TEMPO > 1.1) {
    ball.visible = false;
    anim.pose(0);
    $("banner").classList.remove("show");
    const r2 = play.response;
    play = null;
    state.busy = false;
    $("throw").disabled = state.finished;
    $("replay").disabled = false;
    if (r2.finished) showEnd(r2);
  }
}

function crossingPoint(r) { return [r.plate_x_in * IN, PLATE_FRONT_Y, r.plate_z_in * IN]; }

function ballAtCrossing(r) { // the ball, the crossing ring and the line from the aim point, on the board
  const c = crossingPoint(r);
  ball.position.set(...c);
  crossMarker.position.set(c[0], c[1] + 0.03, c[2]); crossMarker.visible = true; // on the pitcher's side of the board
  const aimAt = r.miss ? [r.miss.aim_in[0] * IN, c[1] + 0.03, r.miss.aim_in[1] * IN] : c;
  missLine.geometry.setFromPoints([new THREE.Vector3(...aimAt), new THREE.Vector3(c[0], c[1] + 0.03, c[2])]);
  missLine.visible = true;
}

function hitJuice(r) { // a panel knocked out: the camera shakes; a strike: the crowd swells
  if (r.panel) { api.shakes++; shake = { t0: performance.now() }; }
  if (r.call === "strike") sound.crowd(r.panel ? 1 : 0.5);
}

// ---------------------------------------------------------------- the replay
// The last pitch again at a fifth of its speed, from a camera beside the board that sees it cross
// (behind the plate, on the side away from the batter), on the trajectory the server sent: the
// last REPLAY_LEAD s of the flight, the panel it knocked out falling again, then the ball held at
// the crossing with the call spelled out. document.body.dataset.replay: "replaying", then "done".
function startReplay() {
  const r = api.responses[api.responses.length - 1];
  if (!r || play || !field || r.plate_x_in === null) return;
  endReplay();
  const tr = r.trajectory, y = tr.y;
  let k = y.findIndex((v) => v < PLATE_FRONT_Y);
  if (k < 1) k = y.length - 1;
  const s = (y[k - 1] - PLATE_FRONT_Y) / Math.max(1e-9, y[k - 1] - y[k]);
  const tc = tr.t[k - 1] + s * (tr.t[k] - tr.t[k - 1]);
  const c = crossingPoint(r);
  replay = { r, tc, t0: performance.now(), from: Math.max(0, tc - REPLAY_LEAD), i: 0, crossed: false, frames: 0, held: 0 };
  const knocked = r.panel ? [...r.panels, r.panel] : r.panels;
  setPanels(knocked, false);
  crossMarker.visible = missLine.visible = false;
  ball.visible = true;
  trail.clear();
  lookFrom({ pos: [c[0] - 1.1, PLATE_FRONT_Y - 2.3, 1.05], target: [c[0] * 0.5, PLATE_FRONT_Y + 1.2, c[2]], fovy: 42 });
  if (pitcher) pitcher.root.visible = false;
  document.body.dataset.replay = "replaying";
  $("replay").classList.add("on");
  const b = $("banner"); b.className = "replay show"; b.innerHTML = `<span class="tag">replay</span><small>${r.miss ? r.miss.summary : ""}</small>`;
}

function replayStep(now) {
  const R = replay, r = R.r, tr = r.trajectory;
  R.frames++;
  // a fifth of real time, but never more than a third of the lead a frame: a slow machine (a
  // frame a second or two) still shows the ball coming in before it crosses
  const dt = Math.min((now - (R.last ?? R.t0)) / 1000 * TEMPO * SLOW, REPLAY_LEAD / REPLAY_MIN_FRAMES);
  R.last = now;
  const t = R.t = (R.t ?? R.from) + dt;
  if (!R.crossed) {
    const [i, s] = sampleIndex(tr.t, Math.min(t, R.tc), R);
    placeBall(ball, tr, i, s);
    if (state.trail) trail.show(tr, i, ball.position);
    if (t >= R.tc) {
      R.crossed = true; R.tHold = now;
      ballAtCrossing(r);
      setPanels(r.panels, true);
      if (r.panel) { api.shakes++; shake = { t0: now }; }
      showCall(r, "replay");
    }
  } else if ((now - R.tHold) / 1000 * TEMPO > REPLAY_HOLD && ++R.held > 1) { // held a while, and drawn
    api.replays.push({ pitch: r.pitch_number, frames: R.frames, ball: ball.position.toArray(), crossing: crossingPoint(r) });
    endReplay("done");
  }
}

function endReplay(how = null) {
  if (!replay) return;
  replay = null;
  document.body.dataset.replay = how || "stopped";
  $("replay").classList.remove("on");
  $("banner").classList.remove("show");
  setCamera(state.camera);
  for (const p of Object.values(panels)) if (p.fall) { p.fall.t0 = -1e9; } // finish any fall at once
  setPanels(state.standing || [], false);
  ball.visible = false; // the ring stays on the board where it crossed
  if (pitcher) pitcher.root.visible = state.camera !== "pitcher";
}

function showCall(r, how = "live") {
  const b = $("banner");
  b.className = r.call;
  const where = r.panel ? `panel ${r.panel} out!` : r.call === "strike" ? "through an empty slot" : (r.bounced ? "in the dirt" : "outside");
  const lines = r.new_lines && r.new_lines.length ? ` · ${r.new_lines.length} line${r.new_lines.length > 1 ? "s" : ""}!` : "";
  const why = r.miss ? `<small class="why">${r.miss.summary}</small>` : "";
  b.innerHTML = `${how === "replay" ? '<span class="tag">replay</span>' : ""}${r.call.toUpperCase()}<small>${where}${lines} · ${speedText(r.speed_mph)} · +${r.points}</small>${why}`;
  b.classList.add("show");
  $("call-detail").textContent = r.miss ? r.miss.summary : "";
  $("call-detail").dataset.call = r.call;
  api.calls.push({ how, pitch: r.pitch_number, panel: r.panel, call: r.call, text: b.textContent, ball: ball.position.toArray(),
    ballOnScreen: api.project(ball.position.toArray()) });
}

// ---------------------------------------------------------------- HUD
function buildBoard() {
  const el = $("board");
  el.innerHTML = "";
  for (let n = 1; n <= 9; n++) {
    const d = document.createElement("div");
    d.className = "panel"; d.dataset.panel = n; d.dataset.state = "standing"; d.textContent = n;
    el.appendChild(d);
  }
}

function updateHud(r) {
  $("score").textContent = r.score;
  $("pitches-left").textContent = r.pitches_left;
  $("last-call").textContent = r.call ? r.call.toUpperCase() : "–";
  $("last-call").dataset.call = r.call || "";
  for (const d of document.querySelectorAll("#board .panel")) {
    const out = !r.panels.includes(Number(d.dataset.panel));
    if (out && d.dataset.state !== "out") { d.classList.remove("flash"); void d.offsetWidth; d.classList.add("flash"); }
    d.dataset.state = out ? "out" : "standing";
  }
  const s = r.stats;
  $("stat-pitches").textContent = s.pitches;
  $("stat-strikes").textContent = s.strikes;
  $("stat-balls").textContent = s.balls;
  $("stat-pct").textContent = s.pitches ? `${s.strike_pct.toFixed(0)}%` : "–";
  $("stat-speed").textContent = s.pitches ? speedText(s.avg_speed_mph) : "–";
  state.finished = r.finished;
  state.standing = r.panels;
  drawZoneChart(s.locations);
  if (state.config) drawAim();
}

function zoneProjector(canvas, pad, margin = [9, 7]) {
  const w = canvas.width, h = canvas.height, cfg = state.config;
  const xr = [-8.5 - margin[0], 8.5 + margin[0]], zr = [cfg.zone_in[0] - margin[1], cfg.zone_in[1] + margin[1]];
  const sx = (w - 2 * pad) / (xr[1] - xr[0]), sz = (h - 2 * pad) / (zr[1] - zr[0]);
  const s = Math.min(sx, sz);
  const ox = w / 2, oz = h / 2 + ((zr[0] + zr[1]) / 2) * s;
  return { toPx: (x, z) => [ox + x * s, oz - z * s], fromPx: (px, pz) => [(px - ox) / s, (oz - pz) / s], s };
}

function drawBoardOutline(g, P) {
  for (const p of state.config.board) {
    const [x0, z0] = P.toPx(p.x_in - p.half_width_in, p.z_in + p.half_height_in);
    const w = 2 * p.half_width_in * P.s, hh = 2 * p.half_height_in * P.s;
    g.strokeStyle = "rgba(255,255,255,0.55)"; g.lineWidth = 1; g.strokeRect(x0, z0, w, hh);
  }
}

function drawZoneChart(locs) {
  const c = $("zone-chart"), g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  const P = zoneProjector(c, 6, [7, 7]);
  drawBoardOutline(g, P);
  c.dataset.count = String(locs.filter((l) => l[0] !== null).length);
  // each pitch a small dot where it crossed; its number in a disc of its own, moved off the dot
  // (a short leader line) where it would cover another pitch's number
  const placed = [], R = LABEL_R;
  locs.forEach(([x, z, call], i) => {
    if (x === null) return;
    const [px, pz] = P.toPx(x, z);
    let at = [px, pz];
    for (const [dx, dz] of LABEL_SPOTS) {
      const q = [Math.max(R, Math.min(c.width - R, px + dx)), Math.max(R, Math.min(c.height - R, pz + dz))];
      if (placed.every((o) => Math.hypot(o[0] - q[0], o[1] - q[1]) >= 2 * R)) { at = q; break; }
    }
    placed.push(at);
    const color = call === "strike" ? "rgba(255,200,61,0.95)" : "rgba(120,180,255,0.95)";
    if (at[0] !== px || at[1] !== pz) { g.strokeStyle = color; g.lineWidth = 1; g.beginPath(); g.moveTo(px, pz); g.lineTo(at[0], at[1]); g.stroke(); }
    g.beginPath(); g.arc(px, pz, 2, 0, 2 * Math.PI); g.fillStyle = color; g.fill();
    g.beginPath(); g.arc(at[0], at[1], R - 0.5, 0, 2 * Math.PI); g.fill();
    g.fillStyle = "#0b1429"; g.font = "bold 9px sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
    g.fillText(String(i + 1), at[0], at[1] + 0.5);
  });
  c.dataset.labels = JSON.stringify(placed.map((q) => q.map((v) => Math.round(v * 10) / 10)));
}

const LABEL_R = 6; // px: a number's disc
const LABEL_SPOTS = [[0, 0], ...[1, 2, 3, 4].flatMap((ring) => Array.from({ length: 8 * ring }, (_, k) => {
  const a = (k / (8 * ring)) * 2 * Math.PI; return [Math.cos(a) * 2 * LABEL_R * ring, Math.sin(a) * 2 * LABEL_R * ring];
}))];

function drawAim() {
  const c = $("aim"), g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  const P = zoneProjector(c, 4);
  g.fillStyle = "rgba(120, 80, 50, 0.35)"; g.fillRect(0, P.toPx(0, 0)[1], c.width, c.height); // the dirt below the board
  const standing = state.standing || [1, 2, 3, 4, 5, 6, 7, 8, 9];
  for (const p of state.config.board) {
    const [x0, z0] = P.toPx(p.x_in - p.half_width_in, p.z_in + p.half_height_in);
    const w = 2 * p.half_width_in * P.s, hh = 2 * p.half_height_in * P.s;
    const up = standing.includes(p.panel);
    g.fillStyle = up ? "rgba(255,255,255,0.82)" : "rgba(255,200,61,0.25)";
    g.fillRect(x0 + 1, z0 + 1, w - 2, hh - 2);
    g.fillStyle = up ? "#0f1c3a" : "rgba(255,200,61,0.9)";
    g.font = "bold 18px system-ui, sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
    g.fillText(String(p.panel), x0 + w / 2, z0 + hh / 2);
  }
  const last = api.responses[api.responses.length - 1];
  if (last && last.miss) { // where the last pitch was aimed, and where it crossed
    const [mx, mz] = P.toPx(...last.miss.aim_in), [cx, cz] = P.toPx(...last.miss.crossing_in);
    g.strokeStyle = "#36e0ff"; g.lineWidth = 1.5; g.setLineDash([3, 2]);
    g.beginPath(); g.moveTo(mx, mz); g.lineTo(cx, cz); g.stroke(); g.setLineDash([]);
    g.beginPath(); g.arc(cx, cz, 1.45 * P.s, 0, 2 * Math.PI); g.fillStyle = "rgba(54,224,255,0.85)"; g.fill();
    g.strokeStyle = "#0b1429"; g.lineWidth = 1; g.stroke();
    c.dataset.crossing = `${cx.toFixed(1)},${cz.toFixed(1)}`;
  } else delete c.dataset.crossing;
  let [ax, az] = P.toPx(state.aim.x, state.aim.z);
  ax = Math.max(4, Math.min(c.width - 4, ax)); az = Math.max(4, Math.min(c.height - 4, az));
  g.strokeStyle = "#ff5a36"; g.lineWidth = 2;
  g.beginPath(); g.arc(ax, az, 1.45 * P.s, 0, 2 * Math.PI); g.stroke();
  g.beginPath(); g.moveTo(ax - 12, az); g.lineTo(ax + 12, az); g.moveTo(ax, az - 12); g.lineTo(ax, az + 12); g.stroke();
  $("aim-text").textContent = `${state.aim.x >= 0 ? "+" : ""}${state.aim.x.toFixed(1)} in, ${state.aim.z.toFixed(1)} in high`;
}

function clampAim() {
  const L = state.config.limits;
  state.aim.x = Math.max(L.aim_x_in[0], Math.min(L.aim_x_in[1], state.aim.x));
  state.aim.z = Math.max(L.aim_z_in[0], Math.min(L.aim_z_in[1], state.aim.z));
  drawAim();
}

// the spin axis as a clock face, Savant's tilt: the hand points where the spin moves the ball,
// seen from behind the pitcher (1:00 = a right-hander's four-seamer; Statcast axis = 30 h + 180)
let clockHours = 12;
const axisDeg = () => ((30 * clockHours + 180) % 360 + 360) % 360;
function setClockFromAxis(deg) { let h = (deg / 30 + 6) % 12; if (h <= 0) h += 12; clockHours = Math.round(h * 4) / 4; drawClock(); }
function drawClock() {
  const c = $("clock"), g = c.getContext("2d"), r = c.width / 2 - 4, cx = c.width / 2, cy = c.height / 2;
  g.clearRect(0, 0, c.width, c.height);
  g.beginPath(); g.arc(cx, cy, r, 0, 2 * Math.PI); g.fillStyle = "rgba(255,255,255,0.9)"; g.fill();
  g.fillStyle = "#0f1c3a"; g.font = "bold 10px sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
  for (let h = 1; h <= 12; h++) { const a = h / 12 * 2 * Math.PI; g.fillText(String(h), cx + 0.78 * r * Math.sin(a), cy - 0.78 * r * Math.cos(a)); }
  const a = clockHours / 12 * 2 * Math.PI;
  g.strokeStyle = "#e5484d"; g.lineWidth = 3; g.beginPath(); g.moveTo(cx, cy); g.lineTo(cx + 0.6 * r * Math.sin(a), cy - 0.6 * r * Math.cos(a)); g.stroke();
  const hh = Math.floor(clockHours) || 12, mm = Math.round((clockHours % 1) * 60);
  $("axis-text").textContent = `${hh}:${String(mm).padStart(2, "0")} (${axisDeg().toFixed(0)}°)`;
}

function applyPreset(name) {
  state.preset = name;
  clearField("speed"); clearField("spin");
  const p = state.config.presets[name];
  const v = state.unit === "mph" ? p.speed_mph : p.speed_mph * 1.609344;
  $("speed").value = v.toFixed(1);
  $("spin").value = Math.round(p.spin_rpm);
  setClockFromAxis(p.spin_axis_deg);
  if (anim) placeFigure(p.release_m);
}

// ---------------------------------------------------------------- screens
async function loadScores(table, highlight) {
  fillScores(table, await request("GET", "/api/scores"), highlight, "No rounds yet: be the first.",
    (r) => [r.rank, r.name, r.score, `${r.panels}/9`, r.difficulty]);
}

async function startGame(ev) {
  if (ev) ev.preventDefault();
  const again = !$("end").classList.contains("hidden") || (ev === undefined && state.game);
  const { name, difficulty } = again ? nextChoice()
    : { name: $("name").value.trim() || "Player", difficulty: document.querySelector("input[name=difficulty]:checked").value };
  localStorage.setItem("ballthrow.name", name);
  try {
    const g = await request("POST", "/api/games", { name, difficulty });
    state.game = g.game; state.finished = false; state.standing = g.panels; state.pitched = 0;
    api.responses.length = 0;
    endReplay(); crossMarker.visible = missLine.visible = ball.visible = false; $("replay").disabled = true; $("call-detail").textContent = "";
    $("who").textContent = `${g.name} · ${g.difficulty}`;
    buildBoard(); setPanels(g.panels, false); updateHud({ ...g, call: null });
    $("start").classList.add("hidden"); $("end").classList.add("hidden");
    $("throw").disabled = false;
    document.activeElement && document.activeElement.blur();
    drawAim();
  } catch (e) { showError(e.message); }
}

function showEnd(r) {
  const s = r.stats;
  $("end-title").textContent = s.panels_out === 9 ? "All nine down!" : "Round over";
  $("end-summary").textContent = `${r.name}: ${r.score} points · ${s.panels_out}/9 panels · ${s.strikes} strikes in ${s.pitches} pitches · ${r.lines.length} lines`;
  const P = state.config.points;
  fillEnd([["panels knocked out", s.panels_out, P.panel, s.panels_out * P.panel],
    ["strikes", s.strikes, P.strike, s.strikes * P.strike],
    ["lines of three", r.lines.length, P.line, r.lines.length * P.line]],
    r.score, { what: "round", points: 9 * P.panel + 9 * P.strike + 8 * P.line }, r.name, r.difficulty);
  $("end").classList.remove("hidden");
  loadScores("end-scores", r.score_id);
}

// ---------------------------------------------------------------- input
function onKey(e) {
  const typing = e.target && (e.target.tagName === "INPUT" || e.target.tagName === "SELECT");
  if (!$("start").classList.contains("hidden")) { // the start form handles Enter in its own fields
    if (e.key === "Enter" && !$("start-form").contains(e.target)) { e.preventDefault(); startGame(); }
    return;
  }
  if (!$("end").classList.contains("hidden")) { // Enter plays again (in the name field too); Space, outside it
    if (e.key === "Enter" || (e.key === " " && e.target !== $("end-name"))) { e.preventDefault(); startGame(); }
    return;
  }
  if (typing && e.key !== "Enter" && e.key !== " ") return; // Space throws from any field (no field takes a space)
  const big = e.shiftKey ? 3 : 1;
  switch (e.key) {
    case "ArrowLeft": state.aim.x -= big; clampAim(); break;
    case "ArrowRight": state.aim.x += big; clampAim(); break;
    case "ArrowUp": state.aim.z += big; clampAim(); break;
    case "ArrowDown": state.aim.z -= big; clampAim(); break;
    case " ": case "Enter": throwPitch(); if (typing) e.target.blur(); break;
    case "1": setCamera("broadcast"); break;
    case "2": setCamera("catcher"); break;
    case "3": setCamera("pitcher"); break;
    case "4": setCamera("side"); break;
    case "t": case "T": toggleTrail(); break;
    case "m": case "M": toggleMute(); break;
    case "v": case "V": if (replay) endReplay(); else startReplay(); break;
    default: return;
  }
  e.preventDefault();
}


async function main() {
  const cfg = state.config = await request("GET", "/api/pitcher/config");
  const sel = $("preset");
  for (const name of Object.keys(cfg.presets)) { const o = document.createElement("option"); o.value = name; o.textContent = name; sel.appendChild(o); }
  sel.value = cfg.default_preset;
  difficultyChoices(cfg.difficulties);
  difficultyChoices(cfg.difficulties, "end-difficulty", "end-difficulty", true);
  $("rules").textContent = cfg.rules;
  $("name").value = localStorage.getItem("ballthrow.name") || "";
  buildBoard();
  state.aim = { x: 0, z: (cfg.zone_in[0] + cfg.zone_in[1]) / 2 };
  await loadScene();
  applyPreset(cfg.default_preset);
  drawAim();
  drawZoneChart([]);
  sel.addEventListener("change", () => { applyPreset(sel.value); sel.blur(); });
  $("speed-unit").addEventListener("change", (e) => {
    const raw = $("speed").value.trim(), v = Number(raw); state.unit = e.target.value;
    if (raw !== "" && Number.isFinite(v)) $("speed").value = (state.unit === "kmh" ? v * 1.609344 : v / 1.609344).toFixed(1);
    const [lo, hi] = cfg.limits[state.unit === "mph" ? "speed_mph" : "speed_kmh"];
    $("speed").min = lo; $("speed").max = hi;
    clearField("speed"); e.target.blur();
  });
  for (const id of ["speed", "spin"]) $(id).addEventListener("input", () => clearField(id));
  $("speed").min = cfg.limits.speed_mph[0]; $("speed").max = cfg.limits.speed_mph[1];
  $("clock").addEventListener("click", (e) => {
    const r = e.target.getBoundingClientRect();
    const a = Math.atan2(e.clientX - r.left - r.width / 2, -(e.clientY - r.top - r.height / 2));
    let h = a / (2 * Math.PI) * 12; if (h <= 0) h += 12;
    clockHours = Math.round(h * 4) / 4 || 12; drawClock(); clearField("clock");
  });
  $("aim").addEventListener("click", (e) => {
    const c = $("aim"), r = c.getBoundingClientRect();
    const P = zoneProjector(c, 4);
    const [x, z] = P.fromPx((e.clientX - r.left) * c.width / r.width, (e.clientY - r.top) * c.height / r.height);
    state.aim = { x: Math.round(x * 2) / 2, z: Math.round(z * 2) / 2 }; clampAim(); clearField("aim");
  });
  $("replay").addEventListener("click", () => { if (replay) endReplay(); else startReplay(); $("replay").blur(); });
  $("replay").disabled = true;
  ({ toggleTrail, toggleMute } = wireGame({
    state, start: startGame, go: throwPitch, goButton: "throw", setCamera, onKey,
    trail: (on) => { if (!on) trail.clear(); },
  }));
  await Promise.all([loadScores("scores"), linkPages()]);
  requestAnimationFrame(frame);
  api.ready = true;
  $("name").focus();
}

main().catch((e) => { showError(`could not start: ${e.message}`); console.error(e); });
