// End-to-end: the Policy search tab in Debian's Chromium — teach a swing by
// dragging the cup with the mouse, press Train, and watch PoWER and finite
// differences improve it until the ball lands in the cup; the in-browser
// PoWER runs replay the command line's runs number for number; a finger
// drags too; screenshots at three sizes and a sequence of animation frames;
// a run the student made (a taught swing, another τ_s and T) downloaded as
// a file replays on the command line with the same returns, and loads back.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { openApp, OUT, ROOT, useBrowser } from './lib.mjs';

const env = useBrowser();
const CLI = process.env.RL_LAB_CLI || join(ROOT, 'target', 'release', 'rl-lab');

/** Opens the app on the Policy search tab; resolves to { context, page, errors, stage }. */
async function openPolicySearch(options) {
  const opened = await openApp(env.browser, env.server.url, options);
  await opened.page.getByRole('tab', { name: 'Policy search' }).click();
  const stage = opened.page.getByRole('img', { name: /^Ball-in-a-cup animation/ });
  await stage.waitFor({ state: 'visible' });
  return { ...opened, stage };
}

const data = async (locator) => locator.evaluate((el) => ({ ...el.dataset }));
const section = (page) => page.locator('section.policy-search');

/** The built-in demonstration's swing (src/ball_in_cup/demonstration.rs), in metres. */
function swing(t) {
  const s = (u) => { const v = Math.min(Math.max(u, 0), 1); return v * v * v * (10 + v * (-15 + 6 * v)); };
  const end = 1.5 * 2 * Math.PI / 6.2;
  const sw = t < end ? 0.2 * Math.sin(6.2 * t) * Math.sin(Math.PI * t / end) : 0;
  return { x: sw - 0.2 * s((t - 0.85) / 0.35), y: 0.35 * s((t - 0.8) / 0.22) };
}

/** The page pixel of a point (m) on the stage, from the canvas's viewport attributes. */
async function pixelOf(stage, p) {
  const box = await stage.boundingBox();
  const d = await data(stage);
  return { x: box.x + Number(d.originX) + Number(d.scale) * p.x, y: box.y + Number(d.originY) - Number(d.scale) * p.y };
}

/**
 * Drags the cup along `path(t)` for `duration` s of demonstration time with
 * the mouse, at `speed` × real time (the stage's speed), one move per event
 * loop turn; at demonstration time `shotAt` (where the hand is nearly still)
 * it saves a screenshot of the stage to `shot`. Resolves to the number of moves.
 */
async function dragWithMouse(page, stage, path, duration, speed, { shotAt = Infinity, shot = '' } = {}) {
  const start = await pixelOf(stage, { x: 0, y: 0 });
  const scale = Number((await data(stage)).scale);
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  const t0 = Date.now();
  let moves = 0;
  for (;;) {
    const t = Math.min(((Date.now() - t0) / 1000) * speed, duration);
    const p = path(t);
    await page.mouse.move(start.x + scale * p.x, start.y - scale * p.y);
    moves++;
    if (t >= shotAt && shot) {
      // (Its accessible name says "Teaching" now: found by its class.)
      const canvas = page.locator('canvas.ps-stage-canvas');
      assert.equal((await data(canvas)).dragging, 'true');
      assert.match(await canvas.getAttribute('aria-label'), /^Teaching: t = 1\.\d\d s; cup at /);
      await canvas.screenshot({ path: shot });
      shotAt = Infinity;
    }
    if (t >= duration) break;
  }
  await page.mouse.up();
  return moves;
}

/** Resolves when the view has finished training (status done) the runs of `seed`. */
async function trained(page, seed = 0, timeout = 90_000) {
  await page.waitForFunction((seed) => document.querySelector('section.policy-search')?.dataset.status === 'done'
    && document.querySelector('.ps-run-power')?.dataset.seed === String(seed), seed, { timeout, polling: 100 });
}

