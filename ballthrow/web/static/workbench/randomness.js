// The Randomness control at the top of the workbench: off / release scatter / gusts / both, at
// one of the pitcher game's levels (calm, normal, windy: the server's config, from
// ballthrow/game/difficulty.py), and the gusts' strength. It writes the pitch's own fields
// ([scatter] speed, direction, spin; model.noise), so the TOML, the CSV and the link carry it,
// and it shows what the server says is random in the pitch after every check and run.
const $ = (id) => document.getElementById(id);
const SCATTER = ["scatter.speed", "scatter.direction", "scatter.spin", "scatter.position"];
const MODES = { off: [false, false], scatter: [true, false], gusts: [false, true], both: [true, true] };

export class Randomness {
  constructor(cfg, form, { onChange, onRun }) {
    this.levels = cfg.levels;
    this.form = form;
    this.onChange = onChange;
    this.now = null; // the server's description of the pitch's randomness
    const sel = $("rand-level");
    for (const lv of this.levels) {
      const o = document.createElement("option");
      o.value = lv.name; o.textContent = lv.name; o.title = lv.description;
      sel.appendChild(o);
    }
    const custom = document.createElement("option");
    custom.value = "custom"; custom.textContent = "custom"; custom.disabled = true;
    sel.appendChild(custom);
    sel.value = cfg.default;
    this.level = cfg.default;
    $("rand-mode").addEventListener("change", (e) => { this.apply(e.target.value, this.level); onRun({ mode: e.target.value }); });
    sel.addEventListener("change", (e) => {
      this.level = e.target.value;
      const mode = $("rand-mode").value;
      if (mode !== "off" && mode !== "custom") { this.apply(mode, this.level); onRun({ mode }); }
    });
    const g = $("rand-gamma");
    g.addEventListener("input", () => {
      const v = g.value.trim();
      this.form.set("model.noise", v === "" ? "" : /[a-z]/i.test(v) ? v : `${v} ${this.unit()}`);
      this.fitGamma();
      onChange();
    });
    g.addEventListener("keydown", (e) => { if (e.key === "Enter") { e.preventDefault(); onRun({}); } });
  }

  level_(name) { return this.levels.find((l) => l.name === name) || this.levels.find((l) => l.gusts > 0); }

  // the unit model.noise is read in (N s^1/2 with Wiener scaling, N with the paper's or band noise)
  unit() { const f = this.form.fields["model.noise"]; return f?.unitEl?.textContent || "N*s^(1/2)"; }

  // write the mode at a level into the pitch's fields
  apply(mode, levelName) {
    const [scatter, gusts] = MODES[mode] || [false, false];
    const lv = this.level_(levelName);
    for (const k of SCATTER) this.form.set(k, scatter ? lv.scatter[k] || "" : "");
    const gl = lv.gusts > 0 ? lv : this.gustLevel(); // the calm level has no gusts: gusts means some
    this.form.set("model.noise", gusts ? `${gl.gusts} ${this.unit()}` : "");
    this.syncGamma();
  }

  // a noiseless pitch: which randomness to offer first (the paper's own gusts on a paper pitch,
  // the game's release scatter on any other)
  prefers(si) { return si && si["model.name"] === "paper" && si["model.noise_scaling"] === "paper" ? "gusts" : "scatter"; }

  gustLevel() { const lv = this.level_(this.level); return lv.gusts > 0 ? lv : this.levels.find((l) => l.name === "normal") || this.level_(null); }

  syncGamma() {
    const text = this.form.fields["model.noise"]?.inputs[0].value.trim() || "";
    const m = /^([-+0-9.eE]+)\s*(.*)$/.exec(text);
    $("rand-gamma").value = m ? m[1] : text;
    $("rand-gamma-unit").textContent = m && m[2] ? m[2] : this.unit();
    this.fitGamma();
  }

  fitGamma() { const g = $("rand-gamma"); g.style.width = `${Math.max(5, g.value.length + 2)}ch`; }

  // what the server says is random now: the mode, the level and the words beside them
  show(desc, seed) {
    this.now = desc;
    if (!desc) return;
    const mode = desc.scatter && desc.gusts ? "both" : desc.scatter ? "scatter" : desc.gusts ? "gusts" : "off";
    const named = [desc.scatter, desc.gusts].filter(Boolean);
    const custom = named.includes("custom") || new Set(named).size > 1;
    $("rand-mode").value = custom ? "custom" : mode;
    if (!custom && named.length) { this.level = named[0]; $("rand-level").value = named[0]; }
    else if (custom) $("rand-level").value = "custom";
    else $("rand-level").value = this.level;
    const now = $("rand-now");
    now.textContent = desc.random ? desc.text + (desc.single ? "" : " (the scatter shows in a fan)") : "nothing random: every run is the same run";
    now.title = now.textContent;
    now.classList.toggle("none", !desc.random);
    if (seed !== undefined && seed !== null) $("rand-seed").textContent = String(seed);
    this.syncGamma();
  }
}
