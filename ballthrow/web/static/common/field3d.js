// Draws a compiled MuJoCo model, as served by /api/scene and /api/props, with three.js.
// The world stays MuJoCo's (z up); cameras come from the model's own cameras.
import * as THREE from "/static/vendor/three/three.module.js";

const quat = (q) => new THREE.Quaternion(q[1], q[2], q[3], q[0]); // MuJoCo w,x,y,z -> three x,y,z,w
const srgb = (rgba) => new THREE.Color().setRGB(rgba[0], rgba[1], rgba[2], THREE.SRGBColorSpace);

function geometryOf(g, meshes) {
  const s = g.size;
  let geo;
  switch (g.type) {
    case "plane": geo = new THREE.PlaneGeometry(2 * s[0], 2 * s[1]); break;
    case "box": geo = new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]); break;
    case "sphere": geo = new THREE.SphereGeometry(s[0], 32, 16); break;
    case "ellipsoid": geo = new THREE.SphereGeometry(1, 32, 16); geo.scale(s[0], s[1], s[2]); break;
    case "capsule": geo = new THREE.CapsuleGeometry(s[0], 2 * s[1], 8, 16); geo.rotateX(Math.PI / 2); break;
    case "cylinder": geo = new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 40); geo.rotateX(Math.PI / 2); break;
    case "mesh": {
      const m = meshes[g.mesh];
      geo = new THREE.BufferGeometry();
      geo.setAttribute("position", new THREE.Float32BufferAttribute(m.vertices, 3));
      geo.setIndex(m.faces);
      geo.computeVertexNormals();
      break;
    }
    default: return null;
  }
  return geo;
}

function materialOf(g, textures, cache) {
  const key = JSON.stringify([g.rgba, g.texture, g.specular, g.shininess, g.emission]);
  if (cache.has(key)) return cache.get(key);
  const opts = {
    color: srgb(g.rgba), roughness: 1 - 0.6 * (g.shininess ?? 0.5) * Math.min(1, (g.specular ?? 0.5) * 2),
    metalness: 0, transparent: g.rgba[3] < 1, opacity: g.rgba[3], depthWrite: g.rgba[3] >= 0.99,
  };
  if (g.texture) {
    const tex = new THREE.TextureLoader().load(textures[g.texture.name]);
    tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
    tex.repeat.set(g.texture.repeat[0], g.texture.repeat[1]);
    tex.colorSpace = THREE.SRGBColorSpace;
    tex.anisotropy = 8;
    opts.map = tex;
    opts.color = new THREE.Color(1, 1, 1);
  }
  if (g.type === "mesh") { opts.flatShading = true; opts.side = THREE.DoubleSide; } // faceted, and wound either way
  const mat = new THREE.MeshStandardMaterial(opts);
  if (g.group === 1 && g.type !== "mesh" && g.size[2] !== undefined && g.size[2] < 0.003) {
    mat.polygonOffset = true; mat.polygonOffsetFactor = -2; mat.polygonOffsetUnits = -2; // paint on the ground
  }
  cache.set(key, mat);
  return mat;
}

// Build every geom of a described model; geoms on moving bodies go into one group per body.
export function buildModel(desc, { skip = () => false } = {}) {
  const root = new THREE.Group();
  const bodies = {};
  const byName = {};
  const cache = new Map();
  for (const g of desc.geoms) {
    if (skip(g)) continue;
    const geo = geometryOf(g, desc.meshes);
    if (!geo) continue;
    const mesh = new THREE.Mesh(geo, materialOf(g, desc.textures, cache));
    mesh.position.set(...g.pos);
    mesh.quaternion.copy(quat(g.quat));
    const flat = g.type === "plane" || g.name === "infield_skin" || g.group === 2;
    mesh.castShadow = g.shadow && !flat && !(g.size[2] !== undefined && g.size[2] < 0.003);
    mesh.receiveShadow = g.group !== 2;
    mesh.name = g.name;
    mesh.renderOrder = g.type === "plane" ? 0 : g.name === "infield_skin" ? 1 : 2;
    if (g.body) {
      if (!bodies[g.body]) { bodies[g.body] = new THREE.Group(); bodies[g.body].name = g.body; root.add(bodies[g.body]); }
      bodies[g.body].add(mesh);
    } else {
      root.add(mesh);
    }
    byName[g.name] = mesh;
  }
  return { root, bodies, byName };
}

export function addSky(scene, desc) {
  const zen = srgb(desc.sky ? desc.sky.zenith : [0.4, 0.6, 0.9]);
  const hor = srgb(desc.sky ? desc.sky.horizon : [0.85, 0.9, 0.97]);
  const mat = new THREE.ShaderMaterial({
    side: THREE.BackSide, depthWrite: false, fog: false,
    uniforms: { zenith: { value: zen }, horizon: { value: hor } },
    vertexShader: "varying vec3 vDir; void main(){ vDir = normalize(position); gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }",
    fragmentShader: "uniform vec3 zenith; uniform vec3 horizon; varying vec3 vDir; void main(){ float h = clamp(vDir.z * 2.5, 0.0, 1.0); gl_FragColor = vec4(mix(horizon, zenith, pow(h, 0.7)), 1.0); }",
  });
  const sky = new THREE.Mesh(new THREE.SphereGeometry(1500, 32, 16), mat);
  sky.renderOrder = -1;
  scene.add(sky);
  scene.fog = new THREE.Fog(hor, 90, 600);
}

