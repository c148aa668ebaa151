// The paper's figures as interactive plots: the time curves (fig. 9: r, v and ω against t)
// and the three projections (fig. 10: y-x, y-z, x-z, equal scales, the field under them).
// The current run is drawn bold, earlier runs faint, a noisy fan thin around the noiseless run.
import { Plot } from "./plot.js";

export const COMPONENT = { x: "#d62728", y: "#2ca02c", z: "#1f77b4" };
export const CURVES = [
  { id: "position", sym: "r", unit: "m", cols: ["x", "y", "z"], names: ["x", "y", "z"] },
  { id: "velocity", sym: "v", unit: "m/s", cols: ["vx", "vy", "vz"], names: ["v_x", "v_y", "v_z"] },
  { id: "spin", sym: "ω", unit: "rad/s", cols: ["wx", "wy", "wz"], names: ["ω_x", "ω_y", "ω_z"] },
];
export const PLANES = [
  { id: "y-x", h: "y", v: "x", title: "y-x plane (from above)" },
  { id: "y-z", h: "y", v: "z", title: "y-z plane (from the side)" },
  { id: "x-z", h: "x", v: "z", title: "x-z plane (along y)" },
];
const norm = (c, a, b, d) => c[a].map((_, i) => Math.hypot(c[a][i], c[b][i], c[d][i]));

export class Figures {
  constructor(timeHost, projHost, { onPick, filename }) {
    this.time = {};
    const link = (plot, reset) => { // the time curves share their t axis
      for (const p of Object.values(this.time)) if (p !== plot) p.setXView(reset ? null : plot.view.x0, reset ? null : plot.view.x1);
    };
    for (const c of CURVES) {
      this.time[c.id] = new Plot(timeHost, {
        id: `time-${c.id}`, title: `${c.sym}(t) [${c.unit}]`, xlabel: "t [s]", ylabel: `${c.sym} [${c.unit}]`, height: 215,
        hover: "x", xname: "t", xunit: "s", yunit: c.unit, onView: link, onPick: ([t]) => onPick(t), filename,
      });
    }
    this.proj = {};
    for (const p of PLANES) {
      this.proj[p.id] = new Plot(projHost, {
        id: `proj-${p.id}`, title: p.title, xlabel: `${p.h} [m]`, ylabel: `${p.v} [m]`, equal: true, height: 150, maxHeight: 290,
        hover: "nearest", xname: p.h, yname: p.v, filename,
      });
    }
  }

