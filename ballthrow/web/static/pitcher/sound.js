// The pitcher game's sound effects: the mitt's pop, the umpire's call (a sawtooth voice through
// two formant filters), a bounce, a panel falling, the crowd. Built on /static/common/audio.js.
import { audio, envelope, filtered } from "/static/common/audio.js";

export function pop() { // leather on leather: a bright noise crack over a low thump
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const [n, bp] = filtered(a, 0.12, "bandpass", 1900, 0.9);
  envelope(a, bp, t, 0.9, 0.002, 0.07); n.start(t);
  const o = a.createOscillator(); o.frequency.setValueAtTime(170, t); o.frequency.exponentialRampToValueAtTime(70, t + 0.1);
  envelope(a, o, t, 0.6, 0.003, 0.12); o.start(t); o.stop(t + 0.2);
}

export function thud() {
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const [n, lp] = filtered(a, 0.15, "lowpass", 500, 1); // Q 1: the filter's default
  envelope(a, lp, t, 0.5, 0.004, 0.1); n.start(t);
}

export function clack() { // a panel knocked out
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  for (const [f, dt] of [[900, 0], [620, 0.05]]) {
    const o = a.createOscillator(); o.type = "square"; o.frequency.value = f;
    envelope(a, o, t + dt, 0.12, 0.002, 0.08); o.start(t + dt); o.stop(t + dt + 0.12);
  }
}

export function whoosh() {
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const [n, bp] = filtered(a, 0.35, "bandpass", 400, 2);
  bp.frequency.setValueAtTime(400, t); bp.frequency.exponentialRampToValueAtTime(2500, t + 0.3);
  envelope(a, bp, t, 0.18, 0.05, 0.25); n.start(t);
}

// vowels as (F1, F2) formants, each segment [F1, F2, seconds, pitch Hz]
const CALLS = {
  strike: [[320, 2300, 0.05, 160], [300, 2400, 0.22, 175], [750, 1250, 0.12, 165], [350, 2200, 0.22, 130]],
  ball: [[650, 1000, 0.09, 150], [600, 900, 0.28, 120]],
};

export function umpire(call) {
  const a = audio(); if (!a) return;
  const segs = CALLS[call]; if (!segs) return;
  let t = a.currentTime + 0.02;
  const total = segs.reduce((s, x) => s + x[2], 0);
  const src = a.createOscillator(); src.type = "sawtooth";
  const f1 = a.createBiquadFilter(), f2 = a.createBiquadFilter();
  f1.type = f2.type = "bandpass"; f1.Q.value = 6; f2.Q.value = 9;
  const mix = a.createGain(); mix.gain.value = 1;
  src.connect(f1); src.connect(f2); f1.connect(mix); f2.connect(mix);
  const out = a.createGain();
  out.gain.setValueAtTime(0.0001, t);
  out.gain.exponentialRampToValueAtTime(0.7, t + 0.03);
  out.gain.setValueAtTime(0.7, t + total - 0.08);
  out.gain.exponentialRampToValueAtTime(0.0001, t + total);
  mix.connect(out); out.connect(a.destination);
  for (const [F1, F2, d, hz] of segs) {
    f1.frequency.linearRampToValueAtTime(F1, t); f2.frequency.linearRampToValueAtTime(F2, t);
    src.frequency.linearRampToValueAtTime(hz, t);
    t += d;
  }
  src.start(a.currentTime); src.stop(t + 0.05);
}

export function crowd(strength = 1) { // the stands: band-passed noise swelling and dying away (a strike, a panel)
  const a = audio(); if (!a) return;
  const t = a.currentTime, len = 1.2 + 1.2 * strength;
  const [n, f] = filtered(a, len, "bandpass", 800, 0.6);
  f.frequency.setValueAtTime(650, t); f.frequency.linearRampToValueAtTime(1050, t + len);
  envelope(a, f, t, 0.18 + 0.27 * strength, 0.3, len - 0.3); n.start(t);
}
