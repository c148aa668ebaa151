// The BallThrow workbench: the paper's program on one page. Parameters on the left (every
// pitch-file key), the run's time curves, projections, animation and numbers on the right.
// Every number shown is the server's (the same code as `ballthrow simulate`); the page draws.
// window.workbench exposes the state for tests and the README's screenshot.
import { Form } from "./form.js";
import { Figures } from "./figures.js";
import { View3D } from "./anim.js";
import { encode, decode } from "./state.js";
import { saveBlob } from "./plot.js";
import { numbers } from "./numbers.js";
import { Randomness } from "./randomness.js";
import { request } from "/static/common/page.js";

const $ = (id) => document.getElementById(id);
const PALETTE = ["#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#2ca02c", "#d62728"];
const SPEEDS = [0.01, 0.02, 0.05, 0.1, 0.125, 0.25, 0.5, 1, 2, 5, 10, 20];
const LOW = new URLSearchParams(location.search).get("quality") === "low";

const state = { config: null, preset: "", runs: [], current: null, settings: null, busy: false, pending: false, n: 0, si: null, note: "" };
const wb = window.workbench = { ready: false, state, errors: [], runs: () => state.runs, current: () => state.current };

function status(text, kind = "") {
  const s = $("status");
  s.textContent = text;
  s.className = kind;
}

function banner(text) {
  const b = $("banner");
  b.textContent = text;
  b.hidden = !text;
  clearTimeout(banner.timer);
  if (text) banner.timer = setTimeout(() => { b.hidden = true; }, 8000);
}

function failed(e, what) {
  wb.errors.push({ field: e.field ?? null, error: e.message, status: e.status ?? null });
  if (e.field === "ensemble" && /nothing random/.test(e.message)) { // not a mistake: a choice to offer
    offer("fan");
    status("no fan: this pitch has nothing random; pick a randomness above", "error");
    return;
  }
  $("ens-n").classList.toggle("invalid", e.field === "ensemble");
  const marked = e.field && e.field !== "ensemble" && form.mark(e.field, e.message);
  if (!marked) banner(e.message);
  status(`${what}: ${e.message}`, "error");
}

// ------------------------------------------------------------------ settings and the URL
function readSettings() {
  const s = state.settings;
  s.curves = [...document.querySelectorAll("#set-curves input:checked")].map((i) => i.value);
  s.norms = $("set-norms").checked; s.events = $("set-events").checked; s.field = $("set-field").checked;
  s.width = Math.min(5, Math.max(0.5, Number($("set-width").value) || 1.8));
  s.keep = Math.min(30, Math.max(1, Math.round(Number($("set-keep").value) || 10)));
  s.trail = $("trail").checked;
  s.speed = Number($("speed").value);
}

function showSettings() {
  const s = state.settings;
  document.querySelectorAll("#set-curves input").forEach((i) => { i.checked = s.curves.includes(i.value); });
  $("set-norms").checked = s.norms; $("set-events").checked = s.events; $("set-field").checked = s.field;
  $("set-width").value = s.width; $("set-keep").value = s.keep; $("trail").checked = s.trail;
}

function ensemble() { return $("ens-on").checked ? Math.round(Number($("ens-n").value)) : 0; }

function updateURL() { // the run shown (a link opens on the same run), with the plot parameters
  const cur = state.current;
  if (!cur) return;
  const base = state.config.presets.find((p) => p.name === cur.preset)?.texts || {};
  const q = encode(cur.preset, base, cur.texts, cur.ensemble, state.settings);
  history.replaceState(null, "", `${location.pathname}?${q}`);
}

// ------------------------------------------------------------------ runs
function label(texts, before) {
  if (!before) return state.preset || texts.name || "run";
  const keys = [...new Set([...Object.keys(texts), ...Object.keys(before)])].filter((k) => JSON.stringify(texts[k]) !== JSON.stringify(before[k]));
  if (!keys.length) return "the same again";
  const show = (v) => (v === undefined ? "default" : Array.isArray(v) ? v.join(", ") : v);
  return keys.slice(0, 2).map((k) => `${k.split(".").pop()} ${show(texts[k])}`).join("; ") + (keys.length > 2 ? ` (+${keys.length - 2})` : "");
}

