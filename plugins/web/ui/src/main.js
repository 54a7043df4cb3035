// The PAMoR live web view (docs/web.md): the G1 in 3D, a valence-arousal pad, the prompt,
// guidance and hold / resume / reset, live plots, and motion CSVs opened by drag and drop.
// It talks to `pamor serve --http` over one WebSocket (/ws); messages are in plugins/web's
// include/pamor/web/messages.hpp and command_json.hpp.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';
import uPlot from 'uplot';

// Russell's eight emotions, one per 45-degree wedge, at the wedge centres (degrees from +valence
// towards +arousal): the same table as tools/pamor/study_score.hpp.
const EMOTIONS = [
  ['happy', 22.5], ['excited', 67.5], ['tense', 112.5], ['distressed', 157.5],
  ['sad', 202.5], ['bored', 247.5], ['relaxed', 292.5], ['content', 337.5],
];
const EMOTION_RADIUS = 0.8;  // where a click on an emotion's label commands it
const COMMANDS_PER_SECOND = 10;  // while dragging (the server allows 20)
const PLOT_PRIMITIVES = 150;

const token = new URLSearchParams(location.search).get('token');
const withToken = (path) => (token ? `${path}${path.includes('?') ? '&' : '?'}token=${encodeURIComponent(token)}` : path);

// What the page knows, readable by tests and the console.
const state = {
  connected: false, hello: null, frames: 0, lastFrame: null, primitives: [],
  commanded: { valence: 0, arousal: 0 }, measured: { valence: 0, arousal: 0 },
  errors: [], mode: 'live', robotLoaded: false, file: null,
};
window.pamorView = { state, command: (c) => send(c), emotionPoint };

const $ = (id) => document.getElementById(id);

// --- 3D view -----------------------------------------------------------------------------------
const viewEl = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
viewEl.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf2f3f5);
const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
camera.position.set(2.6, 1.6, 2.6);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0.8, 0);
controls.update();
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(3, 6, 2);
scene.add(sun);
scene.add(new THREE.GridHelper(10, 20, 0x888888, 0xcccccc));
// The robot's world is z-up (ROS); three.js is y-up.
const world = new THREE.Group();
world.rotation.x = -Math.PI / 2;
scene.add(world);
let robot = null;
const trail = { points: [], max: 400 };
const trailGeometry = new THREE.BufferGeometry();
const trailLine = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: 0x1f77b4 }));
world.add(trailLine);