export function addLights(scene, desc, target) {
  const hl = desc.headlight || { ambient: [0.3, 0.3, 0.3] };
  scene.add(new THREE.HemisphereLight(srgb([0.75, 0.82, 0.95]), srgb([0.42, 0.36, 0.27]), 1.5 * (hl.ambient[0] / 0.3)));
  for (const l of desc.lights) {
    if (!l.directional) continue;
    const light = new THREE.DirectionalLight(srgb(l.diffuse), 3.2 * Math.max(...l.diffuse));
    const dir = new THREE.Vector3(...l.dir).normalize();
    light.target.position.copy(target);
    light.position.copy(target).addScaledVector(dir, -60);
    if (l.castshadow) {
      light.castShadow = true;
      light.shadow.mapSize.set(2048, 2048);
      const c = light.shadow.camera;
      c.left = -26; c.right = 26; c.top = 26; c.bottom = -26; c.near = 1; c.far = 160;
      light.shadow.bias = -0.0004;
      light.shadow.normalBias = 0.02;
      light.shadow.radius = 4;
    }
    scene.add(light, light.target);
  }
}

export function applyCamera(camera, cam) {
  camera.position.set(...cam.pos);
  camera.quaternion.copy(quat(cam.quat)); // both look along their -z with +y up in the image
  camera.fov = cam.fovy;
  camera.updateProjectionMatrix();
}

// A body's pose between samples i and i + 1 of a flat [x y z qw qx qy qz] per sample array, at
// fraction s: the position interpolated linearly, the orientation slerped.
const _q0 = new THREE.Quaternion(), _q1 = new THREE.Quaternion();
export function setPose(group, a, i, s) {
  const p = 7 * i, n = Math.min(p + 7, a.length - 7);
  group.position.set(a[p] + (a[n] - a[p]) * s, a[p + 1] + (a[n + 1] - a[p + 1]) * s, a[p + 2] + (a[n + 2] - a[p + 2]) * s);
  _q0.set(a[p + 4], a[p + 5], a[p + 6], a[p + 3]);
  _q1.set(a[n + 4], a[n + 5], a[n + 6], a[n + 3]);
  group.quaternion.slerpQuaternions(_q0, _q1, s);
}

// A prop's animation: every body's pose per frame; pose(t) sets the body groups.
export function animator(desc, bodies) {
  const a = desc.animation;
  return {
    duration: a.duration, releaseT: a.release_t, hand: a.hand, releaseHand: a.release_hand,
    pose(t) {
      const f = Math.max(0, Math.min(a.frames - 1, t * a.fps));
      const i = Math.min(Math.floor(f), a.frames - 2), s = f - i;
      for (const [name, g] of Object.entries(bodies)) if (a.bodies[name]) setPose(g, a.bodies[name], i, s);
    },
  };
}

// A served flight {t, x, y, z, q (w x y z per sample)} played on the page's clock.
// sampleIndex: the sample i and fraction s at time t, walking on from cursor.i (a flight plays forward).
export function sampleIndex(ts, t, cursor) {
  let i = cursor.i || 0;
  while (i < ts.length - 2 && ts[i + 1] <= t) i++;
  cursor.i = i;
  return [i, Math.max(0, Math.min(1, (t - ts[i]) / Math.max(1e-9, ts[i + 1] - ts[i])))];
}

// placeBall: the ball between samples i and i + 1, its seams turned as the server turned them.
export function placeBall(ball, tr, i, s) {
  ball.position.set(tr.x[i] + (tr.x[i + 1] - tr.x[i]) * s, tr.y[i] + (tr.y[i + 1] - tr.y[i]) * s, tr.z[i] + (tr.z[i + 1] - tr.z[i]) * s);
  const q = tr.q, k = 4 * i;
  _q0.set(q[k + 1], q[k + 2], q[k + 3], q[k]);
  _q1.set(q[k + 5], q[k + 6], q[k + 7], q[k + 4]);
  ball.quaternion.slerpQuaternions(_q0, _q1, s);
}

// The flight's trail: the samples so far and the ball's point now. show() writes only the samples
// it has not written yet (and the moving head), clear() hides it for the next flight.
export function flightTrail(scene, capacity, color, opacity) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(3 * capacity), 3));
  geometry.setDrawRange(0, 0);
  const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color, transparent: true, opacity }));
  line.frustumCulled = false;
  scene.add(line);
  let written = 0; // samples 0 .. written - 1 hold the flight's own points
  return {
    clear() { geometry.setDrawRange(0, 0); written = 0; },
    show(tr, i, head) {
      const pos = geometry.attributes.position, n = Math.min(i + 1, capacity - 1);
      if (n < written) written = 0; // a new flight
      for (let j = written; j < n; j++) pos.setXYZ(j, tr.x[j], tr.y[j], tr.z[j]);
      written = n;
      pos.setXYZ(n, head.x, head.y, head.z);
      pos.needsUpdate = true;
      geometry.setDrawRange(0, n + 1);
    },
  };
}

export { THREE, quat };
