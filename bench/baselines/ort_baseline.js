#!/usr/bin/env node
// ONNX Runtime baseline: ms per primitive of the same rollout as torch_baseline.py, through
// onnxruntime-node (CPU execution provider) on the models written by export_onnx.py.
//
//   node ort_baseline.js --model DIR [--threads 1] [--reps 20] [--warmup 3] [--spin 0] [--json]
//
// One primitive = for k = K-1 .. 0: each prior (text, valence, arousal) at batch 2 (conditional,
// unconditional), composer z0 = z0_text^u + sum_i lambda_i (z0_i^c - z0_i^u), posterior mean
// coef_x0 z0 + coef_xt z plus sigma_k eps_k (no noise at k = 0); then the decoder on
// z * latent_scale and the history. The last 2 decoded frames become the next history
// (pamor_train.diffusion.Composer / sample and pamor_train.generate.rollout, re-implemented here
// with float32 rounding at each step as torch does).
//
// Before timing, every model's output and one whole primitive (injected noise) are compared
// with torch's (meta.json check vectors); the run fails if they disagree.
//
// Session options: graph optimisation 'all', sequential execution, intraOpNumThreads = --threads,
// interOpNumThreads 1, and thread-pool spinning off (session.intra_op.allow_spinning = 0) unless
// --spin 1: a spinning pool burns the second core that the other thread needs.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');

function parseArgs(argv) {
  const a = { model: null, threads: 1, reps: 20, warmup: 3, spin: 0, json: false, seed: 7 };
  for (let i = 0; i < argv.length; i++) {
    const k = argv[i];
    const next = () => {
      if (i + 1 >= argv.length) die(`${k} needs a value`);
      return argv[++i];
    };
    if (k === '--model') a.model = next();
    else if (k === '--threads') a.threads = parseInt(next(), 10);
    else if (k === '--reps') a.reps = parseInt(next(), 10);
    else if (k === '--warmup') a.warmup = parseInt(next(), 10);
    else if (k === '--spin') a.spin = parseInt(next(), 10);
    else if (k === '--seed') a.seed = parseInt(next(), 10);
    else if (k === '--json') a.json = true;
    else if (k === '-h' || k === '--help') {
      console.log('usage: node ort_baseline.js --model DIR [--threads N] [--reps K] [--warmup W] [--spin 0|1] [--json]');
      process.exit(0);
    } else die(`unknown argument ${k}`);
  }
  if (!a.model) die('--model DIR (written by export_onnx.py) is required');
  if (!(a.threads >= 1 && a.reps >= 1 && a.warmup >= 0) || (a.spin !== 0 && a.spin !== 1)) {
    die('--threads and --reps must be >= 1, --warmup >= 0, --spin 0 or 1');
  }
  return a;
}

function die(msg) {
  console.error(`ort_baseline: ${msg}`);
  process.exit(2);
}

let ort;
try {
  ort = require('onnxruntime-node');
} catch (e) {
  die(`cannot load onnxruntime-node (${e.message.split('\n')[0]}); run bench/baselines/run.sh, ` +
      'which installs it into bench/baselines/node_modules, or set NODE_PATH');
}

const f32 = Math.fround;

// Seeded normal noise (mulberry32 + Box-Muller); the values do not matter for time.
function normals(seed) {
  let s = seed >>> 0;
  const u = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (((t ^ (t >>> 14)) >>> 0) + 1) / 4294967297;
  };
  return (n) => {
    const out = new Float32Array(n);
    for (let i = 0; i < n; i++) out[i] = Math.sqrt(-2 * Math.log(u())) * Math.cos(2 * Math.PI * u());
    return out;
  };
}

function maxAbsDiff(a, b) {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; i++) {
    const d = Math.abs(a[i] - b[i]);
    if (!(d <= m)) m = Number.isNaN(d) ? Infinity : d;
  }
  return m;
}

