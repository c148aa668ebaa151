// The shoot-out's sounds: the referee's whistle, the boot on the ball, the woodwork's clang, the
// net, the keeper's gloves, the crowd. Built on /static/common/audio.js (muting is shared).
import { audio, envelope as env, filtered } from "/static/common/audio.js";

export function whistle() { // a pea whistle: a trill near 3 kHz
  const a = audio(); if (!a) return;
  const t = a.currentTime, o = a.createOscillator(), lfo = a.createOscillator(), depth = a.createGain();
  o.frequency.value = 2950; lfo.frequency.value = 28; depth.gain.value = 140;
  lfo.connect(depth); depth.connect(o.frequency);
  env(a, o, t, 0.16, 0.02, 0.42); o.start(t); lfo.start(t); o.stop(t + 0.5); lfo.stop(t + 0.5);
}

export function strike(power = 0.7) { // the boot: a dull thump and the panel's slap
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const o = a.createOscillator(); o.frequency.setValueAtTime(140, t); o.frequency.exponentialRampToValueAtTime(50, t + 0.12);
  env(a, o, t, 0.5 + 0.4 * power, 0.003, 0.14); o.start(t); o.stop(t + 0.2);
  const [n, f] = filtered(a, 0.08, "bandpass", 1200, 0.8); env(a, f, t, 0.35 + 0.4 * power, 0.002, 0.05); n.start(t);
}

export function clang() { // ball on the woodwork: inharmonic partials ringing down
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  for (const [f, g, d] of [[523, 0.22, 0.9], [1412, 0.12, 0.6], [2690, 0.07, 0.4], [3810, 0.04, 0.25]]) {
    const o = a.createOscillator(); o.frequency.value = f; env(a, o, t, g, 0.002, d); o.start(t); o.stop(t + d + 0.05);
  }
}

export function net() { // the net takes the ball: a soft swish
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const [n, f] = filtered(a, 0.5, "highpass", 2200, 0.5); env(a, f, t, 0.18, 0.03, 0.4); n.start(t);
}

export function glove() { // the keeper's gloves (or body) stop it
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const [n, f] = filtered(a, 0.12, "bandpass", 700, 1.2); env(a, f, t, 0.6, 0.002, 0.09); n.start(t);
}

export function bounce() {
  const a = audio(); if (!a) return;
  const t = a.currentTime;
  const [n, f] = filtered(a, 0.12, "lowpass", 400, 0.7); env(a, f, t, 0.35, 0.004, 0.08); n.start(t);
}

export function crowd(happy) { // a crowd: band-passed noise swelling (a roar) or falling (a groan)
  const a = audio(); if (!a) return;
  const t = a.currentTime, len = happy ? 2.6 : 1.6;
  const [n, f] = filtered(a, len, "bandpass", happy ? 900 : 420, 0.6);
  f.frequency.setValueAtTime(happy ? 700 : 520, t);
  f.frequency.linearRampToValueAtTime(happy ? 1100 : 300, t + len);
  const rise = happy ? 0.25 : 0.15;
  env(a, f, t, happy ? 0.5 : 0.25, rise, len - rise); n.start(t);
}