function resize() {
  const w = viewEl.clientWidth, h = viewEl.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

const loader = new URDFLoader();
loader.packages = '';
// Every request (the URDF and its meshes) carries the token, when there is one.
loader.manager.setURLModifier((url) => (url.startsWith('data:') || url.startsWith('blob:') ? url : withToken(url)));
loader.load('robot/g1_29dof_rev_1_0.urdf', (r) => {
  robot = r;
  robot.traverse((o) => {
    if (o.isMesh) o.material = new THREE.MeshStandardMaterial({ color: 0xb8bcc4, metalness: 0.2, roughness: 0.6 });
  });
  world.add(robot);
  state.robotLoaded = true;
  if (state.lastFrame) pose(state.lastFrame);
}, undefined, (e) => error(`robot model: ${e}`));

function pose(f) {
  if (!robot) return;
  robot.position.set(f.root[0], f.root[1], f.root[2]);
  robot.quaternion.set(f.quat[0], f.quat[1], f.quat[2], f.quat[3]);
  const joints = state.hello ? state.hello.joints : null;
  if (joints) for (let i = 0; i < joints.length; ++i) if (robot.joints[joints[i]]) robot.joints[joints[i]].setJointValue(f.q[i]);
  if ($('trail').checked) {
    trail.points.push(new THREE.Vector3(f.root[0], f.root[1], 0.002));
    if (trail.points.length > trail.max) trail.points.shift();
    trailGeometry.setFromPoints(trail.points);
  }
  trailLine.visible = $('trail').checked;
}

function animate() {
  requestAnimationFrame(animate);
  renderer.render(scene, camera);
}
animate();

// --- the valence-arousal pad -------------------------------------------------------------------
const pad = $('pad');
const padCtx = pad.getContext('2d');
function emotionPoint(name) {
  const e = EMOTIONS.find((x) => x[0] === name);
  const a = (e[1] * Math.PI) / 180;
  return { valence: EMOTION_RADIUS * Math.cos(a), arousal: EMOTION_RADIUS * Math.sin(a) };
}
const padSize = () => pad.width;
const toPad = (v, a) => [(0.5 + 0.45 * v) * padSize(), (0.5 - 0.45 * a) * padSize()];
const fromPad = (x, y) => {
  const v = ((x / padSize()) - 0.5) / 0.45, a = (0.5 - (y / padSize())) / 0.45;
  return { valence: Math.max(-1, Math.min(1, v)), arousal: Math.max(-1, Math.min(1, a)) };
};
function drawPad() {
  const s = padSize(), c = padCtx;
  c.clearRect(0, 0, s, s);
  c.strokeStyle = '#bbb';
  c.lineWidth = 1;
  c.beginPath();
  c.arc(s / 2, s / 2, 0.45 * s, 0, 2 * Math.PI);
  c.moveTo(0.05 * s, s / 2); c.lineTo(0.95 * s, s / 2);
  c.moveTo(s / 2, 0.05 * s); c.lineTo(s / 2, 0.95 * s);
  for (let k = 0; k < 8; ++k) {  // the wedge boundaries
    const a = (k * Math.PI) / 4;
    c.moveTo(s / 2, s / 2);
    c.lineTo(s / 2 + 0.45 * s * Math.cos(a), s / 2 - 0.45 * s * Math.sin(a));
  }
  c.stroke();
  c.fillStyle = '#555';
  c.font = '12px sans-serif';
  c.textAlign = 'center';
  for (const [name] of EMOTIONS) {
    const p = emotionPoint(name);
    const [x, y] = toPad(p.valence, p.arousal);
    c.fillText(name, x, y + 4);
  }
  c.fillText('valence →', 0.86 * s, s / 2 - 6);
  c.fillText('arousal ↑', s / 2 + 34, 0.06 * s);
  const [mx, my] = toPad(state.measured.valence, state.measured.arousal);
  c.strokeStyle = '#d62728'; c.lineWidth = 2;
  c.beginPath(); c.arc(mx, my, 8, 0, 2 * Math.PI); c.stroke();
  const [cx, cy] = toPad(state.commanded.valence, state.commanded.arousal);
  c.fillStyle = '#1f77b4';
  c.beginPath(); c.arc(cx, cy, 6, 0, 2 * Math.PI); c.fill();
  $('va-readout').textContent = `commanded v ${fmt(state.commanded.valence)} a ${fmt(state.commanded.arousal)} · ` +
    `measured v ${fmt(state.measured.valence)} a ${fmt(state.measured.arousal)}`;
}
const fmt = (x) => (x >= 0 ? '+' : '') + Number(x).toFixed(2);
let dragging = false, lastSent = 0, pendingPad = null;
function padCommand(ev) {
  const r = pad.getBoundingClientRect();
  const p = fromPad(((ev.clientX - r.left) * pad.width) / r.width, ((ev.clientY - r.top) * pad.height) / r.height);
  pendingPad = p;
  const now = performance.now();
  if (now - lastSent >= 1000 / COMMANDS_PER_SECOND) flushPad();
}
function flushPad() {
  if (!pendingPad) return;
  lastSent = performance.now();
  send({ type: 'command', valence: pendingPad.valence, arousal: pendingPad.arousal });
  state.commanded = { ...pendingPad };
  pendingPad = null;
  drawPad();
}
pad.addEventListener('pointerdown', (ev) => { dragging = true; pad.setPointerCapture(ev.pointerId); padCommand(ev); });
pad.addEventListener('pointermove', (ev) => { if (dragging) padCommand(ev); });
pad.addEventListener('pointerup', () => { dragging = false; flushPad(); });
setInterval(flushPad, 1000 / COMMANDS_PER_SECOND);
drawPad();

// --- controls ----------------------------------------------------------------------------------
$('prompt-form').addEventListener('submit', (ev) => {
  ev.preventDefault();
  const text = $('prompt').value.trim();
  if (text) send({ type: 'command', prompt: text });
});
for (const id of ['g-text', 'g-valence', 'g-arousal']) {
  $(id).addEventListener('input', () => { $(`${id}-out`).textContent = $(id).value; });
  $(id).addEventListener('change', () => {
    send({ type: 'command', guidance: [+$('g-text').value, +$('g-valence').value, +$('g-arousal').value] });
  });
}
for (const action of ['hold', 'resume', 'reset']) $(action).addEventListener('click', () => send({ type: 'command', action }));

// --- plots -------------------------------------------------------------------------------------
function makePlot(el, title, series, range) {
  return new uPlot({
    title, width: el.clientWidth || 360, height: 150, legend: { show: true },
    scales: { x: { time: false }, y: range ? { range } : {} },
    series: [{ label: 'primitive' }, ...series],
  }, [[], ...series.map(() => [])], el);
}
const affectPlot = makePlot($('plot-affect'), 'valence and arousal', [
  { label: 'v commanded', stroke: '#1f77b4' }, { label: 'v measured', stroke: '#1f77b4', dash: [4, 4] },
  { label: 'a commanded', stroke: '#d62728' }, { label: 'a measured', stroke: '#d62728', dash: [4, 4] },
], [-1, 1]);
const timePlot = makePlot($('plot-time'), 'generation per primitive (ms)', [
  { label: 'generation', stroke: '#2ca02c' }, { label: 'deadline', stroke: '#999', dash: [6, 3] },
]);
function updatePlots() {
  const p = state.primitives.slice(-PLOT_PRIMITIVES);
  const x = p.map((t) => t.primitive);
  affectPlot.setData([x, p.map((t) => t.valence), p.map((t) => t.valence_measured), p.map((t) => t.arousal), p.map((t) => t.arousal_measured)]);
  timePlot.setData([x, p.map((t) => t.generation_ms), p.map((t) => t.deadline_ms)]);
}

// --- the connection ----------------------------------------------------------------------------
let ws = null;
function send(msg) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify(msg));
}
function error(text) {
  state.errors.push(text);
  $('errors').textContent = text;
}
function connect() {
  ws = new WebSocket(withToken(`${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/ws`));
  ws.onopen = () => { state.connected = true; $('conn').textContent = 'connected'; };
  ws.onclose = () => {
    state.connected = false;
    $('conn').textContent = 'disconnected: retrying';
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    const m = JSON.parse(ev.data);
    if (m.type === 'hello') {
      state.hello = m;
      const list = $('prompts');
      list.innerHTML = '';
      for (const p of m.prompts || []) {
        const o = document.createElement('option');
        o.value = p;
        list.appendChild(o);
      }
      $('kernel').textContent = m.kernel || '';
      $('model').textContent = m.model || '';
    } else if (m.type === 'frame') {
      state.frames += 1;
      state.lastFrame = m;
      state.measured = { valence: m.valence_measured ?? 0, arousal: m.arousal_measured ?? 0 };
      if (state.mode === 'live') pose(m);
      $('frame-info').textContent = `t ${m.t.toFixed(2)} s · primitive ${m.primitive} · ${m.state}`;
      drawPad();
    } else if (m.type === 'primitive') {
      state.primitives.push(m);
      if (state.primitives.length > 10 * PLOT_PRIMITIVES) state.primitives.splice(0, PLOT_PRIMITIVES);
      updatePlots();
    } else if (m.type === 'status') {
      $('status').textContent = `${m.primitives} primitives · ${m.deadline_misses} deadline misses · ` +
        `last ${Number(m.generation_ms_last).toFixed(1)} ms · commands ${m.commands_applied} applied, ${m.commands_rejected} rejected`;
    } else if (m.type === 'error') {
      error(`server: ${m.message}`);
    }
  };
}
connect();