function stats(xs) {
  const s = [...xs].sort((x, y) => x - y);
  const n = s.length;
  const med = n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
  const r = (x) => Math.round(x * 1000) / 1000;
  return { min: r(s[0]), median: r(med), max: r(s[n - 1]) };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const meta = JSON.parse(fs.readFileSync(path.join(args.model, 'meta.json'), 'utf8'));
  const { history: H, features: FE, latent: L, future: FU } = meta;
  const order = meta.prior_order;
  const lam = meta.guidance;
  const sch = meta.schedule;
  const K = sch.timesteps.length;
  const cx0 = sch.coef_x0.map(f32), cxt = sch.coef_xt.map(f32), sig = sch.sigma.map(f32);
  const scale = f32(meta.latent_scale);
  if (lam.some((g) => g === 0)) die('guidance weights must be non-zero (all priors at batch 2)');

  const opts = {
    executionProviders: ['cpu'],
    graphOptimizationLevel: 'all',
    executionMode: 'sequential',
    intraOpNumThreads: args.threads,
    interOpNumThreads: 1,
    extra: { session: { intra_op: { allow_spinning: String(args.spin) },
                        inter_op: { allow_spinning: String(args.spin) } } },
  };
  const sess = {};
  for (const name of [...order.map((c) => 'prior_' + c), 'decoder']) {
    sess[name] = await ort.InferenceSession.create(path.join(args.model, name + '.onnx'), opts);
  }

  // Condition tensors: [cond, cond] (the uncond flag selects the null token for row 1).
  const condT = {};
  for (const c of order) {
    const v = c === 'text' ? Float32Array.from(meta.conds.text) : Float32Array.from([meta.conds[c]]);
    const two = new Float32Array(2 * v.length);
    two.set(v); two.set(v, v.length);
    condT[c] = new ort.Tensor('float32', two, [2, v.length]);
  }
  const uncondT = new ort.Tensor('bool', Uint8Array.from([0, 1]), [2]);
  const stepT = sch.timesteps.map((t) => new ort.Tensor('int64', BigInt64Array.from([BigInt(t), BigInt(t)]), [2]));

  async function primitive(history, zT, eps) {
    const hist2 = new Float32Array(2 * H * FE);
    hist2.set(history); hist2.set(history, H * FE);
    const histT = new ort.Tensor('float32', hist2, [2, H, FE]);
    let z = Float32Array.from(zT);
    for (let k = K - 1; k >= 0; k--) {
      const z2 = new Float32Array(2 * L);
      z2.set(z); z2.set(z, L);
      const zt = new ort.Tensor('float32', z2, [2, L]);
      const total = new Float32Array(L);
      let base = null;
      for (let i = 0; i < order.length; i++) {
        const res = await sess['prior_' + order[i]].run(
          { cond: condT[order[i]], step: stepT[k], history: histT, z_t: zt, uncond: uncondT });
        const o = res.z0.data;
        if (order[i] === 'text') base = o.slice(L, 2 * L);
        for (let j = 0; j < L; j++) total[j] = f32(total[j] + f32(lam[i] * f32(o[j] - o[L + j])));
      }
      const next = new Float32Array(L);
      for (let j = 0; j < L; j++) {
        const z0 = f32(base[j] + total[j]);
        const mean = f32(f32(cx0[k] * z0) + f32(cxt[k] * z[j]));
        next[j] = k > 0 ? f32(mean + f32(sig[k] * eps[k * L + j])) : mean;
      }
      z = next;
    }
    const zu = new Float32Array(L);
    for (let j = 0; j < L; j++) zu[j] = f32(z[j] * scale);
    const res = await sess.decoder.run({
      z: new ort.Tensor('float32', zu, [1, L]),
      history: new ort.Tensor('float32', Float32Array.from(history), [1, H, FE]),
    });
    return res.frames.data; // [FU * FE]
  }

  // Checks against torch.
  const check = {};
  for (const [name, c] of Object.entries(meta.checks)) {
    if (name === 'primitive') continue;
    const feeds = {};
    if (name === 'decoder') {
      feeds.z = new ort.Tensor('float32', Float32Array.from(c.inputs.z), [1, L]);
      feeds.history = new ort.Tensor('float32', Float32Array.from(c.inputs.history), [1, H, FE]);
    } else {
      const cd = c.inputs.cond.length / 2;
      feeds.cond = new ort.Tensor('float32', Float32Array.from(c.inputs.cond), [2, cd]);
      feeds.step = new ort.Tensor('int64', BigInt64Array.from(c.inputs.step.map(BigInt)), [2]);
      feeds.history = new ort.Tensor('float32', Float32Array.from(c.inputs.history), [2, H, FE]);
      feeds.z_t = new ort.Tensor('float32', Float32Array.from(c.inputs.z_t), [2, L]);
      feeds.uncond = new ort.Tensor('bool', Uint8Array.from(c.inputs.uncond.map(Number)), [2]);
    }
    const res = await sess[name].run(feeds);
    check[name] = maxAbsDiff(res[Object.keys(res)[0]].data, c.output);
  }
  const pc = meta.checks.primitive;
  const frames = await primitive(Float32Array.from(pc.history), Float32Array.from(pc.z_T), Float32Array.from(pc.eps));
  check.primitive = maxAbsDiff(frames, pc.frames);
  const peak = Math.max(...pc.frames.map(Math.abs));
  const modelErr = Math.max(...Object.entries(check).filter(([n]) => n !== 'primitive').map(([, v]) => v));
  if (!(modelErr < 1e-3) || !(check.primitive < 1e-2 * Math.max(1, peak))) {
    die(`outputs differ from torch: ${JSON.stringify(check)} (|frames| up to ${peak})`);
  }

  // Timing.
  const rnd = normals(args.seed + 2000);
  let history = Float32Array.from(pc.history);
  const wall = [], cpu = [];
  for (let i = 0; i < args.warmup + args.reps; i++) {
    const zT = rnd(L), eps = rnd(K * L);
    const c0 = process.cpuUsage();
    const t0 = process.hrtime.bigint();
    const out = await primitive(history, zT, eps);
    const t1 = process.hrtime.bigint();
    const c1 = process.cpuUsage(c0);
    history = out.slice((FU - H) * FE);
    if (i >= args.warmup) {
      wall.push(Number(t1 - t0) / 1e6);
      cpu.push((c1.user + c1.system) / 1e3);
    }
    if (!out.every(Number.isFinite)) die('non-finite output');
  }
  const ms = stats(wall);
  const r6 = (x) => Number(x.toPrecision(3));
  const result = {
    impl: 'onnxruntime',
    version: ort.env.versions.common,
    binding: `onnxruntime-node ${ort.env.versions.node}, node ${process.versions.node}`,
    blas: 'none (ORT MLAS kernels)',
    preset: meta.preset,
    threads: args.threads,
    variant: `cpu-ep opt=all sequential spin=${args.spin ? 'on' : 'off'}`,
    dtype: 'float32',
    ms_per_primitive: ms,
    cpu_ms_per_primitive_median: stats(cpu).median,
    rtf: Math.round((400 / ms.median) * 1000) / 1000,
    reps: args.reps,
    warmup: args.warmup,
    guidance: lam,
    prior_calls_per_primitive: K * order.length,
    prior_batch: 2,
    opset: meta.opset,
    check_max_abs_err: Object.fromEntries(Object.entries(check).map(([k, v]) => [k, r6(v)])),
    cpu: `${os.cpus()[0].model} x${os.cpus().length}`,
    loadavg_1min: Math.round(os.loadavg()[0] * 100) / 100,
    date: new Date().toISOString().replace(/\.\d+Z$/, 'Z'),
  };
  console.log(JSON.stringify(args.json ? [result] : result));
}

main().catch((e) => die(e && e.stack ? e.stack : String(e)));
