// The penalty shoot-out's page. It draws the penalty box, the goal, the ball and the keeper from
// the server's compiled model (/api/penalties/scene) and the kicker from his prop
// (/api/props/kicker), plays the run-up, then the ball and the keeper's dive along the motion
// the server returned, on one clock, in real time. It never rules a kick: the outcome, tally and
// score shown are the server's (window.ballthrow.responses keeps them, for tests and benchmarks).
import { THREE, buildModel, addSky, addLights, applyCamera, animator, setPose, sampleIndex, placeBall, flightTrail } from "/static/common/field3d.js";
import { $, request, errorBanner, gameRenderer, fillWindow, fillScores, linkPages, difficultyChoices, wireGame, nextChoice, fillEnd, chooseQuality, frameRateGuard } from "/static/common/page.js";
import * as sound from "/static/penalty/sound.js";

const params = new URLSearchParams(location.search);
const TEMPO = Math.max(0.25, Math.min(20, Number(params.get("tempo")) || 1)); // >1 plays faster (demos, tests)
let LOW = false; // no shadows or antialiasing: asked (?quality=low), or a software renderer (page.js)
const WAIT = 0.45; // s between the whistle and the run-up
const LINGER = 1.4; // s the end of a kick stays on screen
const SLOW = 0.25; // the replay's speed: a quarter of real time
const REPLAY_HOLD = 1.4; // s the replay holds the ball at the goal line
const REPLAY_MIN_FRAMES = 4; // frames of the flight, however slow the machine
const SHAKE_MS = 300, SHAKE_M = 0.06; // the camera's shake on the woodwork or a goal
const PORTRAIT = 1.2; // below this aspect ratio the cameras keep their horizontal field of view

const state = {
  config: null, shootout: null, busy: false, finished: false, camera: "shootout",
  trail: localStorage.getItem("ballthrow.trail") !== "0",
  aim: { x: 0, z: 1.22 }, speed: 95, topspin: 0, sidespin: 0, kicks: [],
};
const api = window.ballthrow = { state, responses: [], errors: [], flights: [], ready: false, calls: [], replays: [], shakes: 0 };

let toggleTrail = () => {}, toggleMute = () => {}; // the toolbar's, once wireGame has run
const showError = errorBanner(api, 6000);

// ---------------------------------------------------------------- 3D
LOW = chooseQuality(params, api).low;
const renderer = gameRenderer($("canvas"), LOW);
const guardFps = frameRateGuard(renderer, params, api, () => { LOW = true; resize(); });
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(30, 1, 0.1, 4000);
camera.up.set(0, 0, 1);
let arena = null, desc = null, ball = null, kicker = null, run = null, trail = null, aimMarker = null, cams = {};
const keeper = {}; // body name -> its group
const mouth = {}; // panel name -> mesh (the goal judge's inert panels: lit up where a goal went in)
const spot = new THREE.Vector3();
let crossMarker = null, missLine = null, shake = null, replay = null;

const resize = fillWindow(renderer, camera);

function keeperReady() { for (const [name, pose] of Object.entries(desc.keeper.ready)) if (keeper[name]) setPose(keeper[name], pose, 0, 0); }

function resetBall() { ball.position.copy(spot); ball.quaternion.identity(); }

async function loadScene() {
  const [d, prop] = await Promise.all([request("GET", "/api/penalties/scene"), request("GET", "/api/props/kicker")]);
  desc = d;
  arena = buildModel(desc);
  scene.add(arena.root);
  ball = arena.bodies[desc.ball.body];
  spot.set(...desc.ball.spot);
  resetBall();
  for (const name of Object.keys(desc.keeper.ready)) keeper[name] = arena.bodies[desc.keeper.prefix + name];
  keeperReady();
  for (const p of desc.goal.panels) {
    const m = arena.byName[desc.goal.mouth_prefix + p];
    if (!m) continue;
    m.material = new THREE.MeshBasicMaterial({ color: 0x3fd47a, transparent: true, opacity: 0, depthWrite: false, side: THREE.DoubleSide });
    mouth[p] = m;
  }
  addSky(scene, desc);
  addLights(scene, desc, new THREE.Vector3(0, 6, 0));
  cams = desc.cameras;
  // behind the goal, further back: both posts in view (the model's own camera, 4.2 m behind the
  // line, had them at the screen's edges, the far one under the controls)
  cams.keeper = { ...cams.keeper, look: { pos: [0, -8.5, 1.7], target: [0, 0, 1.1], fovy: 55 } };
  window.addEventListener("resize", () => { if (!replay) setCamera(state.camera); });
  kicker = buildModel(prop);
  scene.add(kicker.root);
  run = animator(prop, kicker.bodies);
  // the figure stands where his boot, at the contact keyframe, meets the ball on the spot
  kicker.root.position.set(spot.x - run.releaseHand[0], spot.y - run.releaseHand[1], 0);
  run.pose(0);
  trail = flightTrail(scene, 2048, 0xffe9a8, 0.9);
  aimMarker = new THREE.Mesh(new THREE.RingGeometry(0.09, 0.14, 40), new THREE.MeshBasicMaterial({ color: 0xff5a36, transparent: true, opacity: 0.9, side: THREE.DoubleSide, depthTest: false }));
  aimMarker.rotation.x = Math.PI / 2; // into the goal line's x-z plane
  aimMarker.renderOrder = 10;
  scene.add(aimMarker);
  // where the last kick crossed the goal line: a ring the ball's size, a line from the aim point
  const R = desc.ball.radius;
  crossMarker = new THREE.Mesh(new THREE.RingGeometry(R * 0.85, R * 1.3, 40), new THREE.MeshBasicMaterial({ color: 0x36e0ff, transparent: true, opacity: 0.95, side: THREE.DoubleSide, depthTest: false }));
  crossMarker.rotation.x = Math.PI / 2; crossMarker.renderOrder = 11; crossMarker.visible = false;
  scene.add(crossMarker);
  missLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
    new THREE.LineBasicMaterial({ color: 0x36e0ff, transparent: true, opacity: 0.85, depthTest: false }));
  missLine.renderOrder = 11; missLine.visible = false;
  scene.add(missLine);
  resize(); // the window's aspect first: a camera may widen for it
  setCamera(state.camera);
}

