// The live web view in real headless Chromium (Debian's, driven by playwright-core) against a
// running `pamor serve --http` on loopback (tests/view_test.sh starts it in a private network
// namespace). Checks: the page loads with no console error; the robot is drawn, and moves; clicking
// the pad at "sad" then "excited" changes the commanded values and, within a few primitives, the
// measured ones the right way; a malformed and an oversized WebSocket message are refused and the
// server keeps streaming. Screenshots go to OUT_DIR.
//
//   node view_test.mjs URL OUT_DIR UI_DIR       (UI_DIR: plugins/web/ui, where npm ci installed playwright-core)
import { writeFileSync } from 'node:fs';
import { checker, launchChromium } from './chromium.mjs';

const [url, outDir, uiDir] = process.argv.slice(2);
const { check, failures } = checker();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const browser = await launchChromium(uiDir);
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  await page.goto(url);
  const waitFor = async (fn, arg, ms, what) => {
    try {
      await page.waitForFunction(fn, arg, { timeout: ms, polling: 100 });
      return true;
    } catch {
      check(false, `${what} (waited ${ms} ms)`);
      return false;
    }
  };
  await waitFor(() => window.pamorView?.state.robotLoaded && window.pamorView.state.frames > 20, null, 60000, 'robot loaded and frames arriving');
  await sleep(1500);  // the first primitives

  // The robot is drawn: pixels of the 3D view that are not the background, and they move.
  const viewStats = () => page.evaluate(() => {
    const src = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = 320; c.height = 240;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0, c.width, c.height);
    return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
  });
  const a = await viewStats();
  await sleep(1000);
  const b = await viewStats();
  let foreground = 0, moved = 0;
  for (let i = 0; i < a.length; i += 4) {
    const bg = Math.abs(a[i] - 242) + Math.abs(a[i + 1] - 243) + Math.abs(a[i + 2] - 245) > 30;  // scene.background 0xf2f3f5
    const grey = Math.abs(a[i] - a[i + 1]) < 12 && Math.abs(a[i + 1] - a[i + 2]) < 12;
    if (bg && grey) foreground += 1;  // the robot is grey; the grid lines are few pixels
    if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30) moved += 1;
  }
  const pixels = a.length / 4;
  check(foreground > 0.01 * pixels, `the robot is drawn: ${(100 * foreground / pixels).toFixed(1)} % of the view is not background`);
  check(moved > 0.001 * pixels, `two screenshots 1 s apart differ: ${moved} pixels moved`);
  await page.screenshot({ path: `${outDir}/web-view.png` });

  // The pad: click an emotion's label, then wait for primitives played at it.
  const clickEmotion = async (name) => {
    const p = await page.evaluate((n) => window.pamorView.emotionPoint(n), name);
    const box = await page.locator('#pad').boundingBox();
    await page.mouse.click(box.x + (0.5 + 0.45 * p.valence) * box.width, box.y + (0.5 - 0.45 * p.arousal) * box.height);
    return p;
  };
  const settle = async (name, target) => {
    const ok = await waitFor(([v, a]) => {
      const c = window.pamorView.state.commanded;
      return Math.abs(c.valence - v) < 0.05 && Math.abs(c.arousal - a) < 0.05;
    }, [target.valence, target.arousal], 5000, `${name}: the commanded point follows the click`);
    // Primitives whose commanded affect is the new one: the server has applied it.
    await waitFor(([v, a]) => window.pamorView.state.primitives.filter((t) => Math.abs(t.valence - v) < 0.05 && Math.abs(t.arousal - a) < 0.05).length >= 8,
      [target.valence, target.arousal], 30000, `${name}: 8 primitives played at it`);
    const played = await page.evaluate(([v, a]) => window.pamorView.state.primitives.filter((t) => Math.abs(t.valence - v) < 0.05 && Math.abs(t.arousal - a) < 0.05),
      [target.valence, target.arousal]);
    const last = played.slice(-6);  // past the boundary blend
    const mean = (k) => last.reduce((s, t) => s + t[k], 0) / last.length;
    const m = { valence: mean('valence_measured'), arousal: mean('arousal_measured') };
    console.log(`     ${name}: commanded v ${target.valence.toFixed(2)} a ${target.arousal.toFixed(2)}, measured over ${last.length} primitives v ${m.valence.toFixed(2)} a ${m.arousal.toFixed(2)}`);
    return ok ? m : null;
  };
  const sadTarget = await clickEmotion('sad');
  const sad = await settle('sad', sadTarget);
  await page.screenshot({ path: `${outDir}/web-view-sad.png` });
  const excitedTarget = await clickEmotion('excited');
  const excited = await settle('excited', excitedTarget);
  await page.screenshot({ path: `${outDir}/web-view-excited.png` });
  if (sad && excited) {
    check(excited.valence > sad.valence + 0.2, `measured valence rises from sad to excited (${sad.valence.toFixed(2)} -> ${excited.valence.toFixed(2)})`);
    check(excited.arousal > sad.arousal + 0.2, `measured arousal rises from sad to excited (${sad.arousal.toFixed(2)} -> ${excited.arousal.toFixed(2)})`);
  }

  // Hostile messages on a second connection: refused, and the page's stream goes on.
  const hostile = await page.evaluate(() => new Promise((resolve) => {
    const out = { errors: [], closeCode: null };
    const ws = new WebSocket(`ws://${location.host}/ws${location.search}`);
    ws.onmessage = (ev) => {
      const m = JSON.parse(ev.data);
      if (m.type === 'hello') {
        ws.send('{"type": "command", "valence": ');
        ws.send('{"type":"command","action":"stop"}');
        setTimeout(() => ws.send('x'.repeat(5000)), 300);
      } else if (m.type === 'error') out.errors.push(m.message);
    };
    ws.onclose = (ev) => { out.closeCode = ev.code; resolve(out); };
    setTimeout(() => resolve(out), 5000);
  }));
  check(hostile.errors.length >= 2, `malformed messages refused with reasons: ${JSON.stringify(hostile.errors)}`);
  check(hostile.closeCode === 1009, `an oversized message closes that connection with 1009 (got ${hostile.closeCode})`);
  const before = await page.evaluate(() => window.pamorView.state.frames);
  await sleep(1000);
  const after = await page.evaluate(() => window.pamorView.state.frames);
  check(after > before + 10, `the server keeps streaming to the page (${after - before} frames in 1 s)`);
  check(consoleErrors.length === 0, `no console error${consoleErrors.length ? `: ${consoleErrors.join(' | ')}` : ''}`);
  writeFileSync(`${outDir}/view_test.json`, JSON.stringify({ sad, excited, hostile, consoleErrors }, null, 1));
} finally {
  await browser.close();
}
console.log(failures.length ? `${failures.length} failure(s)` : 'all passed');
process.exit(failures.length ? 1 : 0);