async function run() {
  if (state.busy) { state.pending = true; return; }
  state.busy = true;
  document.body.classList.add("busy");
  const texts = form.texts(), n = ensemble(), note = state.note;
  state.note = "";
  status(n ? `running ${n + 1} simulations …` : "running …", "busy");
  const started = performance.now();
  try {
    const result = await request("POST", "/api/workbench/run", { pitch: texts, ensemble: n });
    form.clearErrors();
    $("ens-n").classList.remove("invalid");
    banner("");
    state.n += 1;
    const r = { id: state.n, texts, result, preset: state.preset, ensemble: n, color: PALETTE[(state.n - 1) % PALETTE.length], label: `#${state.n} ${label(texts, state.current?.texts)}` };
    state.runs.push(r);
    while (state.runs.length > state.settings.keep + 1) state.runs.shift();
    state.current = r;
    form.showSI(result.si, result.model);
    state.si = result.si;
    rand.show(result.randomness, result.seed);
    offer(null);
    await redraw(true);
    updateURL();
    const ms = performance.now() - started;
    const what = result.ensemble ? result.ensemble.label : `seed ${result.seed}`;
    status(`${note ? note + " · " : ""}ran ${result.name}: ${result.columns.t.length - 1} steps, ${what} · ${(result.seconds * 1000).toFixed(0)} ms of physics, ${ms.toFixed(0)} ms in all`, "ok");
  } catch (e) {
    failed(e, "not run");
  } finally {
    state.busy = false;
    document.body.classList.remove("busy");
    wb.ready = true;
    if (state.pending) { state.pending = false; run(); }
  }
}

async function redraw(restart = false) {
  const cur = state.current;
  figures.draw(state.runs, cur, state.settings);
  numbers(cur, state.runs, { remove: removeRun });
  if (!cur) return;
  $("run-name").textContent = `${cur.result.name} · ${cur.result.scene} scene · ${cur.result.model} model`;
  const fan = cur.result.ensemble?.label || ""; // a fan says it is one: on the plots, the animation, the result
  document.querySelectorAll(".fan-label").forEach((el) => { el.textContent = fan; el.title = fan; });
  if (restart) {
    await view.show(cur, state.runs.filter((r) => r !== cur));
    fillCameras();
    view.speed = state.settings.speed || 1 / cur.result.slowmo;
    fillSpeeds();
    view.play(true);
    const note = view.scale > 1.01 ? `ball drawn ×${view.scale.toFixed(0)}` : "";
    $("ball-note").textContent = note;
  }
}

function removeRun(id) {
  state.runs = state.runs.filter((r) => r.id !== id || r === state.current);
  redraw(true);
}

function clearRuns() {
  state.runs = state.current ? [state.current] : [];
  redraw(true);
  status("cleared the earlier runs", "ok");
}

// ------------------------------------------------------------------ randomness and seeds
async function fresh() { // what is random in the pitch as the fields are now (not as of the last check)
  try {
    const out = await request("POST", "/api/workbench/check", { pitch: form.texts() });
    rand.show(out.randomness, out.si["sim.seed"]);
    return out.randomness;
  } catch { return rand.now; }
}