function setCamera(name) {
  if (!cams[name]) return;
  state.camera = name;
  const cam = cams[name].look || cams[name];
  if (cam.target) lookFrom(cam); else { applyCamera(camera, cam); fitView(cam.fovy); }
  document.querySelectorAll("[data-cam]").forEach((b) => b.classList.toggle("on", b.dataset.cam === name));
}

function lookFrom({ pos, target, fovy }) { // a camera of the page's own: from pos, at target, z up
  camera.position.set(...pos); camera.up.set(0, 0, 1); camera.lookAt(...target);
  fitView(fovy);
}

// The view fitted to the screen: upright (a phone) the camera keeps its width, its height widened,
// so the goal stays in view; otherwise the picture's centre moves left by half the controls'
// width, into the middle of the part of the screen they leave free (the far post was under them).
function fitView(fovy) {
  const w = window.innerWidth, h = window.innerHeight, aspect = w / h;
  if (aspect < PORTRAIT) {
    camera.clearViewOffset(); camera.aspect = aspect;
    camera.fov = Math.min(120, 360 / Math.PI * Math.atan(Math.tan(fovy * Math.PI / 360) * PORTRAIT / aspect));
  } else {
    const panel = $("panel").getBoundingClientRect(), shift = Math.max(0, (w - panel.left) / 2);
    camera.aspect = (w + 2 * shift) / h; camera.fov = fovy;
    camera.setViewOffset(w + 2 * shift, h, 2 * shift, 0, w, h);
  }
  camera.updateProjectionMatrix();
}

// a world point's place on the screen (CSS px from the page's top left), for tests and the layout
const _p = new THREE.Vector3();
api.project = ([x, y, z]) => {
  camera.updateMatrixWorld(); _p.set(x, y, z).project(camera);
  const r = renderer.domElement.getBoundingClientRect();
  return [r.left + (_p.x + 1) / 2 * r.width, r.top + (1 - _p.y) / 2 * r.height, _p.z < 1];
};

// ---------------------------------------------------------------- the kick
let play = null; // {t0, phase, response, ...}
let offset = 0, pausedAt = null; // the game's clock stops while paused (P)
const clock = (now = performance.now()) => (pausedAt !== null ? pausedAt : now - offset);
function setPaused(p) {
  const now = performance.now();
  if (p && pausedAt === null) pausedAt = now - offset;
  else if (!p && pausedAt !== null) { offset = now - pausedAt; pausedAt = null; }
  document.body.classList.toggle("paused", pausedAt !== null);
}
api.pause = setPaused;

function currentKick() {
  return { aim_x_m: round(state.aim.x, 2), aim_z_m: round(state.aim.z, 2), speed_kmh: state.speed,
    topspin_rps: state.topspin, sidespin_rps: state.sidespin };
}
const round = (x, d) => Math.round(x * 10 ** d) / 10 ** d;

function takeKick() {
  if (!state.shootout || state.busy || state.finished || !run) return;
  endReplay();
  state.busy = true;
  $("kick").disabled = true;
  $("replay").disabled = true;
  crossMarker.visible = missLine.visible = false;
  const body = currentKick();
  body.kick_number = state.kicks.length + 1; // asked again after a lost answer, the server answers the same kick
  const started = clock();
  play = { t0: started, phase: "runup", response: null, i: 0, events: [], revealed: false };
  resetBall(); keeperReady();
  trail.clear();
  sound.whistle();
  request("POST", `/api/penalties/${state.shootout}/kicks`, body).then((r) => {
    api.responses.push(r);
    if (play) { play.response = r; play.latency = clock() - started; }
  }).catch((e) => {
    markField(e.field);
    showError(e.message); state.busy = false; $("kick").disabled = false; play = null; run.pose(0);
  });
}

