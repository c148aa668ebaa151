// Mouse on a plot: wheel zoom about the pointer, drag a box to zoom, shift-drag (or right-drag)
// to pan, a click picks a point (the time curves set the animation's time), double-click
// resets; hovering shows the values under the pointer.
import { el, fmt } from "./plot.js";

export function listen(plot, M) {
  const svg = plot.svg;
  const pos = (e) => { const r = svg.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  svg.addEventListener("wheel", (e) => {
    e.preventDefault();
    const [px, py] = pos(e), [x, y] = plot.toData(px, py), f = Math.exp(Math.sign(e.deltaY) * 0.18);
    const d = plot.s.d, zx = plot.opts.hover === "x" || !e.altKey, zy = !e.shiftKey || plot.opts.equal;
    plot.zoomTo({
      x0: zx ? x - (x - d.x0) * f : d.x0, x1: zx ? x + (d.x1 - x) * f : d.x1,
      y0: zy ? y - (y - d.y0) * f : d.y0, y1: zy ? y + (d.y1 - y) * f : d.y1,
    });
  }, { passive: false });
  svg.addEventListener("contextmenu", (e) => e.preventDefault());
  svg.addEventListener("pointerdown", (e) => {
    const [px, py] = pos(e);
    plot.drag = { px, py, pan: e.shiftKey || e.button === 2, d: { ...plot.s.d }, moved: false };
    svg.setPointerCapture(e.pointerId);
  });
  svg.addEventListener("pointermove", (e) => {
    const [px, py] = pos(e);
    if (!plot.drag) { plot.hover(px, py); return; }
    const g = plot.drag;
    if (Math.hypot(px - g.px, py - g.py) > 4) g.moved = true;
    if (!g.moved) return;
    if (g.pan) {
      const { W, H } = plot.s, dx = ((px - g.px) / W) * (g.d.x1 - g.d.x0), dy = ((py - g.py) / H) * (g.d.y1 - g.d.y0);
      plot.view = { x0: g.d.x0 - dx, x1: g.d.x1 - dx, y0: g.d.y0 + dy, y1: g.d.y1 + dy };
      plot.render();
      plot.opts.onView?.(this, false);
    } else {
      const b = plot.boxEl;
      b.setAttribute("x", Math.min(px, g.px)); b.setAttribute("y", plot.opts.hover === "x" ? M.t : Math.min(py, g.py));
      b.setAttribute("width", Math.abs(px - g.px)); b.setAttribute("height", plot.opts.hover === "x" ? plot.s.H : Math.abs(py - g.py));
      b.setAttribute("visibility", "visible");
    }
  });
  svg.addEventListener("pointerup", (e) => {
    const g = plot.drag;
    plot.drag = null;
    if (!g) return;
    const [px, py] = pos(e);
    if (!g.moved) { plot.opts.onPick?.(plot.toData(px, py)); return; }
    if (g.pan) return;
    plot.boxEl.setAttribute("visibility", "hidden");
    const [xa, ya] = plot.toData(g.px, g.py), [xb, yb] = plot.toData(px, py);
    const d = plot.s.d;
    if (plot.opts.hover === "x") plot.zoomTo({ x0: Math.min(xa, xb), x1: Math.max(xa, xb), y0: d.y0, y1: d.y1 });
    else plot.zoomTo({ x0: Math.min(xa, xb), x1: Math.max(xa, xb), y0: Math.min(ya, yb), y1: Math.max(ya, yb) });
  });
  svg.addEventListener("dblclick", () => plot.reset());
  svg.addEventListener("pointerleave", () => { plot.tip.hidden = true; plot.hoverEl && (plot.hoverEl.innerHTML = ""); });
}

export function hover(plot, px, py, M) {
  if (!plot.screen || !plot.screen.length || !plot.s) return;
  plot.hoverEl.innerHTML = "";
  const { W, H } = plot.s;
  if (px < M.l || px > M.l + W || py < M.t || py > M.t + H) { plot.tip.hidden = true; return; }
  let lines = [], marks = [];
  if (plot.opts.hover === "x") { // every hoverable series at the nearest sample in x
    for (const { s, px: X, py: Y } of plot.screen) {
      let lo = 0, hi = X.length - 1;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (X[mid] < px) lo = mid; else hi = mid; }
      const i = Math.abs(X[lo] - px) <= Math.abs(X[hi] - px) ? lo : hi;
      if (!lines.length) lines.push(`${plot.opts.xname || "x"} = ${fmt(s.x[i])} ${plot.opts.xunit || ""}`);
      lines.push(`<b style="color:${s.color}">${s.label}</b> = ${fmt(s.y[i])} ${plot.opts.yunit || ""}`);
      marks.push([X[i], Y[i], s.color]);
    }
  } else { // the nearest sample of any hoverable series
    let best = null;
    for (const { s, px: X, py: Y } of plot.screen) {
      for (let i = 0; i < X.length; i++) {
        const dd = (X[i] - px) ** 2 + (Y[i] - py) ** 2;
        if (!best || dd < best.dd) best = { dd, s, i, X, Y };
      }
    }
    if (!best || best.dd > 40 ** 2) { plot.tip.hidden = true; return; }
    const { s, i } = best;
    lines.push(`<b style="color:${s.color}">${s.label}</b>`);
    if (s.t) lines.push(`t = ${fmt(s.t[i])} s`);
    lines.push(`${plot.opts.xname} = ${fmt(s.x[i])} m, ${plot.opts.yname} = ${fmt(s.y[i])} m`);
    marks.push([best.X[i], best.Y[i], s.color]);
  }
  for (const [x, y, c] of marks) el("circle", { cx: x, cy: y, r: 4, fill: "white", stroke: c, "stroke-width": 2 }, plot.hoverEl);
  plot.tip.innerHTML = lines.join("<br>");
  plot.tip.hidden = false;
  const right = px > M.l + W * 0.6;
  plot.tip.style.left = right ? "" : `${px + 14}px`;
  plot.tip.style.right = right ? `${plot.box.clientWidth - px + 14}px` : "";
  plot.tip.style.top = `${Math.max(0, py - 10)}px`;
}
