// The run's numbers: the judges' verdicts (the umpire's call), the Statcast-style movement
// (ballthrow.baseball.movement, as `ballthrow simulate` prints it), release, plate crossing,
// final state, events, the fan's spread, the runs kept. Each value cell carries the server's
// number in full (data-value) beside its rounded text.
const $ = (id) => document.getElementById(id);
const MPH = 0.44704, RPM = 60 / (2 * Math.PI);
const signed = (v, d) => (v >= 0 ? "+" : "") + v.toFixed(d);
const vec = (p, d = 3) => `(${p.map((c) => signed(c, d)).join(", ")})`;
const norm = (a) => Math.hypot(...a);

function row(table, name, text, key, value) {
  const tr = table.insertRow();
  tr.insertCell().textContent = name;
  const td = tr.insertCell();
  td.textContent = text;
  if (key) { td.dataset.key = key; td.dataset.value = JSON.stringify(value); }
}

function section(table, title) {
  const tr = table.insertRow();
  tr.className = "sec";
  const th = document.createElement("th");
  th.colSpan = 2; th.textContent = title;
  tr.appendChild(th);
}

export function numbers(run, runs, { remove }) {
  const table = $("numbers");
  table.innerHTML = "";
  $("verdict").innerHTML = "";
  $("fan-stats").textContent = "";
  $("cli-text").textContent = run ? run.result.text : "";
  runList(run, runs, remove);
  if (!run) return;
  const r = run.result, s = r.summary, c = r.columns;
  for (const [judge, outcome] of Object.entries(r.verdicts)) {
    const detail = s[judge] || {};
    const div = document.createElement("div");
    div.className = `call ${outcome ?? "none"}`;
    div.dataset.judge = judge;
    div.innerHTML = `<b></b> <span></span>`;
    div.querySelector("b").textContent = `${judge}: ${String(outcome ?? "no call").toUpperCase()}`;
    div.querySelector("span").textContent = detail.reason || "";
    $("verdict").appendChild(div);
  }
  const m = s.movement;
  if (m) {
    section(table, "Movement, as Statcast defines it");
    row(table, "release speed", `${m.release_speed_mph.toFixed(1)} mph`, "movement.release_speed_mph", m.release_speed_mph);
    row(table, "plate speed", `${m.plate_speed_mph.toFixed(1)} mph`, "movement.plate_speed_mph", m.plate_speed_mph);
    row(table, "flight time", `${m.flight_time.toFixed(3)} s`, "movement.flight_time", m.flight_time);
    row(table, "induced vertical break", `${signed(m.induced_vertical_break_in, 1)} in`, "movement.induced_vertical_break_in", m.induced_vertical_break_in);
    row(table, "horizontal break", `${signed(m.horizontal_break_in, 1)} in (+ toward the catcher's right)`, "movement.horizontal_break_in", m.horizontal_break_in);
    row(table, "vertical drop", `${m.vertical_drop_in.toFixed(1)} in (gravity included)`, "movement.vertical_drop_in", m.vertical_drop_in);
    row(table, "plate_x", `${signed(m.plate_x_ft, 2)} ft (${signed(m.plate_x_in, 1)} in)`, "movement.plate_x_ft", m.plate_x_ft);
    row(table, "plate_z", `${signed(m.plate_z_ft, 2)} ft (${signed(m.plate_z_in, 1)} in)`, "movement.plate_z_ft", m.plate_z_ft);
    const axis = m.spin_axis_deg === null ? "–" : `${m.spin_axis_deg.toFixed(0)} deg`;
    row(table, "release spin", `${m.spin_rate_rpm.toFixed(0)} rpm, axis ${axis}${m.spin_tilt ? `, tilt ${m.spin_tilt}` : ""} (${m.hand}HP)`, "movement.spin_rate_rpm", m.spin_rate_rpm);
    row(table, "spin efficiency", `${(100 * m.active_spin).toFixed(0)} % (gyro ${m.gyro_degree.toFixed(0)} deg)`, "movement.active_spin", m.active_spin);
    row(table, "Bauer units", `${m.bauer_units.toFixed(1)} rpm/mph`, "movement.bauer_units", m.bauer_units);
  }
  if (s.plate) {
    section(table, "At the front of the plate");
    row(table, "x, z", `${signed(s.plate.x_in, 1)} in, ${s.plate.z_in.toFixed(1)} in`, "plate.x_in", s.plate.x_in);
    row(table, "speed, time", `${s.plate.speed_mph.toFixed(1)} mph at t = ${s.plate.t.toFixed(4)} s`, "plate.t", s.plate.t);
  }
  section(table, "Release and end");
  const v0 = [c.vx[0], c.vy[0], c.vz[0]], w0 = [c.wx[0], c.wy[0], c.wz[0]];
  row(table, "release", `at ${vec([c.x[0], c.y[0], c.z[0]])} m`, "release.position", [c.x[0], c.y[0], c.z[0]]);
  row(table, "speed", `${norm(v0).toFixed(2)} m/s (${(norm(v0) / MPH).toFixed(1)} mph, ${(norm(v0) * 3.6).toFixed(1)} km/h)`, "release.speed", norm(v0));
  row(table, "spin", `${(norm(w0) * RPM).toFixed(0)} rpm ${vec(w0, 1)} rad/s`, "release.spin", w0);
  const f = s.final, vf = f.velocity;
  row(table, "final t", `${f.t.toFixed(3)} s (${s.steps} steps)`, "final.t", f.t);
  row(table, "final position", `${vec(f.position)} m`, "final.position", f.position);
  row(table, "final speed", `${norm(vf).toFixed(2)} m/s (${(norm(vf) / MPH).toFixed(1)} mph)`, "final.speed", norm(vf));
  row(table, "final spin", `${(norm(f.spin) * RPM).toFixed(0)} rpm`, "final.spin", f.spin);
  if (r.events.length) {
    section(table, "Events");
    for (const e of r.events) row(table, e.kind, `t = ${e.t.toFixed(4)} s at ${vec(e.position)} m${e.velocity ? `, ${norm(e.velocity).toFixed(2)} m/s` : ""}`, `event.${e.kind}`, e.t);
  }
  const ens = r.ensemble;
  if (ens) {
    const sd = ens.end_std.map((x) => x.toFixed(2)).join(", ");
    const judged = Object.entries(ens.outcomes).map(([j, o]) => `${j}: ${Object.entries(o).map(([k, v]) => `${v} ${k}`).join(", ")}`).join(" · ");
    const el = $("fan-stats");
    el.textContent = `Fan: ${ens.n} realisations (seed ${r.seed}, one child of it each) · end point spread σ = (${sd}) m${judged ? " · " + judged : ""}`;
    el.dataset.std = JSON.stringify(ens.end_std);
  }
}

function runList(current, runs, remove) {
  const ol = $("runs");
  ol.innerHTML = "";
  for (const r of runs) {
    const li = document.createElement("li");
    li.className = r === current ? "current" : "";
    li.dataset.run = r.id;
    li.innerHTML = `<i></i><span></span>`;
    li.querySelector("i").style.background = r.color;
    li.querySelector("span").textContent = r.label + (r.result.ensemble ? ` · ${r.result.ensemble.label}` : "");
    li.title = li.querySelector("span").textContent;
    if (r !== current) {
      const x = document.createElement("button");
      x.textContent = "×"; x.title = "remove this overlay";
      x.addEventListener("click", () => remove(r.id));
      li.appendChild(x);
    }
    ol.appendChild(li);
  }
}