// a refused value marks its control until it is changed (the error banner says why)
const FIELD_OF = { speed_kmh: "speed", topspin_rps: "topspin", sidespin_rps: "sidespin", aim_x_m: "aim", aim_z_m: "aim" };
function markField(key) {
  const el = key && $(FIELD_OF[key]);
  if (el) { el.classList.add("invalid"); el.setAttribute("aria-invalid", "true"); }
}
function clearField(id) { $(id).classList.remove("invalid"); $(id).removeAttribute("aria-invalid"); }

const SOUNDS = { keeper: () => sound.glove(), post: () => sound.clang(), crossbar: () => sound.clang(), net: () => sound.net(), ground: () => sound.bounce() };

function revealAt(r) { // when the page shows the ruling: the first touch, or the goal line
  const end = r.trajectory.t[r.trajectory.t.length - 1];
  const first = (kinds) => Math.min(end, ...r.events.filter((e) => kinds.includes(e.kind)).map((e) => e.t));
  if ((r.outcome === "post" || r.outcome === "crossbar") && r.then === "goal") return first(["past_goal_line"]);
  return Math.min(first(["keeper", "post", "crossbar", "past_goal_line"]), r.crossing ? r.crossing.t : end);
}

function frame(raw) {
  requestAnimationFrame(frame);
  guardFps(raw);
  if (!arena) return;
  const now = clock(raw);
  if (play && play.phase === "flight") play.flightFrames = (play.flightFrames || 0) + 1;
  if (play) step(now);
  else if (replay) replayStep(raw);
  api.phase = play ? play.phase : "idle";
  if (aimMarker) { aimMarker.position.set(state.aim.x, 0.02, state.aim.z); aimMarker.visible = !play || play.phase === "runup"; }
  for (const m of Object.values(mouth)) if (m.material.opacity > 0 && !(play && play.lit === m)) m.material.opacity = Math.max(0, m.material.opacity - 0.02);
  const shaken = shakeCamera(raw);
  renderer.render(scene, camera);
  if (shaken) camera.position.sub(shaken);
}

// a small shake of the camera on the woodwork or a goal: an offset decaying over SHAKE_MS, in
// whatever frames come (one or two on a slow machine: it costs nothing)
const _shake = new THREE.Vector3();
function shakeCamera(now) {
  if (!shake) return null;
  const s = (now - shake.t0) / (SHAKE_MS / Math.min(TEMPO, 4));
  if (s >= 1) { shake = null; return null; }
  const a = SHAKE_M * shake.size * (1 - s) * (1 - s);
  _shake.set(Math.sin(now * 0.09) * a, 0, Math.cos(now * 0.071) * a * 0.7);
  camera.position.add(_shake);
  return _shake;
}

function step(now) {
  const t = (now - play.t0) / 1000 * TEMPO - WAIT; // seconds of the run-up
  if (play.phase === "runup") {
    if (t < run.releaseT || !play.response) { run.pose(Math.max(0, Math.min(t, run.releaseT - 1e-3))); return; }
    play.phase = "flight";
    play.tf = now;
    const r = play.response;
    play.events = r.events.filter((e) => SOUNDS[e.kind] && e.t > 0.02).sort((a, b) => a.t - b.t);
    play.reveal = revealAt(r);
    sound.strike(Math.min(1, (r.speed_kmh - 60) / 70));
  }
  const r = play.response, tr = r.trajectory;
  const tf = (now - play.tf) / 1000 * TEMPO;
  api.flightT = tf; // seconds since the ball was struck, as drawn
  run.pose(run.releaseT + tf);
  if (play.phase === "flight") {
    const end = tr.t[tr.t.length - 1];
    const [i, s] = sampleIndex(tr.t, Math.min(tf, end), play);
    placeBall(ball, tr, i, s);
    if (r.keeper) for (const [name, a] of Object.entries(r.keeper.bodies)) if (keeper[name]) setPose(keeper[name], a, i, s);
    if (state.trail) trail.show(tr, i, ball.position);
    while (play.events.length && play.events[0].t <= tf) SOUNDS[play.events.shift().kind]();
    if (!play.revealed && tf >= play.reveal) reveal(r);
    if (tf >= end) {
      play.phase = "done";
      play.td = now;
      api.flights.push({ ms: now - play.tf, frames: play.flightFrames || 0, latency_ms: play.latency });
      if (!play.revealed) reveal(r);
    }
  } else if (play.phase === "done" && (now - play.td) / 1000 * TEMPO > LINGER) {
    $("banner").classList.remove("show");
    const r2 = play.response;
    play = null;
    resetBall(); keeperReady(); run.pose(0);
    trail.clear();
    state.busy = false;
    $("kick").disabled = state.finished;
    $("replay").disabled = !r2.trajectory;
    if (r2.finished) showEnd(r2);
  }
}

