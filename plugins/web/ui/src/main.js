// The PAMoR live web view (docs/web.md): the G1 in 3D, a valence-arousal pad, the prompt,
// guidance and hold / resume / reset, live plots, and motion CSVs opened by drag and drop.
// It talks to `pamor serve --http` over one WebSocket (/ws); messages are in plugins/web's
// include/pamor/web/messages.hpp and command_json.hpp.
import * as THREE from 'three';
import uPlot from 'uplot';
import { applyPose, loadG1, makeView, parseMotionCsv, withToken } from './robot.js';

// Russell's eight emotions, one per 45-degree wedge, at the wedge centres (degrees from +valence
// towards +arousal): the same table as tools/pamor/study_score.hpp.
const EMOTIONS = [
  ['happy', 22.5], ['excited', 67.5], ['tense', 112.5], ['distressed', 157.5],
  ['sad', 202.5], ['bored', 247.5], ['relaxed', 292.5], ['content', 337.5],
];
const EMOTION_RADIUS = 0.8;  // where a click on an emotion's label commands it
const COMMANDS_PER_SECOND = 10;  // while dragging (the server allows 20)
const PLOT_PRIMITIVES = 150;


// What the page knows, readable by tests and the console.
const state = {
  connected: false, hello: null, frames: 0, lastFrame: null, primitives: [],
  commanded: { valence: 0, arousal: 0 }, measured: { valence: 0, arousal: 0 },
  errors: [], mode: 'live', robotLoaded: false, file: null,
};
window.pamorView = { state, command: (c) => send(c), emotionPoint };

const $ = (id) => document.getElementById(id);

// --- 3D view -----------------------------------------------------------------------------------
const view = makeView($('view'));
let robot = null;
const trail = { points: [], max: 400 };
const trailGeometry = new THREE.BufferGeometry();
const trailLine = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: 0x1f77b4 }));
view.world.add(trailLine);
loadG1(view.world).then((r) => {
  robot = r;
  state.robotLoaded = true;
  view.render();
  if (state.lastFrame) pose(state.lastFrame);
}, (e) => error(`robot model: ${e}`));

function pose(f) {
  if (!robot || !state.hello) return;
  applyPose(robot, state.hello.joints, f);
  if ($('trail').checked) {
    trail.points.push(new THREE.Vector3(f.root[0], f.root[1], 0.002));
    if (trail.points.length > trail.max) trail.points.shift();
    trailGeometry.setFromPoints(trail.points);
  }
  trailLine.visible = $('trail').checked;
  view.render();
}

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