// the seed only matters where something is random; the release scatter only in a fan
async function reseed(same) {
  const r = await fresh();
  if (!r || !r.random) { // Same seed still runs (it is "run again"); New seed has nothing to change
    if (same) await run();
    offer("seed");
    status(`nothing random to reseed: this pitch has no release scatter and no gusts${same ? ", so it ran the same again" : ""}; pick a randomness above`, "error");
    return;
  }
  const seedNow = () => form.texts()["sim.seed"] || String(state.si?.["sim.seed"] ?? 0); // an empty field: the default's
  const before = seedNow();
  if (!same) form.set("sim.seed", String(Math.floor(Math.random() * 2 ** 31)));
  const seed = seedNow();
  let note = same ? `seed ${seed} again: the same draws, the same paths` : `new seed ${seed} (was ${before}): new draws of ${r.text}`;
  if (!r.single && !ensemble()) { $("ens-on").checked = true; note += `; the release scatter shows in a fan: fan of ${ensemble()} turned on`; }
  state.note = note;
  await run();
}

const newSeed = () => reseed(false);

// a noiseless pitch: one click gives it the game's release scatter or the paper's gusts and runs the fan
function offer(why) {
  const box = $("rand-offer");
  if (!why) { box.hidden = true; return; }
  const lv = rand.gustLevel(), scat = rand.level_(rand.level === "custom" ? null : rand.level);
  const first = rand.prefers(state.si);
  box.querySelector(".otext").textContent = why === "fan"
    ? "This pitch has nothing random: every member of a fan would be the same run. Run the fan with:"
    : "Nothing random to reseed: the seed only drives the release scatter and the gusts. Give it:";
  const bs = box.querySelector('[data-offer="scatter"]'), bg = box.querySelector('[data-offer="gusts"]');
  bs.textContent = `the game's release scatter '${scat.name}'`;
  bs.title = `[scatter] = ${Object.values(scat.scatter).filter(Boolean).join(", ")} (ballthrow play's '${scat.name}' level)`;
  bg.textContent = `${first === "gusts" ? "the paper's" : "the game's"} gusts '${lv.name}' (γ = ${lv.gusts} ${rand.unit()})`;
  bg.title = `model.noise = ${lv.gusts} ${rand.unit()}`;
  bs.classList.toggle("primary", first === "scatter");
  bg.classList.toggle("primary", first === "gusts");
  box.insertBefore(first === "gusts" ? bg : bs, box.querySelector(".otext").nextSibling);
  box.hidden = false;
}

function take(kind) {
  offer(null);
  if (kind === "close") return;
  const level = kind === "gusts" ? rand.gustLevel().name : rand.level_(rand.level === "custom" ? null : rand.level).name;
  rand.level = level;
  rand.apply(kind, level);
  $("ens-on").checked = true;
  state.note = `${kind === "gusts" ? "gusts" : "release scatter"} '${level}' on`;
  run();
}

function randRun({ mode }) {
  if (mode && MODE_SCATTER.has(mode) && !ensemble()) { $("ens-on").checked = true; state.note = `the release scatter shows in a fan: fan of ${ensemble()} turned on`; }
  changed();
  run();
}
const MODE_SCATTER = new Set(["scatter", "both"]);

// ------------------------------------------------------------------ live checks
let checkTimer = null, checkSeq = 0;
function changed() { // the URL follows the runs (and the link button), not every keystroke
  clearTimeout(checkTimer);
  checkTimer = setTimeout(async () => {
    const seq = ++checkSeq;
    try {
      const out = await request("POST", "/api/workbench/check", { pitch: form.texts() });
      if (seq !== checkSeq) return;
      state.si = out.si;
      form.showSI(out.si, out.si["model.name"]);
      rand.show(out.randomness, out.si["sim.seed"]);
      form.clearErrors();
      kSteps();
    } catch (e) {
      if (seq === checkSeq && e.field) form.mark(e.field, e.message, { focus: false });
    }
  }, 350);
}

function kSteps() { // K = t_max / h, beside h (typing K sets h)
  const k = $("k-steps");
  if (k && state.si && document.activeElement !== k) k.value = state.si.derived.steps;
}

// ------------------------------------------------------------------ copy out
function filename(res, fallback) {
  const m = /filename="([^"]+)"/.exec(res.headers.get("Content-Disposition") || "");
  return m ? m[1] : fallback;
}