const PANEL_TEXT = { "top-left": "top left corner", "top-centre": "top, down the middle", "top-right": "top right corner",
  "middle-left": "left side", "middle-centre": "straight down the middle", "middle-right": "right side",
  "low-left": "bottom left corner", "low-centre": "low, down the middle", "low-right": "bottom right corner" };

function reveal(r, how = "live") {
  if (how === "live") play.revealed = true;
  const b = $("banner"), g = state.config.goal, c = r.crossing, kmh = `${r.speed_kmh.toFixed(0)} km/h`;
  const wood = r.outcome === "post" ? "the post" : "the bar";
  let title, where;
  if (r.scored) {
    title = "GOAL!";
    where = `${r.outcome === "goal" ? "" : `off ${wood} and in · `}${PANEL_TEXT[r.panel] || r.panel} · ${kmh} · +${r.kick_points}`;
    if (mouth[r.panel]) { mouth[r.panel].material.opacity = 0.45; if (play) play.lit = mouth[r.panel]; }
  } else if (r.outcome === "saved") {
    title = "SAVED!";
    where = `the keeper ${r.keeper && r.keeper.dive === "read" ? "read it" : "guessed right"}: he went ${r.keeper ? r.keeper.plan : "there"} · ${kmh}`;
  } else if (r.outcome === "post" || r.outcome === "crossbar") {
    title = r.outcome === "post" ? "POST!" : "CROSSBAR!";
    where = `off ${wood}${r.then === "saved" ? " and into the keeper's arms" : r.then === "short" ? " and back out" : r.then ? ` and ${r.then}` : ""} · ${kmh}`;
  } else if (r.outcome === "wide") {
    title = "WIDE";
    where = c ? `${(Math.abs(c.x_m) - g.width / 2).toFixed(2)} m past the post · ${kmh}` : kmh;
  } else if (r.outcome === "over") {
    title = "OVER THE BAR";
    where = c ? `${(c.z_m - g.height).toFixed(2)} m too high · ${kmh}` : kmh;
  } else {
    title = r.outcome.toUpperCase();
    where = kmh;
  }
  b.className = r.scored ? "goal" : r.outcome;
  const why = r.miss ? `<small class="why">${r.miss.summary}</small>` : "";
  b.innerHTML = `${how === "replay" ? '<span class="tag">replay</span>' : ""}${title}<small>${where}</small>${why}`;
  b.classList.add("show");
  markCrossing(r);
  $("call-detail").textContent = r.miss ? r.miss.summary : "";
  $("call-detail").dataset.outcome = r.scored ? "goal" : r.outcome;
  api.calls.push({ how, kick: r.kick_number, outcome: r.outcome, scored: r.scored, text: b.textContent });
  if (how === "replay") return;
  if (r.scored || r.outcome === "post" || r.outcome === "crossbar") { api.shakes++; shake = { t0: performance.now(), size: r.scored ? 0.6 : 1 }; }
  sound.crowd(r.scored);
  updateHud(r);
}

function markCrossing(r) { // the ring where the ball crossed the goal line, the line from the aim point
  if (!r.crossing) { crossMarker.visible = missLine.visible = false; return; }
  const c = [r.crossing.x_m, -0.02, r.crossing.z_m]; // on the goal line, a little behind it (seen through the mouth)
  crossMarker.position.set(...c); crossMarker.visible = true;
  // the line from the aim point only where the flight itself got there (not off the keeper or the woodwork)
  const a = r.miss && r.miss.crossing_m ? [r.miss.aim_m[0], -0.02, r.miss.aim_m[1]] : null;
  if (a) missLine.geometry.setFromPoints([new THREE.Vector3(...a), new THREE.Vector3(...c)]);
  missLine.visible = !!a;
}

// ---------------------------------------------------------------- the replay
// The last kick again at a quarter of its speed, from in front of the goal looking at where the
// ball crosses (the keeper's dive on the same clock), on the motion the server sent; then held
// there with the outcome spelled out. document.body.dataset.replay: "replaying", then "done".
function startReplay() {
  const r = api.responses[api.responses.length - 1];
  if (!r || play || !arena) return;
  endReplay();
  const end = revealAt(r);
  replay = { r, end, t: 0, last: null, i: 0, frames: 0, held: 0, revealed: false };
  resetBall(); keeperReady(); run.pose(run.releaseT);
  trail.clear();
  crossMarker.visible = missLine.visible = false;
  const cx = r.crossing ? r.crossing.x_m : r.miss.aim_m[0], cz = r.crossing ? r.crossing.z_m : r.miss.aim_m[1];
  lookFrom({ pos: [0.45 * cx + 2.2, 6.5, 1.3], target: [0.8 * cx, 0, Math.min(cz, 1.6)], fovy: 50 });
  document.body.dataset.replay = "replaying";
  $("replay").classList.add("on");
  const b = $("banner"); b.className = "replay show"; b.innerHTML = `<span class="tag">replay</span><small>${r.miss ? r.miss.summary : ""}</small>`;
}

