// limms viewer: replays a plan (docs/plan-format.md) in 3D with three.js.
// Embedded by src/output/viewer.rs into viewer.html together with three.js
// and the plan; loads nothing from the network. docs/outputs.md documents
// the page, window.limmsViewer and the #selftest mode the browser test uses.

const $ = (id) => document.getElementById(id);
const stateBox = $('state');

function fail(message) {
  const box = $('error');
  box.textContent = message;
  box.style.display = 'block';
  stateBox.textContent = JSON.stringify({ error: message });
  document.title = 'limms viewer: error';
  throw new Error(message);
}
window.addEventListener('error', (e) => {
  stateBox.textContent = JSON.stringify({ error: String(e.message || e) });
});

const data = JSON.parse($('viewer-data').textContent);
const plan = data.plan;
const sc = plan.scenario;
const steps = plan.steps;
if (!steps.length) fail('the plan has no steps');

let THREE;
try {
  const src = $('three-src').textContent;
  THREE = await import(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })));
} catch (e) {
  fail('three.js did not load: ' + e);
}

// ---------------------------------------------------------------- renderer
const view = $('view');
let renderer;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
} catch (e) {
  fail('WebGL is not available in this browser: ' + e.message);
}
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setSize(view.clientWidth, view.clientHeight);
view.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf3f5f8);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2, -3, 5);
scene.add(sun);

const v3 = (p) => new THREE.Vector3(p[0], p[1], p[2]);
const UNIT_COLORS = [0x1f77b4, 0x9467bd, 0x2ca02c, 0x17becf, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22];
const COLORS = {
  ground: 0x7d8b99, air: 0x6a9fd4, goal: 0x2e9e44, box: 0xc8914b, anchor: 0xd62728,
  base: 0x222222, tip: 0xf5f5f5, connection: 0xffc400, force: 0xe4572e,
};
const FORCE_SCALE = 0.6; // metres of arrow at f_max
const kinds = {}; // kind -> number of scene objects, for window.limmsViewer.counts
function tag(obj, kind) {
  obj.userData.kind = kind;
  kinds[kind] = (kinds[kind] || 0) + 1;
  return obj;
}

// ---------------------------------------------------------------- environment
/** A convex polytope from its facet polygons: edges, and a translucent fill
 * of the faces that `fill(face)` accepts. */
function polytope(faces, color, fillOpacity, edgeOpacity, fill = () => true) {
  const group = new THREE.Group();
  const tri = [];
  const edges = [];
  for (const f of faces) {
    if (fill(f)) for (let i = 1; i + 1 < f.length; i++) tri.push(...f[0], ...f[i], ...f[i + 1]);
    for (let i = 0; i < f.length; i++) edges.push(...f[i], ...f[(i + 1) % f.length]);
  }
  if (fillOpacity > 0) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(tri, 3));
    g.computeVertexNormals();
    const m = new THREE.MeshStandardMaterial({
      color, transparent: true, opacity: fillOpacity, side: THREE.DoubleSide, depthWrite: false,
    });
    group.add(new THREE.Mesh(g, m));
  }
  const eg = new THREE.BufferGeometry();
  eg.setAttribute('position', new THREE.Float32BufferAttribute(edges, 3));
  group.add(new THREE.LineSegments(eg, new THREE.LineBasicMaterial({
    color, transparent: true, opacity: edgeOpacity,
  })));
  return group;
}

