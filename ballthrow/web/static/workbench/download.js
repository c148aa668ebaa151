// Plots out: a standalone SVG (its title above it), a PNG drawn from that SVG, and the
// browser's download of a blob.
import { el, NS } from "./plot.js";

// the plot as a standalone SVG, its title (and the run's name) above it
export function svgText(plot, M) {
  const c = plot.svg.cloneNode(true);
  for (const sel of [".cursor", ".dot", ".hover", ".zoombox"]) c.querySelectorAll(sel).forEach((n) => n.remove());
  const w = +plot.svg.getAttribute("width"), h = +plot.svg.getAttribute("height"), top = 24;
  const out = el("svg", { xmlns: NS, width: w, height: h + top, viewBox: `0 0 ${w} ${h + top}` });
  const heading = `${plot.opts.filename?.() || ""} ${plot.opts.filename ? "· " : ""}${plot.opts.title}`;
  el("title", {}, out).textContent = heading;
  el("rect", { x: 0, y: 0, width: w, height: h + top, fill: "#ffffff" }, out);
  el("text", { x: M.l, y: 16, "font-size": 13, "font-weight": 600, fill: "#1f2937", "font-family": "system-ui, sans-serif" }, out).textContent = heading;
  const g = el("g", { transform: `translate(0 ${top})` }, out);
  while (c.firstChild) g.appendChild(c.firstChild);
  return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(out);
}

export async function pngBlob(plot, scale = 2) {
  const svg = plot.svgText();
  const url = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
  try {
    const img = new Image();
    await new Promise((ok, fail) => { img.onload = ok; img.onerror = () => fail(new Error("the SVG did not load")); img.src = url; });
    const w = img.naturalWidth || +plot.svg.getAttribute("width"), h = img.naturalHeight || +plot.svg.getAttribute("height") + 24;
    const canvas = document.createElement("canvas");
    canvas.width = w * scale; canvas.height = h * scale;
    const g = canvas.getContext("2d");
    g.fillStyle = "#fff"; g.fillRect(0, 0, canvas.width, canvas.height);
    g.drawImage(img, 0, 0, canvas.width, canvas.height);
    return await new Promise((ok) => canvas.toBlob(ok, "image/png"));
  } finally {
    URL.revokeObjectURL(url);
  }
}

export function saveBlob(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}