function replayStep(now) {
  const R = replay, r = R.r, tr = r.trajectory;
  R.frames++;
  const dt = R.last === null ? 0 : Math.min((now - R.last) / 1000 * TEMPO * SLOW, R.end / REPLAY_MIN_FRAMES);
  R.last = now;
  if (!R.revealed) {
    R.t = Math.min(R.t + dt, R.end);
    const [i, s] = sampleIndex(tr.t, R.t, R);
    placeBall(ball, tr, i, s);
    if (r.keeper) for (const [name, a] of Object.entries(r.keeper.bodies)) if (keeper[name]) setPose(keeper[name], a, i, s);
    if (state.trail) trail.show(tr, i, ball.position);
    if (R.t >= R.end) {
      R.revealed = true; R.tHold = now;
      if (r.crossing && r.scored) ball.position.set(r.crossing.x_m, 0, r.crossing.z_m);
      reveal(r, "replay");
      if (r.scored || r.outcome === "post" || r.outcome === "crossbar") { api.shakes++; shake = { t0: now, size: 0.6 }; }
    }
  } else if ((now - R.tHold) / 1000 * TEMPO > REPLAY_HOLD && ++R.held > 1) {
    api.replays.push({ kick: r.kick_number, frames: R.frames, ball: ball.position.toArray(), crossing: r.crossing });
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
  resetBall(); keeperReady(); run.pose(0);
  trail.clear();
}

// ---------------------------------------------------------------- HUD
function tallyInto(el, tally, kicks, next) {
  el.innerHTML = "";
  for (let i = 0; i < kicks; i++) {
    const d = document.createElement("span");
    d.className = "kick"; d.dataset.kick = String(i + 1); d.dataset.outcome = tally[i] || "";
    d.textContent = tally[i] ? (tally[i] === "goal" ? "✓" : "✗") : "";
    d.title = tally[i] ? `kick ${i + 1}: ${tally[i]}` : `kick ${i + 1}`;
    if (next && i === tally.length) d.classList.add("next");
    el.appendChild(d);
  }
}

function updateHud(r) {
  const before = state.kicks.length;
  $("score").textContent = r.score;
  $("kicks-left").textContent = r.kicks_left;
  $("points").textContent = r.points;
  const last = r.kicks.length ? r.kicks[r.kicks.length - 1] : null;
  $("last-outcome").textContent = last ? (last.scored ? "goal" : last.outcome) : "–";
  $("last-outcome").dataset.outcome = last ? (last.scored ? "goal" : last.outcome) : "";
  tallyInto($("tally"), r.tally, state.config.kicks, !r.finished);
  if (r.tally.length > before && r.tally.length) $("tally").children[r.tally.length - 1].classList.add("flash");
  state.kicks = r.kicks;
  state.finished = r.finished;
  const list = $("kick-list");
  list.innerHTML = "";
  for (const k of r.kicks) {
    const li = document.createElement("li");
    li.dataset.scored = String(k.scored);
    li.innerHTML = `<b>${k.scored ? "goal" : k.outcome}</b> ${k.scored ? k.panel : ""} <span>${k.speed_kmh.toFixed(0)} km/h${k.points ? ` · +${k.points}` : ""}</span>`;
    list.appendChild(li);
  }
  drawGoalChart();
  drawAim();
}

function goalProjector(canvas, pad, xr, zr) { // the goal as the kicker sees it: +x (his left) on the left
  const w = canvas.width, h = canvas.height;
  const s = Math.min((w - 2 * pad) / (xr[1] - xr[0]), (h - 2 * pad) / (zr[1] - zr[0]));
  const ox = w / 2, oz = h - pad - ((h - 2 * pad) - (zr[1] - zr[0]) * s) / 2 + zr[0] * s;
  return { toPx: (x, z) => [ox - x * s, oz - z * s], fromPx: (px, pz) => [(ox - px) / s, (oz - pz) / s], s };
}

function drawGoal(g, P, panels) {
  const cfg = state.config.goal, hw = cfg.width / 2, r = cfg.post_radius;
  const [gx0, gy0] = P.toPx(6, 0), [gx1] = P.toPx(-6, 0);
  g.fillStyle = "rgba(60,140,60,0.55)"; g.fillRect(gx0, gy0, gx1 - gx0, 6);
  if (panels) {
    g.strokeStyle = "rgba(255,255,255,0.22)"; g.lineWidth = 1; g.setLineDash([3, 3]);
    for (const x of [-hw / 3, hw / 3]) { const [a, b] = P.toPx(x, 0), [, c] = P.toPx(x, cfg.height); g.beginPath(); g.moveTo(a, b); g.lineTo(a, c); g.stroke(); }
    for (const z of [cfg.height / 3, 2 * cfg.height / 3]) { const [a, b] = P.toPx(hw, z), [c] = P.toPx(-hw, z); g.beginPath(); g.moveTo(a, b); g.lineTo(c, b); g.stroke(); }
    g.setLineDash([]);
  }
  g.fillStyle = "#f4f3ee";
  for (const x of [hw + r, -hw - r]) { const [a, b] = P.toPx(x + r, cfg.height + 2 * r), [c, d] = P.toPx(x - r, 0); g.fillRect(a, b, c - a, d - b); }
  const [a, b] = P.toPx(hw + 2 * r, cfg.height + 2 * r), [c, d] = P.toPx(-hw - 2 * r, cfg.height);
  g.fillRect(a, b, c - a, d - b);
}

const OUTCOME_COLOR = (k) => (k.scored ? "rgba(63,212,122,0.95)" : k.outcome === "saved" ? "rgba(255,140,143,0.95)" : "rgba(255,200,61,0.95)");

function drawAim() {
  if (!state.config) return;
  const c = $("aim"), g = c.getContext("2d"), L = state.config.limits;
  g.clearRect(0, 0, c.width, c.height);
  const P = goalProjector(c, 5, L.aim_x_m, L.aim_z_m);
  drawGoal(g, P, true);
  const [kx0, kz0] = P.toPx(0.25, 1.88), [kx1, kz1] = P.toPx(-0.25, 0); // the keeper, standing
  g.fillStyle = "rgba(255,200,61,0.25)"; g.fillRect(kx0, kz0, kx1 - kx0, kz1 - kz0);
  for (const k of state.kicks) {
    if (k.x_m === null) continue;
    const [px, pz] = P.toPx(k.x_m, k.z_m);
    g.beginPath(); g.arc(px, pz, 3, 0, 2 * Math.PI); g.fillStyle = OUTCOME_COLOR(k); g.fill();
  }
  const last = api.responses[api.responses.length - 1];
  if (last && last.miss && last.miss.crossing_m) { // the last kick: from its aim point to where it crossed
    const [mx, mz] = P.toPx(...last.miss.aim_m), [cx, cz] = P.toPx(...last.miss.crossing_m);
    g.strokeStyle = "#36e0ff"; g.lineWidth = 1.5; g.setLineDash([3, 2]); g.beginPath(); g.moveTo(mx, mz); g.lineTo(cx, cz); g.stroke(); g.setLineDash([]);
    g.beginPath(); g.arc(cx, cz, Math.max(3, 0.11 * P.s), 0, 2 * Math.PI); g.fillStyle = "rgba(54,224,255,0.85)"; g.fill();
    c.dataset.crossing = `${cx.toFixed(1)},${cz.toFixed(1)}`;
  } else delete c.dataset.crossing;
  const [ax, az] = P.toPx(state.aim.x, state.aim.z);
  g.strokeStyle = "#ff5a36"; g.lineWidth = 2;
  g.beginPath(); g.arc(ax, az, Math.max(3, 0.11 * P.s), 0, 2 * Math.PI); g.stroke();
  g.beginPath(); g.moveTo(ax - 10, az); g.lineTo(ax + 10, az); g.moveTo(ax, az - 10); g.lineTo(ax, az + 10); g.stroke();
  const side = Math.abs(state.aim.x) < 0.05 ? "centre" : `${Math.abs(state.aim.x).toFixed(2)} m ${state.aim.x > 0 ? "left" : "right"}`;
  $("aim-text").textContent = `${side}, ${state.aim.z.toFixed(2)} m high`;
}

function drawGoalChart() {
  const c = $("goal-chart"), g = c.getContext("2d");
  g.clearRect(0, 0, c.width, c.height);
  const P = goalProjector(c, 4, [-4.5, 4.5], [0, 3.0]);
  drawGoal(g, P, false);
  let n = 0;
  const placed = [], R = 5;
  state.kicks.forEach((k) => { // a small dot where it crossed, its number in a disc moved off others' numbers
    if (k.x_m === null) return;
    n++;
    const [px, pz] = P.toPx(k.x_m, k.z_m);
    let at = [px, pz];
    for (const [dx, dz] of LABEL_SPOTS) {
      const q = [Math.max(R, Math.min(c.width - R, px + dx * R)), Math.max(R, Math.min(c.height - R, pz + dz * R))];
      if (placed.every((o) => Math.hypot(o[0] - q[0], o[1] - q[1]) >= 2 * R)) { at = q; break; }
    }
    placed.push(at);
    g.fillStyle = g.strokeStyle = OUTCOME_COLOR(k);
    if (at[0] !== px || at[1] !== pz) { g.lineWidth = 1; g.beginPath(); g.moveTo(px, pz); g.lineTo(at[0], at[1]); g.stroke(); }
    g.beginPath(); g.arc(px, pz, 1.8, 0, 2 * Math.PI); g.fill();
    g.beginPath(); g.arc(at[0], at[1], R - 0.5, 0, 2 * Math.PI); g.fill();
    g.fillStyle = "#0b1429"; g.font = "bold 8px sans-serif"; g.textAlign = "center"; g.textBaseline = "middle"; g.fillText(String(k.number), at[0], at[1] + 0.5);
  });
  c.dataset.count = String(n);
  c.dataset.labels = JSON.stringify(placed.map((q) => q.map((v) => Math.round(v * 10) / 10)));
}

// label places around a dot, in units of a label's radius: on it, then rings of 8, 16, 24 spots
const LABEL_SPOTS = [[0, 0], ...[1, 2, 3].flatMap((ring) => Array.from({ length: 8 * ring }, (_, k) => {
  const a = (k / (8 * ring)) * 2 * Math.PI; return [Math.cos(a) * 2 * ring, Math.sin(a) * 2 * ring];
}))];

// ---------------------------------------------------------------- controls
function setControl(name, value) {
  const L = state.config.limits, key = { speed: "speed_kmh", topspin: "topspin_rps", sidespin: "sidespin_rps" }[name];
  state[name] = Math.max(L[key][0], Math.min(L[key][1], Math.round(value * 2) / 2));
  $(name).value = String(state[name]);
  const v = state[name];
  clearField(name);
  $("speed-text").textContent = `${state.speed.toFixed(0)} km/h`;
  $("topspin-text").textContent = state.topspin === 0 ? "none" : `${Math.abs(state.topspin).toFixed(1)} rev/s ${state.topspin > 0 ? "top" : "back"}`;
  $("sidespin-text").textContent = state.sidespin === 0 ? "none" : `${Math.abs(state.sidespin).toFixed(1)} rev/s ${state.sidespin > 0 ? "to the left" : "to the right"}`;
  return v;
}

function clampAim() {
  const L = state.config.limits;
  state.aim.x = round(Math.max(L.aim_x_m[0], Math.min(L.aim_x_m[1], state.aim.x)), 2);
  state.aim.z = round(Math.max(L.aim_z_m[0], Math.min(L.aim_z_m[1], state.aim.z)), 2);
  clearField("aim");
  drawAim();
}

// ---------------------------------------------------------------- screens
async function loadScores(table, highlight) {
  fillScores(table, await request("GET", "/api/penalties/scores"), highlight, "No shoot-outs yet: be the first.",
    (r) => [r.rank, r.name, `${r.goals}/${r.kicks}`, r.points, r.tally.map((o) => (o === "goal" ? "●" : "○")).join(""), r.difficulty],
    (i) => (i === 4 ? "tally" : ""));
}

async function startShootout(ev) {
  if (ev) ev.preventDefault();
  const again = !$("end").classList.contains("hidden") || (ev === undefined && state.shootout);
  const { name, difficulty } = again ? nextChoice()
    : { name: $("name").value.trim() || "Player", difficulty: document.querySelector("input[name=difficulty]:checked").value };
  localStorage.setItem("ballthrow.name", name);
  try {
    const s = await request("POST", "/api/penalties", { name, difficulty });
    state.shootout = s.shootout; state.finished = false; state.kicks = [];
    api.responses.length = 0;
    endReplay(); crossMarker.visible = missLine.visible = false; $("replay").disabled = true; $("call-detail").textContent = "";
    $("who").textContent = `${s.name} · ${s.difficulty}`;
    updateHud({ ...s });
    $("start").classList.add("hidden"); $("end").classList.add("hidden");
    $("kick").disabled = false;
    if (document.activeElement) document.activeElement.blur();
  } catch (e) { showError(e.message); }
}

function showEnd(r) {
  $("end-title").textContent = r.score === 5 ? "Perfect: five out of five!" : r.score >= 4 ? "Ice cold!" : r.score >= 3 ? "Well taken" : "Shoot-out over";
  $("end-summary").textContent = `${r.name}: ${r.score} of 5 · ${r.points} points · ${r.difficulty}`;
  tallyInto($("end-tally"), r.tally, state.config.kicks, false);
  const P = state.config.points, ks = r.kicks;
  const top = ks.filter((k) => k.scored && k.panel && k.panel.startsWith("top-") && k.panel !== "top-middle").length;
  const low = ks.filter((k) => k.scored && (k.panel === "low-left" || k.panel === "low-right")).length;
  const perfect = r.score === state.config.kicks ? 1 : 0;
  fillEnd([["goals", r.score, P.goal, r.score * P.goal], ["in a top corner", top, P.top_corner, top * P.top_corner],
    ["in a low corner", low, P.low_corner, low * P.low_corner], ["five out of five", perfect, P.perfect, perfect * P.perfect]],
    r.points, { what: "shoot-out", points: state.config.kicks * (P.goal + P.top_corner) + P.perfect }, r.name, r.difficulty);
  $("end").classList.remove("hidden");
  loadScores("end-scores", r.score_id);
}

// ---------------------------------------------------------------- input
function onKey(e) {
  const typing = e.target && (e.target.tagName === "INPUT" && e.target.type !== "range");
  if (!$("start").classList.contains("hidden")) {
    if (e.key === "Enter" && !$("start-form").contains(e.target)) { e.preventDefault(); startShootout(); }
    return;
  }
  if (!$("end").classList.contains("hidden")) { // Enter plays again (in the name field too); Space, outside it
    if (e.key === "Enter" || (e.key === " " && e.target !== $("end-name"))) { e.preventDefault(); startShootout(); }
    return;
  }
  if (typing && e.key !== "Enter") return;
  const big = e.shiftKey ? 3 : 1, a = 0.1 * big;
  switch (e.key) {
    case "ArrowLeft": state.aim.x += a; clampAim(); break; // the kicker's left is +x
    case "ArrowRight": state.aim.x -= a; clampAim(); break;
    case "ArrowUp": state.aim.z += a; clampAim(); break;
    case "ArrowDown": state.aim.z -= a; clampAim(); break;
    case "w": case "W": setControl("speed", state.speed + 5 * big); break;
    case "s": case "S": setControl("speed", state.speed - 5 * big); break;
    case "a": case "A": setControl("sidespin", state.sidespin + big); break;
    case "d": case "D": setControl("sidespin", state.sidespin - big); break;
    case "r": case "R": setControl("topspin", state.topspin + big); break;
    case "f": case "F": setControl("topspin", state.topspin - big); break;
    case " ": case "Enter": takeKick(); if (e.target && e.target.blur) e.target.blur(); break;
    case "1": setCamera("shootout"); break;
    case "2": setCamera("keeper"); break;
    case "3": setCamera("side"); break;
    case "4": setCamera("broadcast"); break;
    case "t": case "T": toggleTrail(); break;
    case "m": case "M": toggleMute(); break;
    case "p": case "P": setPaused(pausedAt === null); break;
    case "v": case "V": if (replay) endReplay(); else startReplay(); break;
    default: return;
  }
  e.preventDefault();
}


async function main() {
  const cfg = state.config = await request("GET", "/api/penalties/config");
  const L = cfg.limits;
  for (const [name, key] of [["speed", "speed_kmh"], ["topspin", "topspin_rps"], ["sidespin", "sidespin_rps"]]) {
    const el = $(name); el.min = String(L[key][0]); el.max = String(L[key][1]);
    el.addEventListener("input", () => setControl(name, Number(el.value)));
    el.addEventListener("change", () => el.blur());
  }
  setControl("speed", cfg.defaults.speed_kmh); setControl("topspin", cfg.defaults.topspin_rps); setControl("sidespin", cfg.defaults.sidespin_rps);
  state.aim = { x: cfg.defaults.aim_x_m, z: cfg.defaults.aim_z_m };
  difficultyChoices(cfg.difficulties);
  difficultyChoices(cfg.difficulties, "end-difficulty", "end-difficulty", true);
  $("rules").textContent = cfg.rules;
  $("name").value = localStorage.getItem("ballthrow.name") || "";
  await loadScene();
  updateHud({ score: 0, kicks_left: cfg.kicks, points: 0, tally: [], kicks: [], finished: false });
  $("aim").addEventListener("click", (e) => {
    const c = $("aim"), r = c.getBoundingClientRect();
    const P = goalProjector(c, 5, L.aim_x_m, L.aim_z_m);
    const [x, z] = P.fromPx((e.clientX - r.left) * c.width / r.width, (e.clientY - r.top) * c.height / r.height);
    state.aim = { x: round(x, 1), z: round(z, 1) }; clampAim();
  });
  $("replay").addEventListener("click", () => { if (replay) endReplay(); else startReplay(); $("replay").blur(); });
  $("replay").disabled = true;
  ({ toggleTrail, toggleMute } = wireGame({
    state, start: startShootout, go: takeKick, goButton: "kick", setCamera, onKey,
    trail: (on) => { if (!on) trail.clear(); },
  }));
  await Promise.all([loadScores("scores"), linkPages()]);
  requestAnimationFrame(frame);
  api.ready = true;
  $("name").focus();
}

main().catch((e) => { showError(`could not start: ${e.message}`); console.error(e); });