const bounds = new THREE.Box3();
// A floor: a facet whose vertices all lie at the region's lowest height.
const isFloor = (faces) => {
  const low = Math.min(...faces.flat().map((p) => p[2]));
  return (f) => f.every((p) => Math.abs(p[2] - low) < 1e-9);
};
sc.regions.forEach((r, i) => {
  const ground = r.kind === 'ground';
  const obj = ground
    ? polytope(data.regions[i], COLORS.ground, 0.45, 0.55, isFloor(data.regions[i]))
    : polytope(data.regions[i], COLORS.air, 0, 0.3);
  obj.name = r.name;
  scene.add(tag(obj, 'region'));
  for (const f of data.regions[i]) for (const p of f) bounds.expandByPoint(v3(p));
});
sc.boxes.forEach((b, i) => {
  scene.add(tag(polytope(data.goals[i], COLORS.goal, 0.18, 0.9), 'goal'));
});
sc.anchors.forEach((a) => {
  const g = new THREE.Group();
  const n = v3(a.normal).normalize();
  const plate = new THREE.Mesh(new THREE.CylinderGeometry(0.09, 0.09, 0.012, 24),
    new THREE.MeshStandardMaterial({ color: 0x555b66 }));
  plate.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);
  const dot = new THREE.Mesh(new THREE.SphereGeometry(0.025, 16, 12),
    new THREE.MeshStandardMaterial({ color: COLORS.anchor }));
  g.add(plate, dot, new THREE.ArrowHelper(n, new THREE.Vector3(), 0.16, COLORS.anchor, 0.05, 0.03));
  g.position.copy(v3(a.position));
  scene.add(tag(g, a.surface === 'wall' ? 'wall_anchor' : 'ground_anchor'));
  bounds.expandByPoint(v3(a.position));
});
{
  const grid = new THREE.GridHelper(10, 50, 0xb8c0cc, 0xdde2e8);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = -0.001;
  scene.add(grid);
}

// ---------------------------------------------------------------- boxes
const boxes = sc.boxes.map((b) => {
  const geo = new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]);
  const mesh = new THREE.Mesh(geo, new THREE.MeshStandardMaterial({ color: COLORS.box }));
  mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo),
    new THREE.LineBasicMaterial({ color: 0x5a3d1c })));
  scene.add(tag(mesh, 'box'));
  return mesh;
});
// The boxes as MuJoCo simulated them (`limms simulate`: simulation.json
// beside the plan), when the page was rendered with one: a translucent
// ghost per box at its simulated centre, linear between the knot samples.
const simulation = data.simulation || null;
const SIM_COLOR = 0x3b6fd8;
const simBoxes = simulation ? simulation.boxes.map((r, i) => {
  const b = sc.boxes[i];
  const geo = new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]);
  const mesh = new THREE.Mesh(geo, new THREE.MeshStandardMaterial({
    color: SIM_COLOR, transparent: true, opacity: 0.35, depthWrite: false,
  }));
  mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geo),
    new THREE.LineBasicMaterial({ color: SIM_COLOR, transparent: true, opacity: 0.8 })));
  scene.add(tag(mesh, 'sim_box'));
  return mesh;
}) : [];

// ---------------------------------------------------------------- units
const Y = new THREE.Vector3(0, 1, 0);
function placeBetween(mesh, a, b) {
  const d = new THREE.Vector3().subVectors(b, a);
  const len = d.length();
  mesh.position.addVectors(a, b).multiplyScalar(0.5);
  if (len > 1e-9) mesh.quaternion.setFromUnitVectors(Y, d.divideScalar(len));
  mesh.scale.set(1, Math.max(len, 1e-6), 1);
}
const units = [];
for (let l = 0; l < sc.units.count; l++) {
  const color = UNIT_COLORS[l % UNIT_COLORS.length];
  const group = tag(new THREE.Group(), 'unit');
  const linkMat = new THREE.MeshStandardMaterial({ color });
  const jointMat = new THREE.MeshStandardMaterial({ color: 0xdfe3ea });
  const links = [];
  for (let j = 0; j < 7; j++) {
    const m = new THREE.Mesh(new THREE.CylinderGeometry(0.022, 0.022, 1, 14), linkMat);
    links.push(m);
    group.add(m);
  }
  const joints = [];
  for (let j = 1; j <= 6; j++) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.03, 16, 12), jointMat);
    joints.push(m);
    group.add(m);
  }
  const base = new THREE.Mesh(new THREE.BoxGeometry(0.075, 0.075, 0.075),
    new THREE.MeshStandardMaterial({ color: COLORS.base }));
  const tip = new THREE.Mesh(new THREE.ConeGeometry(0.05, 0.1, 20),
    new THREE.MeshStandardMaterial({ color: COLORS.tip }));
  const ringMat = new THREE.MeshStandardMaterial({ color: COLORS.connection, emissive: 0x806000 });
  const rings = [0, 1].map(() => new THREE.Mesh(new THREE.TorusGeometry(0.07, 0.014, 10, 32), ringMat));
  group.add(base, tip, ...rings);
  scene.add(group);
  units.push({ group, links, joints, base, tip, rings, frames: [] });
}
for (const s of steps) {
  for (const u of s.units) for (const f of u.frames) bounds.expandByPoint(v3(f.position));
  for (const b of s.boxes) bounds.expandByPoint(v3(b.position));
}

