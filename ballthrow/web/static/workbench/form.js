// The parameter panel: every pitch-file key, grouped as the server's config groups them,
// each field holding text as a pitch file does ("100 g", "150 km/h"; a bare number is SI).
// The server validates (the pitch file's own code); a bad value is marked on its field.
const $el = (tag, cls, text) => { const e = document.createElement(tag); if (cls) e.className = cls; if (text !== undefined) e.textContent = text; return e; };
const VECTOR = { vector: ["x", "y", "z"], vector2: ["x", "z"] };

function siText(v, unit) {
  if (v === null || v === undefined) return "";
  const f = (x) => (typeof x === "number" ? String(+x.toPrecision(6)) : String(x));
  const u = unit ? ` ${unit}` : "";
  return Array.isArray(v) ? `(${v.map(f).join(", ")})${u}` : `${f(v)}${u}`;
}

export class Form {
  constructor(host, groups, { onChange, onSubmit }) {
    this.host = host;
    this.groups = groups;
    this.fields = {}; // key -> {spec, root, inputs, msg, si}
    this.onChange = onChange;
    for (const g of groups) {
      const d = $el("details", "group");
      d.dataset.group = g.id;
      d.open = g.open;
      const s = $el("summary");
      s.append($el("span", "gtitle", g.title), $el("small", "gnote", g.note));
      d.appendChild(s);
      for (const f of g.fields) d.appendChild(this.field(f));
      host.appendChild(d);
    }
    host.addEventListener("keydown", (e) => {
      if (e.key === "Enter" && !e.shiftKey && e.target.matches("input, select, textarea")) { e.preventDefault(); onSubmit(); }
    });
    host.addEventListener("toggle", () => this.fit(), true); // an opened group's fields get their sizes
    new ResizeObserver(() => this.fit()).observe(host);
  }

  field(spec) {
    const root = $el("div", "field");
    root.dataset.key = spec.key;
    root.dataset.kind = spec.kind;
    const id = `f-${spec.key}`;
    const [sym, ...rest] = spec.label.split("  ");
    const label = $el("label");
    label.htmlFor = spec.kind in VECTOR ? `${id}-0` : id;
    if (rest.length) label.append($el("span", "sym", sym), " " + rest.join(" "));
    else label.append(spec.label);
    label.title = `${spec.key}: ${spec.doc}`;
    const key = $el("code", "key", spec.key);
    const head = $el("div", "fhead");
    head.append(label, key);
    root.appendChild(head);
    const row = $el("div", "inputs");
    const inputs = [];
    const unitTitle = spec.unit ? `a bare number is in ${spec.unit}${spec.examples ? "; or type units: " + spec.examples : ""}` : "";
    const placeholder = (i) => {
      const d = spec.default;
      if (d === null || d === undefined || d === "") return "default";
      return String(Array.isArray(d) ? d[i] : d);
    };
    if (spec.kind in VECTOR) {
      VECTOR[spec.kind].forEach((c, i) => {
        const w = $el("span", "comp");
        const inp = $el("input");
        inp.id = `${id}-${i}`; inp.dataset.component = i; inp.placeholder = placeholder(i); inp.autocomplete = "off"; inp.spellcheck = false;
        inp.setAttribute("aria-label", `${spec.key} ${c}`);
        w.append($el("i", "", c), inp);
        row.appendChild(w);
        inputs.push(inp);
      });
    } else if (spec.kind === "choice" || spec.kind === "scene") {
      const sel = $el("select");
      sel.id = id;
      const def = $el("option", "", `${spec.default ?? ""} (default)`);
      def.value = "";
      sel.appendChild(def);
      for (const c of spec.choices) { const o = $el("option", "", c); o.value = c; sel.appendChild(o); }
      row.appendChild(sel);
      inputs.push(sel);
    } else if (spec.kind === "names") {
      for (const c of spec.choices) {
        const l = $el("label", "check");
        const cb = $el("input");
        cb.type = "checkbox"; cb.value = c;
        l.append(cb, " " + c);
        row.appendChild(l);
        inputs.push(cb);
      }
    } else if (spec.kind === "text") { // a name or a line about the pitch: wrapped, as tall as its text
      const inp = $el("textarea");
      inp.id = id; inp.rows = 1; inp.placeholder = placeholder(0); inp.spellcheck = false;
      inp.addEventListener("input", () => { inp.value = inp.value.replace(/\n/g, " "); this.grow(inp); });
      row.appendChild(inp);
      inputs.push(inp);
    } else {
      const inp = $el("input");
      inp.id = id; inp.placeholder = placeholder(0); inp.autocomplete = "off"; inp.spellcheck = false;
      row.appendChild(inp);
      inputs.push(inp);
    }
    if (spec.unit) { const u = $el("span", "unit", spec.unit); u.title = unitTitle; row.appendChild(u); }
    root.appendChild(row);
    const si = $el("div", "si");
    const msg = $el("div", "msg");
    msg.setAttribute("role", "alert");
    root.append(si, msg);
    const f = { spec, root, inputs, si, msg, unitEl: row.querySelector(".unit") };
    this.fields[spec.key] = f;
    for (const inp of inputs) {
      inp.addEventListener("input", () => { this.clearError(spec.key); this.fitField(f); this.onChange(spec.key); });
      inp.addEventListener("change", () => this.onChange(spec.key));
    }
    return root;
  }