// --- motion CSVs, dropped onto the page --------------------------------------------------------
// 36 numbers a row, no header: root x y z, quaternion x y z w, 29 joint angles (docs/design.md).
function parseMotionCsv(text) {
  const rows = [];
  for (const [i, line] of text.split(/\r?\n/).entries()) {
    if (!line.trim()) continue;
    const v = line.split(',').map(Number);
    if (v.length !== 36 || v.some((x) => !Number.isFinite(x))) throw new Error(`line ${i + 1}: expected 36 numbers`);
    rows.push({ root: v.slice(0, 3), quat: v.slice(3, 7), q: v.slice(7) });
  }
  if (!rows.length) throw new Error('no frames');
  return rows;
}
let filePlay = null;
function showFileFrame(k) {
  const f = state.file;
  f.index = Math.max(0, Math.min(f.frames.length - 1, k));
  $('scrub').value = f.index;
  $('file-info').textContent = `${f.name}: frame ${f.index + 1} of ${f.frames.length} (${(f.index / f.fps).toFixed(2)} s)`;
  pose(f.frames[f.index]);
}
document.addEventListener('dragover', (ev) => ev.preventDefault());
document.addEventListener('drop', async (ev) => {
  ev.preventDefault();
  const file = ev.dataTransfer.files[0];
  if (!file) return;
  try {
    const frames = parseMotionCsv(await file.text());
    state.file = { name: file.name, frames, fps: Number($('file-fps').value) || 20, index: 0 };
    state.mode = 'file';
    $('file-panel').hidden = false;
    $('scrub').max = frames.length - 1;
    showFileFrame(0);
  } catch (e) {
    error(`${file.name}: ${e.message}`);
  }
});
$('scrub').addEventListener('input', () => showFileFrame(+$('scrub').value));
$('play').addEventListener('click', () => {
  if (filePlay) { clearInterval(filePlay); filePlay = null; return; }
  const f = state.file;
  filePlay = setInterval(() => showFileFrame(f.index + 1 >= f.frames.length ? 0 : f.index + 1), 1000 / f.fps);
});
$('live').addEventListener('click', () => {
  if (filePlay) clearInterval(filePlay);
  filePlay = null;
  state.mode = 'live';
  state.file = null;
  $('file-panel').hidden = true;
  if (state.lastFrame) pose(state.lastFrame);
});
