// The run in 3D (the paper's figs. 11 and 12): the scene's own geoms as the server compiles
// them (static/common/field3d.js, the game's code), the ball moving along the run on the
// step's cubic Hermite path, spinning as the run's orientation says, with or without its
// trail; earlier runs and the fan as faint lines. Play, pause, scrub, speed; orbit with the
// mouse (drag turns, shift-drag pans, the wheel zooms) or pick one of the scene's cameras.
import { THREE, buildModel, addSky, addLights, applyCamera } from "/static/common/field3d.js";
import { request } from "/static/common/page.js";

const FIT = "fit";
const FIT_DIRECTION = new THREE.Vector3(1, -0.35, 0.45).normalize(); // as the videos' auto camera

function hermite(c, q, i, s, h, out) { // position at fraction s of step i (columns c)
  const s2 = s * s, s3 = s2 * s;
  const a = 2 * s3 - 3 * s2 + 1, b = s3 - 2 * s2 + s, d = -2 * s3 + 3 * s2, e = s3 - s2;
  const j = Math.min(i + 1, c.t.length - 1);
  out.set(
    a * c.x[i] + b * h * c.vx[i] + d * c.x[j] + e * h * c.vx[j],
    a * c.y[i] + b * h * c.vy[i] + d * c.y[j] + e * h * c.vy[j],
    a * c.z[i] + b * h * c.vz[i] + d * c.z[j] + e * h * c.vz[j],
  );
  return out;
}

function lineOf(points, color, opacity) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
  const line = new THREE.Line(g, new THREE.LineBasicMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }));
  line.frustumCulled = false;
  return line;
}

function pathPoints(c, sub) { // the path, each step cut into `sub` Hermite pieces
  const n = c.t.length, out = [], p = new THREE.Vector3();
  for (let i = 0; i < n - 1; i++) {
    const h = c.t[i + 1] - c.t[i];
    for (let k = 0; k < sub; k++) { hermite(c, null, i, k / sub, h, p); out.push(p.x, p.y, p.z); }
  }
  out.push(c.x[n - 1], c.y[n - 1], c.z[n - 1]);
  return out;
}

