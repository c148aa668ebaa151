// The games' shared Web Audio core (no recorded media): one AudioContext, the mute switch kept
// in localStorage, white noise and an exponential envelope. Each game's sound.js makes its own
// sounds from these.
let ctx = null;
let muted = localStorage.getItem("ballthrow.muted") === "1";

export function audio() { // the context, or null while muted or where there is no Web Audio
  if (muted) return null;
  if (!ctx) {
    const AC = window.AudioContext || window.webkitAudioContext;
    if (!AC) return null;
    ctx = new AC();
  }
  if (ctx.state === "suspended") ctx.resume();
  return ctx;
}

export function noise(a, seconds) {
  const buf = a.createBuffer(1, Math.ceil(a.sampleRate * seconds), a.sampleRate);
  const d = buf.getChannelData(0);
  for (let i = 0; i < d.length; i++) d[i] = Math.random() * 2 - 1;
  const src = a.createBufferSource();
  src.buffer = buf;
  return src;
}

export function envelope(a, node, t0, peak, attack, decay) {
  const g = a.createGain();
  g.gain.setValueAtTime(0.0001, t0);
  g.gain.exponentialRampToValueAtTime(peak, t0 + attack);
  g.gain.exponentialRampToValueAtTime(0.0001, t0 + attack + decay);
  node.connect(g);
  g.connect(a.destination);
  return g;
}

// noise through a biquad filter: [the source to start, the filter to connect on]
export function filtered(a, seconds, type, freq, q) {
  const n = noise(a, seconds), f = a.createBiquadFilter();
  f.type = type; f.frequency.value = freq; f.Q.value = q;
  n.connect(f);
  return [n, f];
}

export function isMuted() { return muted; }
export function setMuted(m) { muted = m; localStorage.setItem("ballthrow.muted", m ? "1" : "0"); if (m && ctx) ctx.suspend(); }