test('teach a swing by dragging the cup, Train, and PoWER and finite differences improve it until the ball lands in the cup', async () => {
  const { context, page, errors, stage } = await openPolicySearch({ viewport: { width: 1920, height: 1080 } });
  // The built-in demonstration swings the ball over the rim but misses the cup.
  assert.equal((await data(stage)).caught, 'false');
  assert.match(await page.locator('.ps-start-line').innerText(), /the built-in demonstration \(1\.60 s\)/);

  // Demonstrate in slow motion (0.1×): 16 s of dragging for the 1.6 s swing.
  // On this busy machine a mouse move reaches the page 10–150 ms after it
  // was sent; slowed down ten times that is 1–15 ms of the swing, a few
  // millimetres off its path (at real time it would be centimetres).
  await page.getByLabel('Speed').selectOption('0.1');
  const moves = await dragWithMouse(page, stage, swing, 1.6, 0.1,
    { shotAt: 1.35, shot: join(OUT, 'policy-search-teaching.png') });
  assert.ok(moves > 40, `${moves} mouse moves`);
  const taught = await data(section(page));
  assert.equal(taught.start, 'taught');
  const tau = Number(taught.demoDuration);
  assert.ok(Math.abs(tau - 1.6) < 0.1, `demonstration of ${tau} s`);
  assert.match(await page.locator('main').getByRole('status').first().innerText(), /^Your demonstration \(1\.[5-7]\d s, \d+ samples\)/);
  const start = page.locator('.ps-start-line');
  assert.match(await start.innerText(), /your demonstration/);
  const j0 = Number((await start.innerText()).match(/J\(θ₀\) = (\d+\.\d+)/)[1]);
  // The taught swing plays back at once (the robot reproducing it).
  assert.equal((await data(stage)).source, 'start');
  await page.getByLabel('Speed').selectOption('1');
  await page.screenshot({ path: join(OUT, 'policy-search-taught-1920x1080.png') });

  // Train: PoWER and finite differences side by side from the taught θ₀.
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  assert.match(await page.locator('.ps-status').innerText(), /^(Training…|Done)/);
  await trained(page);
  let power = await data(page.locator('.ps-run-power'));
  assert.equal(power.rollouts, '200');
  // A hand-made swing is not the built-in one: if PoWER has not caught yet,
  // do what a student would do — raise the budget and train on.
  let budget = 200;
  while (power.firstCatch === '' && budget < 1000) {
    budget += 400;
    console.log(`# no catch yet after ${power.rollouts} rollouts: the budget goes up to ${budget}`);
    await page.getByLabel('Rollout budget').fill(String(budget));
    await page.getByLabel('Rollout budget').press('Enter');
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction((n) => document.querySelector('.ps-run-power')?.dataset.rollouts === String(n)
      && document.querySelector('section.policy-search').dataset.status === 'done', budget, { timeout: 90_000 });
    power = await data(page.locator('.ps-run-power'));
  }
  const fd = await data(page.locator('.ps-run-finite-difference'));
  assert.equal(fd.rollouts, power.rollouts);
  assert.notEqual(power.firstCatch, '', 'PoWER reports its first catch');
  assert.ok(Number(power.bestReturn) > j0 && Number(fd.bestReturn) > j0,
    `both improve on J(θ₀) = ${j0}: PoWER ${power.bestReturn}, finite differences ${fd.bestReturn}`);
  console.log(`# from a mouse-dragged swing (${moves} mouse moves, τ = ${tau.toFixed(2)} s, J(θ₀) = ${j0}), seed 0: PoWER's first catch at rollout ${power.firstCatch} ` +
    `(best J ${Number(power.bestReturn).toFixed(3)}), finite differences' ${fd.firstCatch || `none in ${fd.rollouts}`} (best J ${Number(fd.bestReturn).toFixed(3)})`);
  assert.match(await page.locator('.ps-run-power').innerText(), new RegExp(`first catch at rollout ${power.firstCatch}`));
  const curves = page.getByRole('img', { name: /^Return per rollout, 2 learners/ });
  assert.match(await curves.getAttribute('aria-label'), new RegExp(`${budget} of ${budget} rollouts.*first catch at rollout \\d+`));

  // The run is over: the stage plays PoWER's best rollout, which catches.
  let d = await data(stage);
  assert.equal(d.source, 'best');
  assert.equal(d.learner, 'power');
  assert.equal(d.caught, 'true');
  await page.waitForFunction(() => document.querySelector('.ps-stage-canvas').dataset.playing === 'false', null, { timeout: 10_000 });
  d = await data(stage);
  assert.equal(d.inside, 'true', `at the end the ball lies in the cup: ${JSON.stringify(d)}`);
  assert.match(await stage.getAttribute('aria-label'), /PoWER's best rollout \(rollout \d+, J = [01]\.\d+\).*the ball is in the cup\. Caught at t_c = 1\.\d+ s\./);
  assert.match(await page.locator('.ps-equation').innerText(), /^r\(t_c = 1\.\d{3} s\) = exp\(−100·/);
  assert.match(await page.locator('.ps-formula-note').innerText(), /^Caught: the ball came down \d+\.\d cm from the rim's middle/);
  await page.screenshot({ path: join(OUT, 'policy-search-trained-1920x1080.png'), fullPage: true });

  // The animation runs at real time and slowed down: sim seconds per wall second.
  const rate = async (speed) => {
    await page.getByLabel('Speed').selectOption(String(speed));
    await page.getByRole('button', { name: 'From the start' }).click();
    await page.waitForFunction(() => Number(document.querySelector('.ps-stage-canvas').dataset.time) > 0.05);
    const a = { t: Number((await data(stage)).time), at: Date.now() };
    await page.waitForFunction((t) => Number(document.querySelector('.ps-stage-canvas').dataset.time) >= t,
      a.t + 0.25 * speed * 2, { polling: 'raf', timeout: 20_000 });
    const b = { t: Number((await data(stage)).time), at: Date.now() };
    return (b.t - a.t) / ((b.at - a.at) / 1000);
  };
  const real = await rate(1);
  const slow = await rate(0.25);
  console.log(`# budget: the animation plays ${real.toFixed(2)} s of rollout per second at real time (want 1) and ${slow.toFixed(2)} at 0.25× (want 0.25)`);
  assert.ok(real > 0.6 && real < 1.2, `real time: ${real}`);
  assert.ok(slow > 0.15 && slow < 0.3, `slow motion: ${slow}`);

  // A sequence of frames of the best rollout: the stage at six moments, set
  // with the typed time (which pauses the animation there).
  const tc = Number((await stage.getAttribute('aria-label')).match(/Caught at t_c = ([\d.]+) s/)[1]);
  const end = Number((await stage.getAttribute('aria-label')).match(/ of ([\d.]+) s;/)[1]);
  const times = [0.3, 0.75, 1.05, tc - 0.1, tc, end];
  const seen = [];
  const timeField = page.getByLabel('Time t (s), exact value');
  // Paused, so that no frame re-renders the field while it is typed into.
  if ((await data(stage)).playing === 'true') await page.getByRole('button', { name: 'Pause' }).click();
  for (const [i, t] of times.entries()) {
    await timeField.fill(t.toFixed(3));
    await timeField.press('Enter');
    // The label gives the rollout's end to 0.01 s (2.01 for one that ends at
    // 2.008 s), and a time past the end shows the end.
    const within = i === times.length - 1 ? 0.0051 : 0.0015;
    await page.waitForFunction(([t, within]) => Math.abs(Number(document.querySelector('.ps-stage-canvas').dataset.time) - t) < within, [t, within]);
    await stage.screenshot({ path: join(OUT, `policy-search-frame-${i + 1}.png`) });
    seen.push(await data(stage));
  }
  const shown = seen.map((f) => `t = ${Number(f.time).toFixed(3)} s: ball (${Number(f.ballX).toFixed(3)}, ${Number(f.ballY).toFixed(3)}) m, cup (${Number(f.cupX).toFixed(3)}, ${Number(f.cupY).toFixed(3)}) m, in the cup: ${f.inside}`);
  console.log(`# animation frames of PoWER's best rollout (target/e2e/policy-search-frame-1…6.png): ${shown.join('; ')}`);
  assert.equal(seen[0].inside, 'false');
  assert.equal(seen[3].crossed, 'false');
  assert.equal(seen[4].crossed, 'true');
  assert.equal(seen[5].inside, 'true');
  // The ball swung up from 40 cm below the cup to above it.
  assert.ok(Number(seen[0].ballY) < -0.3 && seen.some((f) => Number(f.ballY) > Number(f.cupY)), JSON.stringify(seen));

  assert.deepEqual(errors, []);
  await context.close();
});

test('budget: in-browser PoWER runs to their first catch, and they replay the command line\'s runs', async () => {
  const { context, page, errors } = await openPolicySearch();
  await page.getByRole('checkbox', { name: 'finite differences' }).uncheck();
  const lines = [];
  for (const seed of [0, 1, 2, 3, 4]) {
    await page.getByLabel('Seed').fill(String(seed));
    await page.getByLabel('Seed').press('Enter');
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await trained(page, seed);
    const run = await data(page.locator('.ps-run-power'));
    const wall = Number((await data(section(page))).wallMs);
    assert.equal(run.seed, String(seed));
    assert.notEqual(run.firstCatch, '', `seed ${seed}: a catch`);
    const rollouts = Number(run.firstCatch) + 1;
    const catchS = Number(run.catchWallMs) / 1000;
    lines.push(`seed ${seed}: ${catchS.toFixed(3)} s (${rollouts} rollouts; ${(Number(run.catchComputeMs) / 1000).toFixed(3)} s of compute; the whole 200-rollout run ${(wall / 1000).toFixed(2)} s)`);
    console.log(`# budget: in-browser PoWER run to its first catch, seed ${seed}: ${catchS.toFixed(3)} s (${rollouts} rollouts)`);
    assert.ok(catchS > 0, `seed ${seed}: the first catch is stamped (${catchS} s, printed, not a budget)`);
    // The same run as `rl-lab ball-in-cup train --learner power --seed S`, number for number.
    const cli = JSON.parse(execFileSync(CLI, ['ball-in-cup', 'train', '--learner', 'power', '--seed', String(seed), '--format', 'json'], { encoding: 'utf8' }));
    const returns = run.returns.split(',').map(Number);
    assert.equal(returns.length, cli.returns.length);
    assert.deepEqual(returns, cli.returns, `seed ${seed}: the browser's returns are the command line's`);
    assert.equal(Number(run.firstCatch), cli.first_catch);
  }
  console.log(`# budget: in-browser PoWER, wall clock from Train to the first catch: ${lines.join('; ')}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a refused setting, a click that teaches nothing, and the view in Slovenian at 1024 × 768 mid-training', async () => {
  const { context, page, errors, stage } = await openPolicySearch({ viewport: { width: 1024, height: 768 } });
  const exact = page.getByLabel('Cup opening r_in (m, half-width), exact value');
  await exact.fill('0.01');
  await exact.press('Enter');
  const alert = page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.innerText(), /= 0\.01 m is refused: the opening must be wider than the ball \(radius 0\.018 m\)\. It stays 0\.055 m\./);
  assert.equal(await exact.inputValue(), '0.055');
  // A physical parameter out of its range: the reason in its units, the old value kept.
  const gravity = page.getByLabel('Gravity g (m/s²), exact value');
  await gravity.fill('-1');
  await gravity.press('Enter');
  await page.waitForFunction(() => document.querySelector('[role=alert]')?.innerText.startsWith('Gravity'));
  assert.equal(await page.getByRole('alert').innerText(), 'Gravity g (m/s²) = −1 m/s² is refused: it must lie in [0 m/s², 100 m/s²]. It stays 9.81 m/s².');
  assert.equal(await gravity.inputValue(), '9.81');
  // A click on the stage is not a demonstration: a hint, nothing changes.
  const box = await stage.boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  assert.match(await page.locator('main').getByRole('status').first().innerText(), /^To teach a swing, hold the mouse button/);
  assert.equal((await data(section(page))).start, 'builtin');
  // Slovenian, mid-training at a watchable pace.
  await page.getByLabel('Language').selectOption('sl');
  await page.getByLabel('Tempo').selectOption('30');
  await page.getByRole('button', { name: 'Uči', exact: true }).click();
  await page.waitForFunction(() => Number(document.querySelector('.ps-run-power')?.dataset.rollouts) >= 40, null, { timeout: 20_000 });
  assert.match(await page.locator('.ps-status').innerText(), /^Učenje … \d+ od 200 poskusov na učenca \(seme 0\)\./);
  assert.match(await page.locator('.ps-equation').innerText(), /^r\(t_c = 1,\d{3} s\) = exp\(−100·/);
  assert.match(await page.getByRole('img', { name: /^Animacija žogice v lonček/ }).getAttribute('aria-label'), /lonček v \(-?\d,\d{3}; -?\d,\d{3}\) m/);
  await page.screenshot({ path: join(OUT, 'policy-search-sl-1024x768.png') });
  await page.screenshot({ path: join(OUT, 'policy-search-sl-1024x768-full.png'), fullPage: true });
  await page.getByRole('button', { name: 'Ustavi' }).click();
  assert.equal((await data(section(page))).status, 'stopped');
  await page.getByLabel('Jezik').selectOption('en');
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a phone (390 × 844) a finger drags the cup too; the view mid-training', async () => {
  const { context, page, errors, stage } = await openPolicySearch({ viewport: { width: 390, height: 844 } });
  await page.screenshot({ path: join(OUT, 'policy-search-390x844.png') });
  // A finger: touch events through the DevTools protocol, which Chromium turns into pointer events.
  const cdp = await context.newCDPSession(page);
  const from = await pixelOf(stage, { x: 0, y: 0 });
  const scale = Number((await data(stage)).scale);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from.x, y: from.y }] });
  const t0 = Date.now();
  for (;;) {
    const t = Math.min((Date.now() - t0) / 1000, 0.6);
    const dx = 0.12 * Math.sin(Math.PI * t / 0.6);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from.x + scale * dx, y: from.y - scale * 0.05 * t }] });
    if (t >= 0.6) break;
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForFunction(() => document.querySelector('section.policy-search').dataset.start === 'taught');
  const tau = Number((await data(section(page))).demoDuration);
  assert.ok(tau > 0.4 && tau < 1.2, `a finger's demonstration of ${tau} s`);
  // The page did not scroll while the finger dragged on the stage.
  assert.equal(await page.evaluate(() => window.scrollY), 0);
  await page.getByRole('button', { name: 'Use the built-in demonstration' }).click();
  await page.getByLabel('Pace').selectOption('30');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => Number(document.querySelector('.ps-run-power')?.dataset.rollouts) >= 40, null, { timeout: 20_000 });
  await page.screenshot({ path: join(OUT, 'policy-search-390x844-training.png') });
  await page.screenshot({ path: join(OUT, 'policy-search-390x844-full.png'), fullPage: true });
  // Nothing is wider than the phone, in English or in Slovenian (the header
  // with four tabs and the language picker wraps; the charts fit).
  const overflow = () => page.evaluate(() => {
    const w = document.documentElement.clientWidth;
    return [...document.querySelectorAll('body *')]
      .filter((e) => e.getBoundingClientRect().right > w + 0.5)
      .map((e) => `${e.tagName.toLowerCase()}.${e.className}`);
  });
  assert.deepEqual(await overflow(), []);
  await page.getByLabel('Language').selectOption('sl');
  await page.getByRole('tab', { name: 'Iskanje strategije' }).waitFor();
  assert.deepEqual(await overflow(), []);
  await page.getByLabel('Jezik').selectOption('en');
  await page.getByRole('button', { name: 'Stop' }).click();
  assert.deepEqual(errors, []);
  await context.close();
});

test('a run taught and trained in the browser, downloaded as a file, replays on the command line with the same returns', async () => {
  const { context, page, errors, stage } = await openPolicySearch({ viewport: { width: 1280, height: 900 } });
  // Teach a swing at half speed (3.2 s of dragging for the 1.6 s swing).
  await page.getByLabel('Speed').selectOption('0.5');
  await dragWithMouse(page, stage, swing, 1.6, 0.5);
  await page.waitForFunction(() => document.querySelector('section.policy-search').dataset.start === 'taught');
  const samples = Number((await data(section(page))).demoSamples);
  // The time step and the rollout length are typed fields; a bad one is refused and the old value kept.
  const length = page.getByLabel('Rollout length T (s), exact value');
  await length.fill('30');
  await length.press('Enter');
  await page.getByRole('alert').filter({ hasText: 'Rollout length T (s) = 30 s is refused: it must lie in (0 s, 20 s].' }).waitFor();
  const kept = await length.inputValue();
  assert.ok(Math.abs(Number(kept) - (Number((await data(section(page))).demoDuration) + 0.4)) < 0.01, `T stays ${kept}`);
  await length.fill('2.3');
  await length.press('Enter');
  const step = page.getByLabel('Time step τ_s (s), exact value');
  await step.fill('0.002');
  await step.press('Enter');
  await page.waitForFunction(() => /a rollout lasts 2\.30 s/.test(document.querySelector('.ps-start-line').innerText));
  assert.equal(await step.inputValue(), '0.002');
  // A few rollouts with seed 3.
  await page.getByLabel('Seed').fill('3');
  await page.getByLabel('Seed').press('Enter');
  await page.getByLabel('Rollout budget').fill('12');
  await page.getByLabel('Rollout budget').press('Enter');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await trained(page, 3);
  const shown = {};
  for (const learner of ['power', 'finite-difference']) {
    const run = await data(page.locator(`.ps-run-${learner}`));
    assert.equal(run.rollouts, '12');
    shown[learner] = { returns: run.returns.split(',').map(Number), firstCatch: run.firstCatch };
  }

  // Download the run: one JSON file with everything that defines it.
  const download = async () => {
    const [d] = await Promise.all([page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download the run (JSON)' }).click()]);
    const path = join(OUT, d.suggestedFilename());
    await d.saveAs(path);
    return { path, name: d.suggestedFilename(), text: await readFile(path, 'utf8') };
  };
  const saved = await download();
  assert.equal(saved.name, 'ball-in-cup-run-seed-3.json');
  const file = JSON.parse(saved.text);
  assert.equal(file.version, 1);
  assert.equal(file.physics.time_step, 0.002);
  assert.equal(file.physics.duration, 2.3);
  assert.equal(file.demonstration.times.length, samples, 'the taught demonstration, every sample');
  assert.deepEqual(file.search.learners, ['power', 'finite-difference']);
  assert.equal(file.search.seed, 3);
  assert.equal(file.search.rollouts, 12);

  // The command line replays it: the returns the page shows, number for number.
  for (const learner of ['power', 'finite-difference']) {
    const cli = JSON.parse(execFileSync(CLI, ['ball-in-cup', 'train', '--learner', learner, '--params', saved.path, '--format', 'json'], { encoding: 'utf8' }));
    assert.equal(cli.seed, 3);
    assert.deepEqual(cli.returns, shown[learner].returns, `${learner}: the command line's returns are the page's`);
    assert.equal(cli.first_catch === null ? '' : String(cli.first_catch), shown[learner].firstCatch);
    console.log(`# ${learner}: the browser's 12 returns from a taught swing (τ_s = 2 ms, T = 2.3 s, seed 3) replayed by rl-lab ball-in-cup train --params: best ${Math.max(...cli.returns).toFixed(4)}`);
  }

  // Back to the built-in demonstration, then load the run: the same setup and, trained, the same runs.
  await page.getByRole('button', { name: 'Use the built-in demonstration' }).click();
  assert.equal((await data(section(page))).start, 'builtin');
  await page.getByLabel('Load a run').setInputFiles(saved.path);
  await page.getByRole('status').filter({ hasText: 'Loaded the run ball-in-cup-run-seed-3.json: its demonstration' }).waitFor();
  assert.equal((await data(section(page))).start, 'taught');
  assert.equal(await length.inputValue(), '2.3');
  assert.equal(await step.inputValue(), '0.002');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await trained(page, 3);
  const again = await data(page.locator('.ps-run-power'));
  assert.deepEqual(again.returns.split(',').map(Number), shown.power.returns);
  assert.equal((await download()).text, saved.text, 'the loaded run writes the same file');

  // Bad files: the reason in the user's words, and nothing lost.
  await page.getByLabel('Load a run').setInputFiles({ name: 'broken.json', mimeType: 'application/json',
    buffer: Buffer.from('{"version": 1, "physics": {') });
  await page.getByRole('alert').filter({ hasText: /^broken\.json was not loaded: the parameter file is not valid JSON for ball-in-a-cup: .*line 1 column \d+\. The view is as it was\.$/ }).waitFor();
  await page.getByLabel('Load a run').setInputFiles({ name: 'newer.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...file, version: 2 })) });
  await page.getByRole('alert').filter({ hasText: 'newer.json was not loaded: the file is version 2 of the parameter format; this RL Lab reads version 1. The view is as it was.' }).waitFor();
  await page.getByLabel('Load a run').setInputFiles({ name: 'fast.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...file, physics: { ...file.physics, time_step: 0.5 } })) });
  await page.getByRole('alert').filter({ hasText: /^fast\.json was not loaded: the time step τ_s \(time_step\) must lie in \(0, 0\.01\] s, got 0\.5/ }).waitFor();
  assert.equal(await length.inputValue(), '2.3');
  assert.equal((await data(page.locator('.ps-run-power'))).returns, again.returns, 'the runs are kept');
  assert.equal((await download()).text, saved.text, 'the run is kept');
  await page.screenshot({ path: join(OUT, 'policy-search-run-file.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});
