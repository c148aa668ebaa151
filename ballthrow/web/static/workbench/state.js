// The page's URL carries the parameters (ballthrow/web/workbench/links.py writes the same):
// preset=NAME, then KEY=TEXT for each field that differs from the preset (a vector once per
// component; KEY= for a key the preset has and the pitch leaves out), then the page's own
// settings: ensemble=N, plot.*, view.*.
export const SETTINGS = {
  curves: { key: "plot.curves", def: ["position", "velocity", "spin"], list: true },
  norms: { key: "plot.norms", def: false },
  events: { key: "plot.events", def: true },
  field: { key: "plot.field", def: true },
  width: { key: "plot.width", def: 1.8, num: [0.5, 5] },
  keep: { key: "plot.overlays", def: 10, num: [1, 30] },
  trail: { key: "view.trail", def: true },
  speed: { key: "view.speed", def: 0, num: [0, 50] }, // 0: the scene's own slow motion
};
const PAGE_KEYS = new Set(["preset", "ensemble", ...Object.values(SETTINGS).map((s) => s.key)]);

export function encode(preset, base, texts, ensemble, settings) {
  const q = new URLSearchParams();
  q.append("preset", preset);
  const keys = [...new Set([...Object.keys(texts), ...Object.keys(base)])].sort();
  for (const k of keys) {
    const mine = texts[k], theirs = base[k];
    if (JSON.stringify(mine) === JSON.stringify(theirs)) continue;
    if (mine === undefined) q.append(k, "");
    else if (Array.isArray(mine)) (mine.length ? mine : [""]).forEach((t) => q.append(k, t));
    else q.append(k, mine);
  }
  if (ensemble) q.append("ensemble", String(ensemble));
  for (const [name, s] of Object.entries(SETTINGS)) {
    const v = settings[name];
    if (JSON.stringify(v) !== JSON.stringify(s.def)) q.append(s.key, s.list ? v.join(",") : typeof v === "boolean" ? (v ? "1" : "0") : String(v));
  }
  return q.toString();
}

// -> {preset, texts (the preset's with the URL's on top), ensemble, settings, given}
export function decode(search, presets, kinds, fallback) {
  const q = new URLSearchParams(search);
  const given = [...q.keys()].length > 0;
  const name = q.has("preset") ? q.get("preset") : fallback;
  const preset = presets.find((p) => p.name === name);
  const texts = structuredClone(preset ? preset.texts : {});
  for (const k of new Set(q.keys())) {
    if (PAGE_KEYS.has(k)) continue;
    const all = q.getAll(k), listy = ["vector", "vector2", "names"].includes(kinds[k]);
    if (all.length === 1 && all[0] === "") delete texts[k];
    else texts[k] = listy ? all : all[all.length - 1];
  }
  const settings = {};
  for (const [n, s] of Object.entries(SETTINGS)) {
    const raw = q.get(s.key);
    if (raw === null) { settings[n] = structuredClone(s.def); continue; }
    if (s.list) settings[n] = raw.split(",").filter(Boolean);
    else if (typeof s.def === "boolean") settings[n] = raw === "1" || raw === "true";
    else { const x = Number(raw); settings[n] = Number.isFinite(x) ? Math.min(s.num[1], Math.max(s.num[0], x)) : s.def; }
  }
  const ens = parseInt(q.get("ensemble") || "0", 10);
  return { preset: preset ? name : "", unknownPreset: name && !preset ? name : null, texts, ensemble: Number.isFinite(ens) ? ens : 0, settings, given };
}
