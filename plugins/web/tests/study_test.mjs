// The user-study page in real headless Chromium against `pamor study serve`: a scripted rater
// completes 5 trials (three emotions ranked, naturalness) while the stimulus videos play, the page
// POSTs the answers, and the server has saved them; a second rater's page in 3D mode (?view=3d)
// draws the motion CSVs instead (tests/study_test.sh then scores them with `pamor study score`).
//
//   node study_test.mjs URL OUT_DIR UI_DIR
import { checker, launchChromium } from './chromium.mjs';

const [url, outDir, uiDir] = process.argv.slice(2);
const { check, failures } = checker();

const browser = await launchChromium(uiDir);
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('crash', () => console.log('FAIL: the page crashed'));
  await page.goto(`${url}?rater=test01&set=A&limit=5`);
  // Each trial: the rater's three picks (a different first pick each time) and a naturalness.
  const picks = [['sad', 'bored', 'tense'], ['happy', 'content', 'excited'], ['tense', 'distressed', 'sad'],
    ['relaxed', 'content', 'bored'], ['excited', 'happy', 'tense']];
  for (let k = 0; k < 5; ++k) {
    await page.waitForFunction((i) => window.pamorStudy?.state.index === i && window.pamorStudy.state.ready, k, { timeout: 120000 });
    check(await page.locator('#next').isDisabled(), `trial ${k + 1}: "next" waits for the answers`);
    if (k < 2) {  // the pair of videos plays: both advance, at the size study make rendered
      const at = () => page.evaluate(() => ['clip', 'neutral'].map((w) => {
        const v = document.getElementById(`video-${w}`);
        return { t: v.currentTime, w: v.videoWidth, src: v.currentSrc, paused: v.paused };
      }));
      const a = await at();
      await page.waitForTimeout(700);
      const b = await at();
      check((a[0].w === 160 && a[1].w === 160), `trial ${k + 1}: both videos loaded (${a[0].w}, ${a[1].w} px wide)`);
      check(b.every((v, i) => !v.paused && v.t !== a[i].t), `trial ${k + 1}: both videos play (${a.map((v) => v.t.toFixed(2))} -> ${b.map((v) => v.t.toFixed(2))})`);
      check(a[0].src.includes('/videos/') && a[1].src.endsWith('-neutral.mp4'), `trial ${k + 1}: the clip's video beside its neutral reference's`);
    }
    for (const e of picks[k]) await page.click(`#choices button[data-emotion="${e}"]`);
    await page.click(`input[name=nat][value="${1 + (k % 5)}"]`);
    if (k === 0) await page.screenshot({ path: `${outDir}/study-page.png` });
    await page.click('#next');
  }
  await page.waitForFunction(() => window.pamorStudy?.state.saved || window.pamorStudy?.state.errors.length > 0, null, { timeout: 120000 });
  const st = await page.evaluate(() => window.pamorStudy.state);
  check(st.saved, `the answers were saved on the server${st.errors.length ? `: ${st.errors.join(' | ')}` : ''}`);
  check(st.answers.length === 5 && st.answers.every((a, i) => a.ranked[0] === picks[i][0]), 'the page recorded the 5 answers as given');
  const clips = new Set(st.answers.map((a) => a.clip));
  check(clips.size === 5, 'five different clips, none shown twice');
  check(!(await page.content()).includes('"method"'), 'the method is not on the page');
  // A second save of the same rater is refused by the server, and the page offers the download.
  const repeated = await page.request.post(`${url}answers`, { data: JSON.stringify({ format: 'pamor-study-answers', version: 1,
    rater: 'test01', trials: st.answers }) });
  check(repeated.status() === 400 && (await repeated.text()).includes('has answers saved already'),
    `a second save for the same rater is refused (${repeated.status()} ${(await repeated.text()).trim()})`);
  const wrong = await page.request.post(`${url}answers`, { data: JSON.stringify({ format: 'pamor-study-answers', version: 1,
    rater: 'test02', trials: [{ ...st.answers[0], emotion: st.answers[0].emotion === 'sad' ? 'happy' : 'sad' }] }) });
  check(wrong.status() === 400 && (await wrong.text()).includes('is not the stimuli'),
    `answers that contradict the stimuli are refused (${wrong.status()} ${(await wrong.text()).trim()})`);
  check(await page.locator('#download').isVisible(), 'the answers can also be downloaded');
  // 3D mode: the same stimuli's motion CSVs drawn by the page itself.
  const page3d = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  page3d.on('pageerror', (e) => consoleErrors.push(String(e)));
  await page3d.goto(`${url}?rater=test03&set=B&limit=1&view=3d`);
  await page3d.waitForFunction(() => window.pamorStudy?.state.index === 0 && window.pamorStudy.state.ready, null, { timeout: 120000 });
  check(await page3d.evaluate(() => window.pamorStudy.state.mode === '3d' && document.querySelectorAll('.study-view canvas').length === 2 &&
    document.getElementById('video-clip').hidden), '?view=3d draws both robots in 3D instead of the videos');
  check(consoleErrors.length === 0, `no console error${consoleErrors.length ? `: ${consoleErrors.join(' | ')}` : ''}`);
} finally {
  await browser.close();
}
console.log(failures.length ? `${failures.length} failure(s)` : 'all passed');
process.exit(failures.length ? 1 : 0);
