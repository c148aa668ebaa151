// A small interactive SVG plot: lines, field shapes, markers, event lines; nice ticks; wheel
// zoom about the pointer, drag a box to zoom, shift-drag (or right-drag) to pan, double-click
// to reset; hover values; equal scales on request; PNG and SVG out. The SVG is the plot: its
// main group says its data window and pixel area (data-domain, data-area), so what is drawn
// can be read back.
import { listen, hover } from "./plotinput.js";
import { svgText, pngBlob, saveBlob } from "./download.js";

export { saveBlob };
export const NS = "http://www.w3.org/2000/svg";
const M = { l: 62, r: 12, t: 10, b: 36 };

export function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

export function niceTicks(a, b, n) {
  const span = b - a;
  if (!(span > 0) || !isFinite(span)) return { values: [a], step: 1 };
  const raw = span / Math.max(1, n), mag = 10 ** Math.floor(Math.log10(raw)), f = raw / mag;
  const step = (f >= 7.5 ? 10 : f >= 3.5 ? 5 : f >= 1.5 ? 2 : 1) * mag;
  const values = [];
  for (let k = Math.ceil(a / step - 1e-9); k * step <= b + step * 1e-9; k++) values.push(Math.abs(k * step) < step * 1e-9 ? 0 : k * step);
  return { values, step };
}

export function tickLabel(v, step) {
  if (v === 0) return "0";
  const a = Math.abs(v);
  if (a >= 1e5 || step < 1e-4) return v.toExponential(Math.max(0, Math.min(4, Math.round(Math.log10(a / step)))));
  return v.toFixed(Math.max(0, -Math.floor(Math.log10(step) + 1e-9)));
}

export const fmt = (v, digits = 6) => (v === null || v === undefined || !isFinite(v) ? "–" : Math.abs(v) >= 1e6 || (Math.abs(v) < 1e-4 && v !== 0) ? v.toExponential(digits - 1) : String(+v.toPrecision(digits)));

export class Plot {
  // opts: id, title, xlabel, ylabel, equal, height, hover ("x" | "nearest"), onView(plot), onPick(x)
  constructor(host, opts) {
    this.opts = { height: 220, hover: "nearest", ...opts };
    this.root = document.createElement("figure");
    this.root.className = "plot";
    this.root.dataset.plot = opts.id;
    const bar = document.createElement("figcaption");
    bar.innerHTML = `<span class="title"></span><span class="legend"></span><span class="tools">
      <button data-act="reset" title="reset the zoom (double-click)">⤢</button>
      <button data-act="png" title="download as PNG">PNG</button>
      <button data-act="svg" title="download as SVG">SVG</button></span>`;
    bar.querySelector(".title").textContent = opts.title;
    this.legendEl = bar.querySelector(".legend");
    this.root.appendChild(bar);
    this.box = document.createElement("div");
    this.box.className = "plot-box";
    this.root.appendChild(this.box);
    this.svg = el("svg", { class: "plot-svg", role: "img", "aria-label": opts.title });
    this.box.appendChild(this.svg);
    this.tip = document.createElement("div");
    this.tip.className = "tip";
    this.tip.hidden = true;
    this.box.appendChild(this.tip);
    host.appendChild(this.root);
    this.data = { series: [], shapes: [], markers: [], vlines: [], legend: [] };
    this.hidden = new Set();
    this.view = null; // the data window the user zoomed to (null: everything)
    this.cursorX = null;
    bar.addEventListener("click", (e) => this.toolbar(e));
    this.listen();
    new ResizeObserver(() => this.render()).observe(this.box);
  }

  toolbar(e) {
    const act = e.target.closest("button")?.dataset.act;
    const item = e.target.closest("[data-group]");
    if (act === "reset") this.reset();
    else if (act === "png") this.download("png");
    else if (act === "svg") this.download("svg");
    else if (item) {
      const g = item.dataset.group;
      this.hidden.has(g) ? this.hidden.delete(g) : this.hidden.add(g);
      item.classList.toggle("off", this.hidden.has(g));
      this.render();
    }
  }