async function download(kind) {
  try {
    const res = await request("POST", `/api/workbench/${kind}`, { pitch: form.texts() }, true);
    saveBlob(await res.blob(), filename(res, `pitch.${kind}`));
    form.clearErrors();
    status(`downloaded ${filename(res, kind)}`, "ok");
  } catch (e) {
    failed(e, `no ${kind.toUpperCase()}`);
  }
}

async function openToml(file) {
  try {
    const { texts } = await request("POST", "/api/workbench/import", { toml: await file.text() });
    state.preset = "";
    $("preset").value = "";
    form.setTexts(texts);
    state.runs = [];
    await run();
  } catch (e) {
    failed(e, `cannot open ${file.name}`);
  }
}

// ------------------------------------------------------------------ the animation's controls
function fillCameras() {
  const sel = $("camera"), now = sel.value || "fit";
  sel.innerHTML = "";
  for (const c of view.cameras()) { const o = document.createElement("option"); o.value = c; o.textContent = c === "fit" ? "fit the path" : c; sel.appendChild(o); }
  sel.value = view.cameras().includes(now) ? now : "fit";
  if (sel.value !== "fit") view.setCamera(sel.value);
}

function fillSpeeds() {
  const sel = $("speed"), scene = 1 / (state.current?.result.slowmo || 1);
  sel.innerHTML = "";
  const o = document.createElement("option"); o.value = "0"; o.textContent = `×${+scene.toPrecision(3)} (the scene's)`; sel.appendChild(o);
  for (const s of SPEEDS) { const e = document.createElement("option"); e.value = String(s); e.textContent = `×${s}`; sel.appendChild(e); }
  sel.value = String(state.settings.speed || 0);
}

function onTime(t, p) {
  figures.setTime(t, p);
  const d = view.duration() || 1;
  if (document.activeElement !== $("scrub")) $("scrub").value = String(Math.round((t / d) * 1000));
  $("tlabel").textContent = `t = ${t.toFixed(d < 2 ? 3 : 2)} / ${d.toFixed(d < 2 ? 3 : 2)} s`;
  $("play").textContent = view.playing ? "❚❚" : "▶";
}

// ------------------------------------------------------------------ start
let form, figures, view, rand;