export class View3D {
  constructor(canvas, { low = false, onTime = () => {} } = {}) {
    this.canvas = canvas;
    this.onTime = onTime;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !low, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(low ? 1 : Math.min(window.devicePixelRatio, 2));
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 5000);
    this.camera.up.set(0, 0, 1);
    this.arenas = {}; // name -> {scene, ball, desc}
    this.t = 0; this.playing = false; this.speed = 1; this.trail = true; this.loop = true;
    this.cameraName = FIT;
    this.orbit = { target: new THREE.Vector3(), dist: 30, az: 0, el: 0.4 };
    this.dirty = true;
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.listen();
    this.last = performance.now();
    requestAnimationFrame((now) => this.frame(now));
  }

  resize() {
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  async arena(name) {
    if (!this.arenas[name]) {
      this.arenas[name] = (async () => {
        const desc = await request("GET", `/api/scene/${encodeURIComponent(name)}`);
        const scene = new THREE.Scene();
        const model = buildModel(desc);
        scene.add(model.root);
        const field = desc.geoms.some((g) => !g.body); // anything but the ball: a place, lit as the game lights it
        if (field) { addSky(scene, desc); addLights(scene, desc, new THREE.Vector3(0, 9, 0)); }
        else {
          scene.background = new THREE.Color().setRGB(...(desc.sky ? desc.sky.horizon : [0.9, 0.93, 0.97]), THREE.SRGBColorSpace);
          scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.2));
          const sun = new THREE.DirectionalLight(0xffffff, 1.5); sun.position.set(-30, 40, 100); scene.add(sun);
        }
        const extras = new THREE.Group();
        scene.add(extras);
        return { scene, ball: model.bodies[desc.ball.body], radius: desc.ball.radius, desc, field, extras };
      })();
    }
    return this.arenas[name];
  }

  cameras() { return this.current ? [FIT, ...Object.keys(this.current.desc.cameras)] : [FIT]; }

  // run: the one the ball flies; overlays: earlier runs (faint lines); all as the page keeps them
  async show(run, overlays = []) {
    const a = await this.arena(run.result.scene);
    this.current = a;
    this.run = run;
    const c = run.result.columns;
    a.extras.clear();
    const sub = c.t.length < 2000 ? 8 : 1;
    this.path = pathPoints(c, sub);
    this.sub = sub;
    this.trailLine = lineOf(this.path, 0xffb020, 1);
    this.head = lineOf([0, 0, 0, 0, 0, 0], 0xffb020, 1);
    a.extras.add(this.trailLine, this.head);
    for (const o of overlays) a.extras.add(lineOf(pathPoints(o.result.columns, 1), o.color, 0.45));
    for (const m of run.result.ensemble?.members || []) a.extras.add(lineOf(pathPoints(m.columns, 1), 0x9ca3af, 0.5));
    const box = new THREE.Box3().setFromArray(this.path);
    this.box = box;
    const extent = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1);
    this.scale = run.result.ball_scale ? Math.max(1, (0.012 * extent) / run.result.ball_radius) : 1;
    a.ball.scale.setScalar(this.scale * run.result.ball_radius / a.radius);
    a.ball.visible = true;
    if (!a.field) { // free space: a floor grid under the path and the axes at the origin (x red, y green, z blue)
      const size = 10 ** Math.ceil(Math.log10(2 * Math.max(Math.abs(box.min.x), Math.abs(box.max.x), Math.abs(box.min.y), Math.abs(box.max.y), 1)));
      const grid = new THREE.GridHelper(size, 20, 0x7d8796, 0xb8c0cc);
      grid.rotation.x = Math.PI / 2;
      grid.position.z = Math.floor(box.min.z);
      const axes = new THREE.AxesHelper(extent / 3);
      a.extras.add(grid, axes);
    }
    this.fit();
    this.setTime(0);
    this.dirty = true;
  }

  fit() {
    if (!this.box) return;
    const centre = this.box.getCenter(new THREE.Vector3());
    const extent = Math.max(this.box.getSize(new THREE.Vector3()).length() / 2, 1);
    const fov = THREE.MathUtils.degToRad(this.camera.fov), aspect = this.camera.aspect || 1.6;
    const dist = (1.15 * extent) / Math.sin(Math.min(fov, fov * aspect) / 2);
    this.orbit = { target: centre, dist, az: Math.atan2(FIT_DIRECTION.y, FIT_DIRECTION.x), el: Math.asin(FIT_DIRECTION.z) };
    this.camera.near = Math.max(0.01, dist / 2000); this.camera.far = dist * 10 + extent * 4;
    this.camera.updateProjectionMatrix();
    this.applyOrbit();
  }

  applyOrbit() {
    const o = this.orbit, ce = Math.cos(o.el);
    this.camera.position.set(o.target.x + o.dist * ce * Math.cos(o.az), o.target.y + o.dist * ce * Math.sin(o.az), o.target.z + o.dist * Math.sin(o.el));
    this.camera.up.set(0, 0, 1);
    this.camera.lookAt(o.target);
    this.dirty = true;
  }

  setCamera(name) {
    this.cameraName = name;
    const cam = this.current?.desc.cameras[name];
    if (name === FIT || !cam) { this.cameraName = FIT; this.fit(); return; }
    applyCamera(this.camera, cam);
    this.camera.near = 0.05; this.camera.far = 2000; this.camera.updateProjectionMatrix();
    // orbit on from here: about the point the camera looks at, as far away as the path's centre
    const dir = new THREE.Vector3(0, 0, -1).applyQuaternion(this.camera.quaternion);
    const dist = this.box ? this.box.getCenter(new THREE.Vector3()).sub(this.camera.position).length() : 20;
    const target = this.camera.position.clone().addScaledVector(dir, dist);
    const off = this.camera.position.clone().sub(target);
    this.orbit = { target, dist, az: Math.atan2(off.y, off.x), el: Math.asin(THREE.MathUtils.clamp(off.z / dist, -1, 1)) };
    this.dirty = true;
  }

  listen() {
    const c = this.canvas;
    c.addEventListener("contextmenu", (e) => e.preventDefault());
    c.addEventListener("pointerdown", (e) => { this.drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey || e.button === 2 }; c.setPointerCapture(e.pointerId); });
    c.addEventListener("pointerup", () => { this.drag = null; });
    c.addEventListener("pointermove", (e) => {
      if (!this.drag) return;
      const dx = e.clientX - this.drag.x, dy = e.clientY - this.drag.y;
      this.drag.x = e.clientX; this.drag.y = e.clientY;
      const o = this.orbit;
      if (this.drag.pan) {
        const k = (o.dist * 2 * Math.tan(THREE.MathUtils.degToRad(this.camera.fov) / 2)) / c.clientHeight;
        const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 0), up = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 1);
        o.target.addScaledVector(right, -dx * k).addScaledVector(up, dy * k);
      } else {
        o.az -= dx * 0.008;
        o.el = THREE.MathUtils.clamp(o.el + dy * 0.008, -1.5, 1.5);
      }
      this.applyOrbit();
    });
    c.addEventListener("wheel", (e) => { e.preventDefault(); this.orbit.dist *= Math.exp(Math.sign(e.deltaY) * 0.12); this.applyOrbit(); }, { passive: false });
  }

  duration() { return this.run ? this.run.result.columns.t.at(-1) : 0; }

  setTime(t) {
    if (!this.run) return;
    const c = this.run.result.columns, n = c.t.length;
    this.t = Math.max(0, Math.min(t, this.duration()));
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (c.t[mid] <= this.t) lo = mid; else hi = mid; }
    const i = Math.min(lo, Math.max(0, n - 2)), h = n > 1 ? c.t[i + 1] - c.t[i] : 1;
    const s = n > 1 ? Math.max(0, Math.min(1, (this.t - c.t[i]) / (h || 1))) : 0;
    const a = this.current, p = hermite(c, null, i, s, h, new THREE.Vector3());
    if (n === 1) p.set(c.x[0], c.y[0], c.z[0]);
    a.ball.position.copy(p);
    const q = this.run.result.quaternion, k = 4 * i, k2 = 4 * Math.min(i + 1, n - 1);
    const q0 = new THREE.Quaternion(q[k + 1], q[k + 2], q[k + 3], q[k]), q1 = new THREE.Quaternion(q[k2 + 1], q[k2 + 2], q[k2 + 3], q[k2]);
    a.ball.quaternion.copy(q0.slerp(q1, s));
    const upto = i * this.sub + Math.floor(s * this.sub) + 1;
    this.trailLine.geometry.setDrawRange(0, this.trail ? Math.min(upto, this.path.length / 3) : 0);
    const j = 3 * Math.max(0, Math.min(upto, this.path.length / 3) - 1), hp = this.head.geometry.attributes.position;
    hp.setXYZ(0, this.path[j], this.path[j + 1], this.path[j + 2]); hp.setXYZ(1, p.x, p.y, p.z); hp.needsUpdate = true;
    this.head.visible = this.trail;
    this.index = i;
    this.dirty = true;
    this.onTime(this.t, [p.x, p.y, p.z]);
  }

  play(on = !this.playing) {
    if (on && this.t >= this.duration()) this.setTime(0);
    this.playing = on;
    this.last = performance.now();
  }

  frame(now) {
    requestAnimationFrame((n) => this.frame(n));
    const dt = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    if (this.playing && this.run) {
      let t = this.t + dt * this.speed;
      if (t >= this.duration()) {
        t = this.duration();
        if (this.loop) { this.hold = (this.hold || 0) + dt; if (this.hold > 0.8) { this.hold = 0; t = 0; } }
        else this.playing = false;
      }
      if (t !== this.t) this.setTime(t);
    }
    if (!this.dirty || !this.current) return;
    this.dirty = false;
    this.renderer.render(this.current.scene, this.camera);
  }
}