  set(data) {
    this.data = { series: [], shapes: [], markers: [], vlines: [], legend: [], ...data };
    this.legendEl.innerHTML = "";
    for (const l of this.data.legend) {
      const s = document.createElement("span");
      s.className = "item" + (this.hidden.has(l.group) ? " off" : "");
      s.dataset.group = l.group;
      s.title = `${l.title || l.label} (click: show or hide)`;
      s.innerHTML = `<i style="background:${l.color}"></i><span></span>`;
      s.querySelector("span").textContent = l.label;
      s.style.flex = l.label.length > 10 ? "0 1 auto" : "none"; // only a long label gives way (to "…")
      this.legendEl.appendChild(s);
    }
    this.render();
  }

  visible(s) { return !this.hidden.has(s.group); }

  extent() {
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    const add = (x, y) => { if (isFinite(x) && isFinite(y)) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); } };
    for (const s of this.data.series) {
      if (!this.visible(s) || s.noFit) continue;
      for (let i = 0; i < s.x.length; i++) add(s.x[i], s.y[i]);
    }
    for (const m of this.data.markers) add(m.x, m.y);
    for (const k of this.data.keep || []) add(k[0], k[1]);
    if (!isFinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
    const pad = (a, b, f) => {
      const span = b - a, scale = Math.max(Math.abs(a), Math.abs(b), 1e-9);
      const p = span > 1e-9 * scale ? span * f : 0.05 * scale || 0.5;
      return [a - p, b + p];
    };
    [x0, x1] = this.opts.hover === "x" ? [x0, x1] : pad(x0, x1, 0.05);
    [y0, y1] = pad(y0, y1, 0.06);
    return { x0, x1, y0, y1 };
  }

  // the data window actually drawn: the view (or everything), widened to equal scales if asked
  domain(W, H) {
    let d = { ...(this.view || this.extent()) };
    if (this.opts.equal) {
      const k = Math.min(W / (d.x1 - d.x0), H / (d.y1 - d.y0));
      const cx = (d.x0 + d.x1) / 2, cy = (d.y0 + d.y1) / 2, hx = W / k / 2, hy = H / k / 2;
      d = { x0: cx - hx, x1: cx + hx, y0: cy - hy, y1: cy + hy };
    }
    return d;
  }

  // equal scales: as tall as the data's shape asks, between the plot's smallest and largest height
  height(W0) {
    if (!this.opts.equal || !this.opts.maxHeight) return this.opts.height;
    const d = this.view || this.extent(), W = W0 - M.l - M.r;
    const want = (W * (d.y1 - d.y0)) / (d.x1 - d.x0) + M.t + M.b;
    return Math.round(Math.min(this.opts.maxHeight, Math.max(this.opts.height, want)));
  }

  render() {
    const W0 = this.box.clientWidth;
    if (!W0) return;
    if (!this.view || !this.fixedHeight) this.fixedHeight = this.height(W0); // zooming keeps the box
    const H0 = this.fixedHeight;
    const svg = this.svg;
    svg.innerHTML = "";
    svg.setAttribute("width", W0); svg.setAttribute("height", H0);
    svg.setAttribute("viewBox", `0 0 ${W0} ${H0}`);
    const W = W0 - M.l - M.r, H = H0 - M.t - M.b;
    const d = this.domain(W, H);
    const sx = (x) => M.l + ((x - d.x0) / (d.x1 - d.x0)) * W;
    const sy = (y) => M.t + (1 - (y - d.y0) / (d.y1 - d.y0)) * H;
    this.s = { d, W, H, sx, sy };
    el("rect", { x: 0, y: 0, width: W0, height: H0, fill: "#ffffff", class: "bg" }, svg);
    const clipId = `clip-${this.opts.id}`;
    el("rect", { x: M.l, y: M.t, width: W, height: H }, el("clipPath", { id: clipId }, el("defs", {}, svg)));
    const grid = el("g", { class: "grid", stroke: "#e3e6ea", "stroke-width": 1 }, svg);
    const axes = el("g", { class: "axes", fill: "#4a5261", "font-size": 11, "font-family": "system-ui, sans-serif" }, svg);
    const xt = niceTicks(d.x0, d.x1, Math.max(2, W / 80)), yt = niceTicks(d.y0, d.y1, Math.max(2, H / 45));
    for (const v of xt.values) {
      const x = sx(v);
      el("line", { x1: x, x2: x, y1: M.t, y2: M.t + H }, grid);
      el("text", { x, y: M.t + H + 14, "text-anchor": "middle" }, axes).textContent = tickLabel(v, xt.step);
    }
    for (const v of yt.values) {
      const y = sy(v);
      el("line", { x1: M.l, x2: M.l + W, y1: y, y2: y }, grid);
      el("text", { x: M.l - 6, y: y + 4, "text-anchor": "end" }, axes).textContent = tickLabel(v, yt.step);
    }
    el("rect", { x: M.l, y: M.t, width: W, height: H, fill: "none", stroke: "#9aa3b0" }, svg);
    el("text", { x: M.l + W / 2, y: H0 - 4, "text-anchor": "middle", class: "xlabel" }, axes).textContent = this.opts.xlabel;
    const yl = el("text", { x: 14, y: M.t + H / 2, "text-anchor": "middle", class: "ylabel", transform: `rotate(-90 14 ${M.t + H / 2})` }, axes);
    yl.textContent = this.opts.ylabel;
    const plotArea = el("g", {
      class: "data", "clip-path": `url(#${clipId})`,
      "data-domain": [d.x0, d.x1, d.y0, d.y1].join(" "), "data-area": [M.l, M.t, W, H].join(" "),
    }, svg);
    const kx = W / (d.x1 - d.x0), ky = H / (d.y1 - d.y0);
    for (const sh of this.data.shapes) {
      const common = { fill: sh.fill || "none", stroke: sh.stroke && sh.stroke !== "none" ? sh.stroke : "none", "fill-opacity": sh.opacity ?? 1, "stroke-width": sh.width || 0.8, class: "shape", "data-label": sh.label };
      if (sh.type === "polygon") el("polygon", { ...common, points: sh.points.map(([a, b]) => `${sx(a).toFixed(2)},${sy(b).toFixed(2)}`).join(" ") }, plotArea);
      else if (sh.type === "circle") el("ellipse", { ...common, cx: sx(sh.cx), cy: sy(sh.cy), rx: sh.r * kx, ry: sh.r * ky }, plotArea);
      else if (sh.type === "hline") el("line", { ...common, x1: M.l, x2: M.l + W, y1: sy(sh.y), y2: sy(sh.y), stroke: sh.stroke }, plotArea);
    }
    for (const v of this.data.vlines) {
      if (!(v.x >= d.x0 && v.x <= d.x1)) continue;
      const g = el("g", { class: "vline", "data-label": v.label }, plotArea);
      el("line", { x1: sx(v.x), x2: sx(v.x), y1: M.t, y2: M.t + H, stroke: v.color || "#8a8f98", "stroke-dasharray": "3 3" }, g);
      const right = sx(v.x) > M.l + W - 50;
      el("text", { x: sx(v.x) + (right ? -3 : 3), y: M.t + 11, "text-anchor": right ? "end" : "start", fill: "#6b7280", "font-size": 10, "font-family": "system-ui, sans-serif" }, g).textContent = v.label;
    }
    this.screen = [];
    for (const s of this.data.series) {
      if (!this.visible(s)) continue;
      const n = s.x.length, pts = new Array(n);
      const px = new Float32Array(n), py = new Float32Array(n);
      for (let i = 0; i < n; i++) {
        px[i] = sx(s.x[i]); py[i] = sy(s.y[i]);
        pts[i] = `${px[i].toFixed(2)},${py[i].toFixed(2)}`;
      }
      el("polyline", {
        points: pts.join(" "), fill: "none", stroke: s.color, "stroke-width": s.width ?? 1.6, "stroke-opacity": s.opacity ?? 1,
        "stroke-dasharray": s.dash, "stroke-linejoin": "round", class: "series", "data-series": s.id,
      }, plotArea);
      if (s.hover) this.screen.push({ s, px, py });
    }
    for (const m of this.data.markers) {
      const x = sx(m.x), y = sy(m.y), r = m.size || 5;
      const g = el("g", { class: "marker", "data-label": m.label }, plotArea);
      if (m.shape === "x") el("path", { d: `M${x - r},${y - r}L${x + r},${y + r}M${x - r},${y + r}L${x + r},${y - r}`, stroke: m.color, "stroke-width": 2.5 }, g);
      else if (m.shape === "plus") el("path", { d: `M${x - r},${y}L${x + r},${y}M${x},${y - r}L${x},${y + r}`, stroke: m.color, "stroke-width": 2 }, g);
      else el("circle", { cx: x, cy: y, r, fill: m.color, stroke: "#222", "stroke-width": 1 }, g);
    }
    this.cursorEl = el("line", { class: "cursor", y1: M.t, y2: M.t + H, stroke: "#f59e0b", "stroke-width": 1.5, visibility: "hidden" }, svg);
    this.dotEl = el("circle", { class: "dot", r: 6, fill: "none", stroke: "#f59e0b", "stroke-width": 2.5, visibility: "hidden" }, svg);
    this.hoverEl = el("g", { class: "hover" }, svg);
    this.boxEl = el("rect", { class: "zoombox", fill: "rgba(59,130,246,0.12)", stroke: "#3b82f6", visibility: "hidden" }, svg);
    this.setCursor(this.cursorX, this.cursorPoint);
  }

  // the animation's time (a vertical line) or the ball's position (a dot)
  setCursor(x, point = null) {
    this.cursorX = x; this.cursorPoint = point;
    if (!this.s || !this.cursorEl) return;
    const { sx, sy, d } = this.s;
    const on = x !== null && x !== undefined && x >= d.x0 && x <= d.x1;
    this.cursorEl.setAttribute("visibility", on && !point ? "visible" : "hidden");
    if (on && !point) { this.cursorEl.setAttribute("x1", sx(x)); this.cursorEl.setAttribute("x2", sx(x)); }
    if (point) {
      this.dotEl.setAttribute("cx", sx(point[0])); this.dotEl.setAttribute("cy", sy(point[1]));
      this.dotEl.setAttribute("visibility", "visible");
    } else this.dotEl.setAttribute("visibility", "hidden");
  }

  reset() { this.view = null; this.render(); this.opts.onView?.(this, true); }

  setXView(x0, x1) { // a linked plot's x window; y fits what is visible in it
    if (x0 === null) { this.view = null; this.render(); return; }
    let y0 = Infinity, y1 = -Infinity;
    for (const s of this.data.series) {
      if (!this.visible(s)) continue;
      for (let i = 0; i < s.x.length; i++) if (s.x[i] >= x0 && s.x[i] <= x1) { y0 = Math.min(y0, s.y[i]); y1 = Math.max(y1, s.y[i]); }
    }
    if (!isFinite(y0)) ({ y0, y1 } = this.extent());
    const p = (y1 - y0) * 0.06 || Math.max(Math.abs(y0), 1e-9) * 0.05 || 0.5;
    this.view = { x0, x1, y0: y0 - p, y1: y1 + p };
    this.render();
  }

  toData(px, py) {
    const { d, W, H } = this.s;
    return [d.x0 + ((px - M.l) / W) * (d.x1 - d.x0), d.y0 + (1 - (py - M.t) / H) * (d.y1 - d.y0)];
  }

  zoomTo(v) {
    if (!(v.x1 > v.x0) || !(v.y1 > v.y0)) return;
    this.view = v;
    this.render();
    this.opts.onView?.(this, false);
  }

  listen() { listen(this, M); }

  hover(px, py) { hover(this, px, py, M); }

  svgText() { return svgText(this, M); }

  async download(kind) {
    const name = `${this.opts.filename?.() || "run"}-${this.opts.id}.${kind}`;
    saveBlob(kind === "svg" ? new Blob([this.svgText()], { type: "image/svg+xml" }) : await pngBlob(this), name);
  }
}