  // {key: text or [texts]}: what the pitch file would say (empty fields left out)
  texts() {
    const out = {};
    for (const [key, f] of Object.entries(this.fields)) {
      const k = f.spec.kind;
      if (k === "names") { const v = f.inputs.filter((i) => i.checked).map((i) => i.value); if (v.length) out[key] = v; }
      else if (k in VECTOR) { const v = f.inputs.map((i) => i.value); if (v.some((x) => x.trim())) out[key] = v; }
      else if (f.inputs[0].value.trim()) out[key] = f.inputs[0].value;
    }
    return out;
  }

  setTexts(texts) {
    for (const [key, f] of Object.entries(this.fields)) {
      const v = texts[key];
      const k = f.spec.kind;
      if (k === "names") f.inputs.forEach((i) => { i.checked = Array.isArray(v) && v.includes(i.value); });
      else if (k in VECTOR) f.inputs.forEach((i, n) => { i.value = Array.isArray(v) ? v[n] ?? "" : ""; });
      else f.inputs[0].value = v === undefined || v === null ? "" : Array.isArray(v) ? v.join(", ") : String(v);
      if (k === "choice" && v && !f.spec.choices.includes(v)) { // a name the list does not have: keep it, the server will say
        const o = $el("option", "", v); o.value = v; f.inputs[0].appendChild(o); f.inputs[0].value = v;
      }
    }
    this.clearErrors();
    for (const g of this.host.querySelectorAll("details.group")) {
      if ([...g.querySelectorAll(".field")].some((el) => texts[el.dataset.key] !== undefined && el.dataset.key !== "name" && el.dataset.key !== "description")) g.open = true;
    }
    this.fit();
  }

  set(key, text) { const f = this.fields[key]; if (f) { f.inputs[0].value = text; this.fitField(f); } }

  // every value shown whole: a vector whose component overflows its third of the row gets one
  // component a line; a text grows to its lines (fields in a closed group are sized on opening)
  fit() { for (const f of Object.values(this.fields)) this.fitField(f); }

  fitField(f) {
    if (!f.root.offsetParent) return;
    if (f.spec.kind in VECTOR) {
      f.root.classList.remove("stacked");
      if (f.inputs.some((i) => i.scrollWidth > i.clientWidth)) f.root.classList.add("stacked");
    } else if (f.spec.kind === "text") this.grow(f.inputs[0]);
  }

  grow(t) { if (t.offsetParent) { t.style.height = "auto"; t.style.height = `${t.scrollHeight + 2}px`; } }

  clearError(key) {
    const f = this.fields[key];
    if (!f) return;
    f.root.classList.remove("invalid");
    f.inputs.forEach((i) => i.classList.remove("invalid"));
    f.msg.textContent = "";
  }

  clearErrors() { for (const k of Object.keys(this.fields)) this.clearError(k); }

  // the server's message on the field it names ("release.velocity[1]": that component)
  mark(field, message, { focus = true } = {}) {
    this.clearErrors();
    const m = /^(.*?)(?:\[(\d)\])?$/.exec(field || "");
    const f = this.fields[m[1]];
    if (!f) return false;
    f.root.classList.add("invalid");
    const which = m[2] !== undefined ? [f.inputs[+m[2]]] : f.inputs;
    which.forEach((i) => i && i.classList.add("invalid"));
    f.msg.textContent = message;
    f.root.closest("details").open = true;
    if (focus) { f.root.scrollIntoView({ block: "nearest" }); (which[0] || f.inputs[0]).focus({ preventScroll: true }); }
    return true;
  }

  // every field's value as the run uses it (SI), and which fields the force model reads
  showSI(si, model) {
    for (const [key, f] of Object.entries(this.fields)) {
      const v = si[key];
      const unit = this.unitOf(f, si);
      if (f.unitEl) f.unitEl.textContent = unit;
      const typed = f.inputs.some((i) => (i.type === "checkbox" ? false : i.value.trim()));
      f.si.textContent = typed && f.spec.unit !== undefined && f.spec.kind !== "text" && f.spec.kind !== "choice" && f.spec.kind !== "scene" && f.spec.kind !== "names" ? `= ${siText(v, unit)}` : "";
      const unused = f.spec.uses.length && !f.spec.uses.includes(model);
      f.root.classList.toggle("unused", !!unused);
      f.root.title = unused ? `the ${model} model does not read this (it is for: ${f.spec.uses.join(", ")})` : "";
    }
    const derived = si.derived || {};
    if (this.fields["ball.inertia"] && !this.fields["ball.inertia"].inputs[0].value.trim()) this.fields["ball.inertia"].si.textContent = `= ${siText(derived.inertia, "kg*m^2")} (2/5 m r²)`;
    if (this.fields["release.spin"] && this.fields["release.spin_rate"].inputs[0].value.trim()) this.fields["release.spin"].si.textContent = `= ${siText(si["release.spin"], "rad/s")} (from the rate and axis)`;
    if (this.fields["release.velocity"] && this.fields["release.aim"].inputs.some((i) => i.value.trim())) this.fields["release.velocity"].si.textContent = `= ${siText(si["release.velocity"], "m/s")} (aimed)`;
  }

  unitOf(f, si) {
    for (const [sel, units] of f.spec.unit_by || []) { const v = si[`model.${sel}`]; if (units[v]) return units[v]; }
    return f.spec.unit;
  }
}