// Force arrows: a shaft and a head, drawn on top of everything so a short
// arrow inside a box or behind a unit stays visible.
const arrows = [];
const arrowMat = new THREE.MeshBasicMaterial({ color: COLORS.force, depthTest: false, transparent: true, opacity: 0.9 });
function arrow(i) {
  while (arrows.length <= i) {
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.012, 0.012, 1, 10), arrowMat);
    const head = new THREE.Mesh(new THREE.ConeGeometry(0.035, 1, 14), arrowMat);
    const a = new THREE.Group();
    a.add(shaft, head);
    a.userData = { shaft, head };
    a.renderOrder = shaft.renderOrder = head.renderOrder = 10;
    scene.add(a);
    arrows.push(a);
  }
  return arrows[i];
}
/** Points arrow `a` from `from` along `dir` (unit) with total length `len`. */
function aim(a, from, dir, len) {
  const head = Math.min(0.08, len * 0.4);
  const body = len - head;
  a.position.copy(from);
  a.quaternion.setFromUnitVectors(Y, dir);
  a.userData.shaft.scale.set(1, Math.max(body, 1e-6), 1);
  a.userData.shaft.position.set(0, body / 2, 0);
  a.userData.head.scale.set(1, head, 1);
  a.userData.head.position.set(0, body + head / 2, 0);
}

// ---------------------------------------------------------------- camera
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 200);
camera.up.set(0, 0, 1);
const target = bounds.getCenter(new THREE.Vector3());
const radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 0.5);
const orbit = { r: radius * 2.3, az: -Math.PI / 2 + 0.35, el: 0.42 };
function placeCamera() {
  const c = Math.cos(orbit.el);
  camera.position.set(
    target.x + orbit.r * c * Math.cos(orbit.az),
    target.y + orbit.r * c * Math.sin(orbit.az),
    target.z + orbit.r * Math.sin(orbit.el));
  camera.lookAt(target);
}
function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
let drag = null;
renderer.domElement.addEventListener('pointerdown', (e) => {
  drag = { x: e.clientX, y: e.clientY, pan: e.button !== 0 || e.shiftKey };
  renderer.domElement.setPointerCapture(e.pointerId);
});
renderer.domElement.addEventListener('pointermove', (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX; drag.y = e.clientY;
  if (drag.pan) {
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 1);
    const k = orbit.r * 0.0015;
    target.addScaledVector(right, -dx * k).addScaledVector(up, dy * k);
  } else {
    orbit.az -= dx * 0.008;
    orbit.el = Math.min(1.5, Math.max(-1.5, orbit.el + dy * 0.008));
  }
  dirty = true;
});
renderer.domElement.addEventListener('pointerup', () => { drag = null; });
renderer.domElement.addEventListener('contextmenu', (e) => e.preventDefault());
renderer.domElement.addEventListener('wheel', (e) => {
  e.preventDefault();
  orbit.r = Math.min(100, Math.max(0.2, orbit.r * Math.exp(e.deltaY * 0.001)));
  dirty = true;
}, { passive: false });
window.addEventListener('resize', () => { resize(); dirty = true; });