async function start() {
  const config = await request("GET", "/api/workbench/config");
  state.config = config;
  const kinds = {};
  for (const g of config.groups) for (const f of g.fields) kinds[f.key] = f.kind;
  form = new Form($("form"), config.groups, { onChange: changed, onSubmit: run });
  wb.form = form;
  rand = new Randomness(config.randomness, form, { onChange: changed, onRun: randRun });
  wb.randomness = rand;
  const h = form.fields["sim.timestep"];
  if (h) {
    const k = document.createElement("span");
    k.className = "ksteps";
    k.innerHTML = `K <input id="k-steps" type="number" min="1" step="1" title="steps: K = t_max / h (typing K sets h)" aria-label="K steps">`;
    h.root.querySelector(".inputs").appendChild(k);
    k.querySelector("input").addEventListener("input", (e) => {
      const K = Math.round(Number(e.target.value)), tmax = state.si?.["sim.duration"] ?? 1;
      if (K >= 1) { form.set("sim.timestep", `${+(tmax / K).toPrecision(12)} s`); changed(); }
    });
  }
  document.querySelectorAll(".card h2 small").forEach((el) => { el.title = el.textContent; }); // cut to one line: all of it on hover
  const sel = $("preset");
  const none = document.createElement("option"); none.value = ""; none.textContent = "(none: the defaults)"; sel.appendChild(none);
  for (const [gid, title] of config.preset_groups) {
    const og = document.createElement("optgroup"); og.label = title;
    for (const p of config.presets.filter((x) => x.group === gid)) { const o = document.createElement("option"); o.value = p.name; o.textContent = p.name; o.title = p.description; og.appendChild(o); }
    if (og.children.length) sel.appendChild(og);
  }
  const d = decode(location.search, config.presets, kinds, config.default_preset);
  state.preset = d.preset; state.settings = d.settings;
  sel.value = d.preset;
  form.setTexts(d.texts);
  if (d.ensemble) { $("ens-on").checked = true; $("ens-n").value = d.ensemble; }
  showSettings();
  figures = new Figures($("time-plots"), $("proj-plots"), { onPick: (t) => { view.play(false); view.setTime(t); }, filename: () => state.current?.result.name || "run" });
  view = new View3D($("view3d"), { low: LOW, onTime });
  view.trail = state.settings.trail;
  wb.figures = figures; wb.view = view;
  fillSpeeds();
  if (d.unknownPreset) banner(`unknown preset ${JSON.stringify(d.unknownPreset)}: starting from the defaults`);

  sel.addEventListener("change", () => {
    const p = config.presets.find((x) => x.name === sel.value);
    state.preset = sel.value;
    form.setTexts(p ? p.texts : {});
    state.runs = []; state.current = null; // new parameters: a clean slate (the paper's "clear and re-run")
    run();
  });
  $("run").addEventListener("click", run);
  $("again").addEventListener("click", () => reseed(true));
  document.querySelectorAll("#rand-offer button").forEach((b) => b.addEventListener("click", () => take(b.dataset.offer)));
  $("ens-on").addEventListener("change", (e) => { if (e.target.checked && rand.now && !rand.now.random) offer("fan"); else if (!e.target.checked) offer(null); });
  $("newseed").addEventListener("click", newSeed);
  $("clear").addEventListener("click", clearRuns);
  $("ens-n").addEventListener("input", () => $("ens-n").classList.remove("invalid"));
  $("dl-toml").addEventListener("click", () => download("toml"));
  $("dl-csv").addEventListener("click", () => download("csv"));
  $("copy-link").addEventListener("click", async () => {
    updateURL();
    try { await navigator.clipboard.writeText(location.href); status("link copied: it reproduces this run", "ok"); }
    catch { status(`the link: ${location.href}`, "ok"); }
  });
  $("open-toml").addEventListener("click", () => $("toml-file").click());
  $("toml-file").addEventListener("change", (e) => { if (e.target.files[0]) openToml(e.target.files[0]); e.target.value = ""; });
  document.querySelectorAll("#plot-params input").forEach((i) => i.addEventListener("change", () => { readSettings(); redraw(false); updateURL(); }));
  $("play").addEventListener("click", () => view.play());
  $("scrub").addEventListener("input", (e) => { view.play(false); view.setTime((Number(e.target.value) / 1000) * view.duration()); });
  $("speed").addEventListener("change", () => { readSettings(); view.speed = state.settings.speed || 1 / (state.current?.result.slowmo || 1); updateURL(); });
  $("trail").addEventListener("change", () => { readSettings(); view.trail = state.settings.trail; view.setTime(view.t); updateURL(); });
  $("loop").addEventListener("change", (e) => { view.loop = e.target.checked; });
  $("camera").addEventListener("change", (e) => view.setCamera(e.target.value));
  $("png3d").addEventListener("click", () => $("view3d").toBlob((b) => saveBlob(b, `${state.current?.result.name || "run"}-3d.png`)));
  document.addEventListener("keydown", (e) => {
    if (e.target.closest("input, select, textarea, button") || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === " ") { e.preventDefault(); view.play(); }
    else if (e.key === "Enter") run();
    else if (e.key === "t" || e.key === "T") { $("trail").checked = !$("trail").checked; $("trail").dispatchEvent(new Event("change")); }
    else if (e.key === "c" || e.key === "C") clearRuns();
    else if (e.key === "n" || e.key === "N") newSeed();
  });
  await run();
  changed();
}

start().catch((e) => { wb.ready = true; wb.errors.push({ error: String(e) }); banner(`the workbench could not start: ${e.message}`); });
