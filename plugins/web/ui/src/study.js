// The PAMoR user-study page (docs/study.md), served by `pamor study serve`. Each trial plays a
// stimulus beside its action's neutral reference (the stimuli's videos where study make made them,
// else the motion CSVs drawn in 3D; ?view=3d asks for 3D); the rater ranks three of Russell's eight emotions
// and rates naturalness 1-5. The order is shuffled per rater, and the method is never shown. At the
// end the answers (format pamor-study-answers) are POSTed to the server, and offered for download
// if that fails.
import { applyPose, loadG1, makeView, parseMotionCsv, withToken } from './robot.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const state = { stimuli: null, trials: [], index: -1, ranked: [], answers: [], ready: false, saved: false, errors: [] };
window.pamorStudy = { state };

function error(text) {
  state.errors.push(text);
  $('errors').textContent = text;
}

/// A seeded shuffle (mulberry32 on a hash of the rater code), so a rater's order is reproducible.
function shuffled(items, seedText) {
  let h = 2166136261;
  for (const c of seedText) h = Math.imul(h ^ c.charCodeAt(0), 16777619);
  let t = h >>> 0;
  const rand = () => {
    t += 0x6d2b79f5;
    let x = Math.imul(t ^ (t >>> 15), 1 | t);
    x ^= x + Math.imul(x ^ (x >>> 7), 61 | x);
    return ((x ^ (x >>> 14)) >>> 0) / 4294967296;
  };
  const a = items.slice();
  for (let i = a.length - 1; i > 0; --i) {
    const j = Math.floor(rand() * (i + 1));
    [a[i], a[j]] = [a[j], a[i]];
  }
  return a;
}

const views = {};
const robots = {};
const playing = { clip: null, neutral: null, frame: 0 };
let useVideo = false;

async function fetchText(path) {
  const r = await fetch(withToken(path));
  if (!r.ok) throw new Error(`${path}: ${r.status}`);
  return r.text();
}

async function showTrial(k) {
  state.index = k;
  state.ready = false;
  state.ranked = [];
  const t = state.trials[k];
  $('progress').textContent = `trial ${k + 1} of ${state.trials.length}`;
  for (const r of document.querySelectorAll('input[name=nat]')) r.checked = false;
  renderChoices();
  if (useVideo) return showVideos(t);
  const [clip, neutral] = await Promise.all([fetchText(t.motion), fetchText(t.neutral)]);
  playing.clip = parseMotionCsv(clip);
  playing.neutral = parseMotionCsv(neutral);
  playing.frame = 0;
  state.ready = true;
}

/// Both videos loaded, then started together from the beginning (they have the same length).
async function showVideos(t) {
  const pair = [[$('video-clip'), t.video], [$('video-neutral'), t.neutral_video]];
  await Promise.all(pair.map(([v, src]) => new Promise((resolve, reject) => {
    v.hidden = false;
    v.oncanplaythrough = () => { v.oncanplaythrough = null; resolve(); };
    v.onerror = () => reject(new Error(`${src}: the video does not play here (${v.error ? v.error.code : '?'})`));
    v.src = withToken(src);
    v.load();
  }))).catch((e) => error(e.message));
  for (const [v] of pair) v.currentTime = 0;
  await Promise.all(pair.map(([v]) => v.play().catch((e) => error(`the video does not start: ${e.message}`))));
  state.ready = true;
}

function renderChoices() {
  const box = $('choices');
  box.innerHTML = '';
  for (const name of state.stimuli.emotions) {
    const b = document.createElement('button');
    b.textContent = name;
    b.dataset.emotion = name;
    b.disabled = state.ranked.includes(name) || state.ranked.length >= 3;
    b.addEventListener('click', () => {
      state.ranked.push(name);
      renderChoices();
    });
    box.appendChild(b);
  }
  for (let i = 0; i < 3; ++i) $(`slot-${i}`).textContent = state.ranked[i] || '';
  updateNext();
}
for (let i = 0; i < 3; ++i) {
  $(`slot-${i}`).addEventListener('click', () => {  // clears that pick and those after it
    state.ranked = state.ranked.slice(0, i);
    renderChoices();
  });
}
const naturalness = () => {
  const r = document.querySelector('input[name=nat]:checked');
  return r ? Number(r.value) : 0;
};
for (const r of document.querySelectorAll('input[name=nat]')) r.addEventListener('change', updateNext);
function updateNext() {
  $('next').disabled = !(state.ranked.length === 3 && naturalness() > 0);
}