// ---------------------------------------------------------------- time
const knotTimes = steps.map((s) => s.time);
const duration = knotTimes[knotTimes.length - 1];
let now = 0;
let dirty = true;

/** The knot k with time[k] ≤ t (the last knot at the end) and the fraction s
 * of the step k → k+1 (per-step dt) that has passed. */
function locate(t) {
  let k = 0;
  while (k + 1 < steps.length && knotTimes[k + 1] <= t + 1e-9) k++;
  if (k + 1 >= steps.length) return { k, s: 0 };
  const dt = steps[k].dt || (knotTimes[k + 1] - knotTimes[k]);
  return { k, s: dt > 0 ? Math.min(1, Math.max(0, (t - knotTimes[k]) / dt)) : 0 };
}
const lerp = (a, b, s) => [0, 1, 2].map((i) => a[i] + (b[i] - a[i]) * s);

/** Box centre at fraction s of step k: a flying box follows the exact
 * constant-acceleration parabola through both knots (v at knot k given);
 * otherwise linear, like the units holding it. */
function boxAt(b, k, s) {
  const a = steps[k].boxes[b];
  if (s === 0 || k + 1 >= steps.length) return a.position;
  const c = steps[k + 1].boxes[b];
  if (a.mode !== 'free') return lerp(a.position, c.position, s);
  const dt = steps[k].dt;
  const tau = s * dt;
  return [0, 1, 2].map((i) => {
    const acc = 2 * (c.position[i] - a.position[i] - a.velocity[i] * dt) / (dt * dt);
    return a.position[i] + a.velocity[i] * tau + 0.5 * acc * tau * tau;
  });
}

// The refined gait (gait.json), when the page was rendered with one: within
// a segment the box and the legs follow its sub-steps, linearly between them.
const gait = data.gait || null;
/** {seg, i, a, b, s}: the sub-steps a = i and b = i + 1 around t and the
 * fraction s between them, or null outside every refined segment. */
function gaitAt(t) {
  if (!gait) return null;
  for (const seg of gait.segments) {
    const sub = seg.substeps;
    if (!sub.length || t < sub[0].time - 1e-9 || t > sub[sub.length - 1].time + 1e-9) continue;
    let i = 0;
    while (i + 1 < sub.length && sub[i + 1].time <= t + 1e-12) i++;
    if (i + 1 >= sub.length) return { seg, i, a: sub[i], b: sub[i], s: 0 };
    const s = (t - sub[i].time) / (sub[i + 1].time - sub[i].time);
    return { seg, i, a: sub[i], b: sub[i + 1], s: Math.min(1, Math.max(0, s)) };
  }
  return null;
}
function gaitLabel(g) {
  if (!g) return '';
  const up = g.a.swing_unit === null ? 'all feet down' : `unit ${g.a.swing_unit} swinging`;
  return `\ngait: sub-step ${g.i + 1}/${g.seg.substeps.length} (${g.a.kind}), ${up}, stability margin ${g.a.margin.toFixed(3)} m`;
}

function faceOffset(size, face) {
  return [[size[0] / 2, 0, 0], [-size[0] / 2, 0, 0], [0, size[1] / 2, 0], [0, -size[1] / 2, 0]][face] || [0, 0, 0];
}