  // runs: earlier ones (faint), current: the run drawn bold; settings: the plot parameters
  draw(runs, current, settings) {
    const w = settings.width;
    for (const c of CURVES) {
      const plot = this.time[c.id];
      plot.root.hidden = !settings.curves.includes(c.id);
      const series = [], legend = [];
      c.cols.forEach((col, k) => legend.push({ label: c.names[k], color: COMPONENT["xyz"[k]], group: "xyz"[k] }));
      for (const run of runs) {
        if (run === current) continue;
        c.cols.forEach((col, k) => series.push({ id: `overlay-${run.id}-${col}`, group: "xyz"[k], x: run.result.columns.t, y: run.result.columns[col],
          color: COMPONENT["xyz"[k]], width: 1, opacity: 0.28 }));
      }
      if (!current) { plot.set({ series, legend }); continue; }
      const r = current.result, ens = r.ensemble;
      if (ens) {
        for (const m of ens.members) c.cols.forEach((col, k) => series.push({ id: `fan-${m.member}-${col}`, group: "xyz"[k], x: m.columns.t, y: m.columns[col], color: COMPONENT["xyz"[k]], width: 0.8, opacity: 0.35 }));
        c.cols.forEach((col, k) => series.push({ id: `noiseless-${col}`, group: "xyz"[k], x: r.noiseless.t, y: r.noiseless[col], color: "#111827", width: 1.2, dash: "5 3", opacity: 0.9 }));
      }
      c.cols.forEach((col, k) => series.push({ id: `run-${col}`, group: "xyz"[k], label: c.names[k], x: r.columns.t, y: r.columns[col], color: COMPONENT["xyz"[k]], width: w, hover: true }));
      if (settings.norms && c.id !== "position") {
        series.push({ id: `run-norm-${c.id}`, group: "norm", label: `|${c.sym}|`, x: r.columns.t, y: norm(r.columns, ...c.cols), color: "#374151", width: w * 0.8, hover: true });
        legend.push({ label: `|${c.sym}|`, color: "#374151", group: "norm" });
      }
      if (ens) legend.push({ label: `fan of ${ens.n}`, title: ens.label, color: "#9ca3af", group: "fan" });
      plot.set({ series, legend, vlines: settings.events ? eventLines(r) : [] });
    }
    for (const p of PLANES) {
      const plot = this.proj[p.id];
      const series = [], markers = [];
      for (const run of runs) {
        if (run === current) continue;
        series.push({ id: `overlay-${run.id}`, group: "runs", label: run.label, x: run.result.columns[p.h], y: run.result.columns[p.v], t: run.result.columns.t, color: run.color, width: 1.1, opacity: 0.4, hover: true });
      }
      if (!current) { plot.set({ series }); continue; }
      const r = current.result, ens = r.ensemble;
      if (ens) {
        for (const m of ens.members) series.push({ id: `fan-${m.member}`, group: "fan", x: m.columns[p.h], y: m.columns[p.v], color: current.color, width: 0.8, opacity: 0.35 });
        series.push({ id: "noiseless", group: "fan", label: "noiseless", x: r.noiseless[p.h], y: r.noiseless[p.v], t: r.noiseless.t, color: "#111827", width: 1.2, dash: "5 3", hover: true });
      }
      const col = r.columns;
      series.push({ id: "run", group: "run", label: current.label, x: col[p.h], y: col[p.v], t: col.t, color: current.color, width: w, hover: true });
      const n = col.t.length - 1;
      markers.push({ x: col[p.h][0], y: col[p.v][0], color: "#2ca02c", label: "release" });
      markers.push({ x: col[p.h][n], y: col[p.v][n], color: "#d62728", shape: "x", label: r.events.length ? r.events[r.events.length - 1].kind : "end" });
      const plate = r.summary.plate;
      if (plate && p.id === "x-z") markers.push({ x: plate.x, y: plate.z, color: "#111827", shape: "plus", size: 7, label: "plate crossing" });
      const shapes = settings.field ? r.shapes[p.id] : [];
      const keep = settings.field && shapes.length ? fieldKeep(p.id, r) : [];
      const legend = [{ label: current.label, color: current.color, group: "run" }];
      if (runs.length > 1) legend.push({ label: `${runs.length - 1} earlier`, color: "#9ca3af", group: "runs" });
      if (ens) legend.push({ label: `fan of ${ens.n}`, title: ens.label, color: "#9ca3af", group: "fan" });
      plot.set({ series, markers, shapes, keep, legend });
    }
  }

  setTime(t, point) {
    for (const p of Object.values(this.time)) p.setCursor(t);
    if (!point) return;
    for (const p of PLANES) this.proj[p.id].setCursor(0, [point["xyz".indexOf(p.h)], point["xyz".indexOf(p.v)]]);
  }

  plots() { return [...Object.values(this.time), ...Object.values(this.proj)]; }
}

function eventLines(r) {
  const out = r.events.filter((e) => e.velocity && e.kind !== "end").map((e) => ({ x: e.t, label: e.kind }));
  if (r.summary.plate) out.push({ x: r.summary.plate.t, label: "plate" });
  return out;
}

// what the field keeps in view (plots.py's _draw_field): plate to the back of the mound
function fieldKeep(plane, r) {
  const pts = [];
  for (const sh of r.shapes[plane]) {
    if (sh.type === "polygon") pts.push(...sh.points);
    if (sh.type === "circle") pts.push([sh.cx - sh.r, sh.cy - sh.r], [sh.cx + sh.r, sh.cy + sh.r]);
  }
  return pts;
}