$('next').addEventListener('click', async () => {
  const t = state.trials[state.index];
  state.answers.push({ clip: t.id, method: t.method, action: t.action, emotion: t.emotion, ranked: state.ranked.slice(), naturalness: naturalness() });
  if (state.index + 1 < state.trials.length) return showTrial(state.index + 1);
  await finish();
});

async function finish() {
  $('trial').hidden = true;
  $('done').hidden = false;
  const doc = { format: 'pamor-study-answers', version: 1, rater: params.get('rater'), set: params.get('set'), trials: state.answers };
  const text = JSON.stringify(doc, null, 1);
  try {
    const r = await fetch(withToken('answers'), { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: text });
    const reply = await r.text();
    if (!r.ok) throw new Error(reply.trim());
    state.saved = true;
    $('done-text').textContent = `Thank you: ${state.answers.length} answers saved.`;
  } catch (e) {
    error(`the answers could not be saved on the server: ${e.message}`);
    $('done-text').textContent = 'Thank you. Please download your answers and send the file to the study team.';
  }
  const a = $('download');
  a.href = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  a.download = `${doc.rater}.json`;
  a.hidden = false;
}

async function start() {
  try {
    state.stimuli = JSON.parse(await fetchText('stimuli.json'));
  } catch (e) {
    return error(`stimuli.json: ${e.message}`);
  }
  const rater = params.get('rater'), set = params.get('set');
  if (!rater || !set) {
    const form = $('start');
    form.hidden = false;
    for (const s of state.stimuli.sets) {
      const o = document.createElement('option');
      o.value = o.textContent = s.name;
      $('set-name').appendChild(o);
    }
    form.addEventListener('submit', (ev) => {
      ev.preventDefault();
      const p = new URLSearchParams(location.search);
      p.set('rater', $('rater-id').value);
      p.set('set', $('set-name').value);
      location.search = p.toString();
    });
    return;
  }
  const chosen = state.stimuli.sets.find((s) => s.name === set);
  if (!chosen) return error(`there is no set "${set}" (sets: ${state.stimuli.sets.map((s) => s.name).join(', ')})`);
  const byId = new Map(state.stimuli.clips.map((c) => [c.id, c]));
  let trials = shuffled(chosen.clips.map((id) => byId.get(id)).filter(Boolean), rater);
  const limit = Number(params.get('limit'));
  if (limit > 0) trials = trials.slice(0, limit);
  state.trials = trials;
  $('trial').hidden = false;
  useVideo = params.get('view') !== '3d' && trials.every((t) => t.video && t.neutral_video);
  state.mode = useVideo ? 'video' : '3d';
  if (useVideo) return showTrial(0);
  for (const which of ['clip', 'neutral']) {
    views[which] = makeView($(`view-${which}`));
    robots[which] = await loadG1(views[which].world);
  }
  // Both clips loop together at the stimuli's rate.
  setInterval(() => {
    if (!state.ready) return;
    const n = Math.min(playing.clip.length, playing.neutral.length);
    playing.frame = (playing.frame + 1) % n;
    applyPose(robots.clip, state.stimuli.joints, playing.clip[playing.frame]);
    applyPose(robots.neutral, state.stimuli.joints, playing.neutral[playing.frame]);
    views.clip.render();
    views.neutral.render();
  }, 1000 / (state.stimuli.fps || 20));
  await showTrial(0);
}
start();