function modeLabel(k) {
  const st = steps[k];
  const parts = st.boxes.map((b, i) => `${sc.boxes[i].name} ${b.mode}`);
  st.units.forEach((u, l) => parts.push(`unit ${l} ${u.mode}`));
  return `t=${k}: ` + parts.join(', ');
}
function targetName(to) {
  if (to.kind === 'wall_anchor') return `anchor ${sc.anchors[to.anchor] ? sc.anchors[to.anchor].name : to.anchor}`;
  if (to.kind === 'box_anchor') return `${sc.boxes[to.box] ? sc.boxes[to.box].name : 'box ' + to.box} face ${to.face} (${to.contact})`;
  if (to.kind === 'unit') return `unit ${to.unit} ${to.end}`;
  return to.kind;
}
function connectionLabel(k) {
  const parts = [];
  steps[k].units.forEach((u, l) => {
    for (const c of u.connections) parts.push(`unit ${l} ${c.end} → ${targetName(c.to)}`);
  });
  const f = steps[k].forces.map((c) => {
    const n = Math.hypot(...c.force);
    return `unit ${c.unit} on ${sc.boxes[c.box] ? sc.boxes[c.box].name : c.box} face ${c.face}: ${n.toFixed(2)} N`;
  });
  return (parts.length ? 'latched: ' + parts.join('; ') : 'no connections') +
    (f.length ? ' | forces: ' + f.join('; ') : '');
}

function update(t) {
  now = Math.min(duration, Math.max(0, Number(t) || 0));
  const { k, s } = locate(now);
  const next = Math.min(k + 1, steps.length - 1);
  const g = gaitAt(now);
  units.forEach((u, l) => {
    const a = steps[k].units[l].frames, b = steps[next].units[l].frames;
    const leg = g ? g.seg.legs.findIndex((x) => x.unit === l) : -1;
    u.frames = leg >= 0
      ? g.a.legs[leg].points.map((p, j) => lerp(p, g.b.legs[leg].points[j], g.s))
      : a.map((f, j) => lerp(f.position, b[j].position, s));
    const p = u.frames.map(v3);
    u.links.forEach((m, j) => placeBetween(m, p[j], p[j + 1]));
    u.joints.forEach((m, j) => m.position.copy(p[j + 1]));
    u.base.position.copy(p[0]);
    u.base.quaternion.setFromUnitVectors(Y, new THREE.Vector3().subVectors(p[0], p[1]).normalize());
    placeBetween(u.tip, p[6], p[7]);
    u.tip.scale.set(1, 1, 1);
    u.tip.position.copy(p[7]);
    const conn = steps[k].units[l].connections;
    ['base', 'tip'].forEach((end, e) => {
      const ring = u.rings[e];
      ring.visible = conn.some((c) => c.end === end);
      const [at, inner] = e === 0 ? [p[0], p[1]] : [p[7], p[6]];
      ring.position.copy(at);
      ring.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1),
        new THREE.Vector3().subVectors(at, inner).normalize());
    });
  });
  const boxPos = sc.boxes.map((b, i) => (g && g.seg.box === i ? lerp(g.a.body, g.b.body, g.s) : boxAt(i, k, s)));
  boxes.forEach((m, i) => m.position.copy(v3(boxPos[i])));
  simBoxes.forEach((m, i) => {
    const smp = simulation.boxes[i].samples;
    m.position.copy(v3(lerp(smp[k].position, smp[next].position, s)));
  });
  let n = 0;
  for (const c of steps[k].forces) {
    const mag = Math.hypot(...c.force);
    const size = sc.boxes[c.box] ? sc.boxes[c.box].size : [0, 0, 0];
    const o = faceOffset(size, c.face);
    const at = v3(boxPos[c.box] || [0, 0, 0]).add(v3(o));
    const a = arrow(n++);
    a.visible = mag > 1e-9;
    if (!a.visible) continue;
    aim(a, at, v3(c.force).divideScalar(mag), Math.max(FORCE_SCALE * mag / sc.limits.force_max, 0.03));
  }
  for (let i = n; i < arrows.length; i++) arrows[i].visible = false;
  slider.value = String(now);
  $('clock').textContent = `${now.toFixed(3)} s / ${duration.toFixed(2)} s`;
  $('modes').textContent = `${modeLabel(k)}   (knot time ${knotTimes[k].toFixed(3)} s, dt ${steps[k].dt === null ? '–' : steps[k].dt + ' s'})\n${connectionLabel(k)}${gaitLabel(g)}`;
  $('modes').style.whiteSpace = 'pre-wrap';
  dirty = true;
}

// ---------------------------------------------------------------- UI
const slider = $('slider');
slider.max = String(duration);
slider.addEventListener('input', () => { pause(); update(slider.value); render(); });
let playing = false;
let last = 0;
function play() {
  if (now >= duration) update(0);
  playing = true; last = performance.now(); $('play').innerHTML = '<b>&#x2016;</b>';
}
function pause() { playing = false; $('play').innerHTML = '&#x25B6;'; }
function stepTo(dir) {
  pause();
  const { k, s } = locate(now);
  const target = dir < 0 ? (s > 0 ? k : k - 1) : k + 1;
  update(knotTimes[Math.min(steps.length - 1, Math.max(0, target))]);
}
$('play').addEventListener('click', () => (playing ? pause() : play()));
$('prev').addEventListener('click', () => stepTo(-1));
$('next').addEventListener('click', () => stepTo(1));
window.addEventListener('keydown', (e) => {
  if (e.key === ' ') { e.preventDefault(); playing ? pause() : play(); }
  if (e.key === 'ArrowLeft') stepTo(-1);
  if (e.key === 'ArrowRight') stepTo(1);
});

function swatch(color, style) {
  const hex = '#' + color.toString(16).padStart(6, '0');
  return `<span class="sw" style="${style.replace(/C/g, hex)}"></span>`;
}
{
  const rows = [
    [swatch(COLORS.ground, 'background:C;opacity:.35;border:1px solid C'), 'ground region (floor)'],
    [swatch(COLORS.air, 'border:1px dashed C'), 'air region'],
    [swatch(COLORS.goal, 'background:C;opacity:.4;border:1px solid C'), 'box goal region'],
    [swatch(COLORS.box, 'background:C'), 'box'],
    ...(simulation ? [[swatch(SIM_COLOR, 'background:C;opacity:.4;border:1px solid C'),
      `box simulated by MuJoCo (limms simulate: ${simulation.passed ? 'agrees' : 'DISAGREES'})`]] : []),
    [swatch(COLORS.anchor, 'background:C;border-radius:6px;width:12px'), 'wall anchor (arrow: normal)'],
    ...units.map((u, l) => [swatch(UNIT_COLORS[l % UNIT_COLORS.length], 'background:C;height:5px'), `unit ${l} links, joints`]),
    [swatch(COLORS.base, 'background:C;width:12px'), 'base latch (cube)'],
    [swatch(0x999999, 'width:0;height:0;border-left:7px solid transparent;border-right:7px solid transparent;border-bottom:12px solid C;background:none'), 'tip latch (cone)'],
    [swatch(COLORS.connection, 'border:3px solid C;border-radius:8px;width:10px;height:10px'), 'latched end'],
    [swatch(COLORS.force, 'background:C;height:3px'), `contact force, ${FORCE_SCALE} m = f_max ${sc.limits.force_max} N`],
  ];
  $('legend').innerHTML = rows.map(([s, t]) => `<div>${s}<span>${t}</span></div>`).join('');
  const esc = (x) => String(x).replace(/[&<>]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;' })[c]);
  const check = plan.check.passed
    ? `<span class="ok">check passed</span> (max violation ${plan.check.max_violation.toExponential(2)})`
    : `<span class="bad">check FAILED</span> (max violation ${Number(plan.check.max_violation).toExponential(2)})`;
  $('info').innerHTML = `<h1>${esc(sc.name)}</h1><div>${esc(sc.description)}</div>` +
    `<div>${steps.length} knots, ${sc.units.count} unit(s), ${sc.boxes.length} box(es) · ${check}` +
    `${plan.complete ? '' : ' · <span class="bad">incomplete</span>'}</div>` +
    '<div style="color:#667">drag: rotate · shift/right-drag: pan · wheel: zoom</div>';
}

function render() {
  placeCamera();
  renderer.render(scene, camera);
  dirty = false;
}
function frame(t) {
  if (playing) {
    const speed = Number($('speed').value) || 1;
    update(now + (t - last) / 1000 * speed);
    last = t;
    if (now >= duration) pause();
  }
  if (dirty) render();
  requestAnimationFrame(frame);
}

// ---------------------------------------------------------------- test API
function canvasStats() {
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let sum = 0, sq = 0;
  const n = w * h;
  for (let i = 0; i < px.length; i += 4) {
    const y = 0.299 * px[i] + 0.587 * px[i + 1] + 0.114 * px[i + 2];
    sum += y; sq += y * y;
  }
  const mean = sum / n;
  return { width: w, height: h, mean, std: Math.sqrt(Math.max(0, sq / n - mean * mean)) };
}
const api = {
  /** Objects in the scene, by kind (regions, boxes, units, anchors, goals). */
  counts: {
    units: kinds.unit || 0, boxes: kinds.box || 0, regions: kinds.region || 0,
    goals: kinds.goal || 0, sim_boxes: kinds.sim_box || 0, wall_anchors: kinds.wall_anchor || 0,
    ground_anchors: kinds.ground_anchor || 0, steps: steps.length,
    gait_substeps: gait ? gait.segments.reduce((n, seg) => n + seg.substeps.length, 0) : 0,
  },
  duration,
  knotTimes,
  /** Shows time t (s), interpolating between knots; returns the state. */
  setTime(t) { pause(); update(t); render(); return api.state(); },
  /** Shows knot k. */
  setStep(k) { return api.setTime(knotTimes[Math.min(steps.length - 1, Math.max(0, k | 0))]); },
  time: () => now,
  step: () => locate(now).k,
  label: () => modeLabel(locate(now).k),
  /** Current (interpolated) frame positions [unit][frame 0..7][xyz], m. */
  jointPositions: () => units.map((u) => u.frames.map((p) => p.slice())),
  boxPositions: () => boxes.map((m) => [m.position.x, m.position.y, m.position.z]),
  /** Current simulated box centres (simulation.json), [] without one. */
  simBoxPositions: () => simBoxes.map((m) => [m.position.x, m.position.y, m.position.z]),
  visibleForces: () => arrows.filter((a) => a.visible).length,
  /** The gait sub-step shown: {substep, swing_unit, margin}, or null. */
  gaitState: () => {
    const g = gaitAt(now);
    return g ? { substep: g.i, swing_unit: g.a.swing_unit, margin: g.a.margin } : null;
  },
  play, pause,
  state: () => ({
    time: now, step: locate(now).k, label: modeLabel(locate(now).k),
    units: api.jointPositions(), boxes: api.boxPositions(), sim_boxes: api.simBoxPositions(),
    forces: api.visibleForces(),
    gait: api.gaitState(),
  }),
  canvasStats,
};
window.limmsViewer = api;

resize();
update(0);
render();
requestAnimationFrame(frame);

// #selftest=t1,t2,…: move the slider to each time (through its input event),
// record the state, and write everything into the #state element for a test that
// reads the DOM (chromium --dump-dom). The last time stays on screen.
const m = /^#selftest(?:=([-0-9.,e]*))?$/.exec(location.hash);
if (m) {
  const times = (m[1] || '').split(',').filter((x) => x !== '').map(Number);
  const samples = times.map((t) => {
    slider.value = String(t);
    slider.dispatchEvent(new Event('input'));
    return api.state();
  });
  render();
  stateBox.textContent = JSON.stringify({
    ok: true, counts: api.counts, duration, knot_times: knotTimes,
    samples, canvas: canvasStats(), webgl: renderer.capabilities.isWebGL2 ? 2 : 1,
  });
  document.title = 'limms viewer: selftest done';
}
