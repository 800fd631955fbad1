// End-to-end: the Cart-pole tab in Debian's Chromium — the animation, playing
// with the arrow keys, parameters, training with its curves, the training
// budget, side by side, and imitation of the student's play.
import test from 'node:test';
import assert from 'node:assert/strict';

import { join } from 'node:path';
import { openApp, OUT, useBrowser } from './lib.mjs';

const env = useBrowser();

/** Opens the app on the Cart-pole tab; resolves to { context, page, errors, anim }. */
async function openCartpole(options) {
  const opened = await openApp(env.browser, env.server.url, options);
  await opened.page.getByRole('tab', { name: 'Cart-pole' }).click();
  const anim = opened.page.getByRole('img', { name: /^Cart-pole animation/ });
  await anim.waitFor({ state: 'visible' });
  return { ...opened, anim };
}

const data = async (locator) => locator.evaluate((el) => ({ ...el.dataset }));
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

/** Resolves when the run section of slot `a`/`b` has a final status. */
async function finished(page, slot, timeout = 60_000) {
  await page.waitForFunction(
    (s) => ['solved', 'out-of-episodes', 'stopped'].includes(document.querySelector(`.cp-run-${s}`)?.dataset.status),
    slot, { timeout, polling: 100 });
  return page.locator(`.cp-run-${slot}`).evaluate((el) => ({ ...el.dataset }));
}

/** Pixels of `canvas` close to the colour (r, g, b), and the variance of the grey levels. */
async function inkOf(locator, [r, g, b]) {
  return locator.evaluate((c, [r, g, b]) => {
    const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
    let near = 0; let sum = 0; let sum2 = 0; const n = data.length / 4;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 60) near++;
      const v = (data[i] + data[i + 1] + data[i + 2]) / 3;
      sum += v; sum2 += v * v;
    }
    return { near, variance: sum2 / n - (sum / n) ** 2 };
  }, [r, g, b]);
}

test('the cart-pole animates; ← and → push the cart that way; the view draws its canvases', async () => {
  const { context, page, errors, anim } = await openCartpole();
  const before = await data(anim);
  assert.equal(before.step, '0');
  assert.equal(before.driver, 'play');
  assert.match(await anim.getAttribute('aria-label'), /step 0, t = 0\.00 s, x = -?\d\.\d{3} m, θ = -?\d+\.\d{2}°/);
  // Waiting for the first push: nothing moves.
  await sleep(300);
  assert.equal((await data(anim)).step, '0');

  // Slow motion (0.25×: 12.5 steps/s) so that the push can be watched.
  await page.getByLabel('Speed').selectOption('0.25');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => Number(document.querySelector('.cp-anim').dataset.step) >= 2);
  const r1 = await data(anim);
  const shot1 = await anim.screenshot();
  await sleep(400);
  const r2 = await data(anim);
  const shot2 = await anim.screenshot();
  assert.ok(Number(r2.step) > Number(r1.step), `steps ${r1.step} → ${r2.step}`);
  assert.ok(Number(r2.x) > Number(r1.x), `pushed right: x ${r1.x} → ${r2.x}`);
  assert.ok(!shot1.equals(shot2), 'two frames of the animation differ');
  assert.match(await anim.getAttribute('aria-label'), /pushing right/);
  await page.screenshot({ path: join(OUT, 'cartpole-play.png'), fullPage: false });

  // A new episode pushed left moves the cart left.
  await page.getByRole('button', { name: 'New episode' }).click();
  assert.equal((await data(anim)).step, '0');
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => Number(document.querySelector('.cp-anim').dataset.step) >= 2);
  const l1 = await data(anim);
  await sleep(400);
  const l2 = await data(anim);
  assert.ok(Number(l2.x) < Number(l1.x), `pushed left: x ${l1.x} → ${l2.x}`);

  // Always pushing one way, the pole falls within a few seconds, and the
  // student's best episode is counted.
  await page.getByLabel('Speed').selectOption('1');
  await page.waitForFunction(() => document.querySelector('.cp-anim').dataset.end !== '', null, { timeout: 10_000 });
  assert.match(await page.locator('.cp-score').innerText(), /Best so far: [1-9]\d* steps/);
  // The trace plot below shows the episode's x (blue) and θ (orange).
  const trace = page.getByRole('img', { name: /^x and θ over the current episode/ });
  await sleep(200);
  const blue = await inkOf(trace, [36, 86, 166]);
  const orange = await inkOf(trace, [200, 120, 20]);
  assert.ok(blue.variance > 50 && blue.near > 30 && orange.near > 30, `trace ${JSON.stringify({ blue, orange })}`);
  await page.screenshot({ path: join(OUT, 'cartpole-fallen.png') });
  // The on-screen buttons push too.
  await page.getByRole('button', { name: 'Push right →' }).click();
  await page.waitForFunction(() => Number(document.querySelector('.cp-anim').dataset.step) >= 1);
  assert.match(await anim.getAttribute('aria-label'), /pushing right/);

  assert.deepEqual(errors, []);
  await context.close();
});

test('a bad parameter shows a message and keeps the old value; Reset to defaults', async () => {
  const { context, page, errors } = await openCartpole();
  const exact = page.getByLabel('Pole mass m (kg), exact value');
  await exact.fill('-1');
  await exact.press('Enter');
  const alert = page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.innerText(), /^Pole mass m \(kg\): [−-]1 kg is out of range: it must lie in \(0 kg, 1000 kg\]; it stays 0\.1\.$/);
  // The field's units and short numbers (#17 item 15): degrees, not radians; 1e+308, not 309 digits.
  const theta = page.getByLabel('Angle limit θ_max (°), exact value');
  for (const [typed, said] of [['720', /^Angle limit θ_max \(°\): 720° is out of range: it must lie in \(0°, 90°\]; it stays 12\.$/],
    ['1e308', /1e\+308° is out of range/], ['abc', /`abc` is not a number; it stays 12\./]]) {
    await theta.fill(typed);
    await theta.press('Enter');
    assert.match(await alert.innerText(), said, typed);
    assert.ok((await alert.innerText()).length < 120, `a short message for ${typed}`);
    assert.equal(await theta.inputValue(), '12');
  }
  // A step limit is a whole number: 1.5 is refused, not rounded to 2.
  const limit = page.getByLabel('Step limit, exact value');
  await limit.fill('1.5');
  await limit.press('Enter');
  assert.match(await alert.innerText(), /^Step limit: 1\.5 is not a whole number; it stays 500\.$/);
  assert.equal(await page.locator('#cp-max-steps').getAttribute('data-value'), '500');
  assert.equal(await exact.inputValue(), '0.1');
  assert.equal(await page.locator('#cp-pole-mass').getAttribute('data-value'), '0.1');
  // A valid edit clears the message; Reset to defaults restores Gymnasium's values.
  await exact.fill('0.5');
  await exact.press('Enter');
  await alert.waitFor({ state: 'detached' });
  assert.equal(await page.locator('#cp-pole-mass').getAttribute('data-value'), '0.5');
  await page.getByLabel('Gravity g (m/s²)', { exact: true }).fill('20');
  assert.equal(await page.locator('#cp-gravity').getAttribute('data-value'), '20');
  await page.getByLabel('Integrator').selectOption('semi-implicit');
  await page.getByRole('button', { name: 'Reset to defaults' }).click();
  assert.equal(await page.locator('#cp-pole-mass').getAttribute('data-value'), '0.1');
  assert.equal(await page.locator('#cp-gravity').getAttribute('data-value'), '9.8');
  assert.equal(await page.getByLabel('Integrator').inputValue(), 'euler');
  assert.deepEqual(errors, []);
  await context.close();
});

test('budget: BOXES and REINFORCE train in the browser to 500 steps on 100/100; curves drawn; Watch balances at real time', async () => {
  const { context, page, errors, anim } = await openCartpole();
  const results = {};
  for (const [id, name] of [['reinforce', 'REINFORCE'], ['boxes', 'BOXES Q-learning']]) {
    await page.getByLabel('Learner A').selectOption(id);
    await page.getByLabel('Learner B (side by side)').selectOption('none');
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    // The page stays responsive while training: the progress bar has an
    // accessible name and the animation canvas still answers.
    await page.getByRole('progressbar', { name: 'Training progress A' }).waitFor();
    const run = await finished(page, 'a');
    assert.equal(run.status, 'solved', `${name}: ${JSON.stringify(run)}`);
    results[id] = { name, seconds: Number(run.solvedMs) / 1000, episodes: Number(run.solvedEpisodes), computeS: Number(run.computeMs) / 1000 };
  }
  const line = Object.values(results)
    .map((r) => `${r.name} ${r.seconds.toFixed(2)} s (${r.episodes} episodes, ${r.computeS.toFixed(2)} s of compute)`)
    .join('; ');
  console.log(`budget: seconds of in-browser training to reach 500 steps on 100/100 evaluation episodes, seed 0: ${line} (want ≤ 10 s)`);
  // The seconds are printed, not asserted: speed goals are benchmarks.
  assert.ok(results.boxes.seconds > 0 && results.reinforce.seconds > 0, line);
  // The same episode counts as the native run of the same seed
  // (`cargo run --release --example cartpole_learning -- boxes reinforce seeds=0..1`:
  // boxes 5610, reinforce 180): one seed is one run in the browser and natively.
  assert.equal(results.reinforce.episodes, 180);
  assert.equal(results.boxes.episodes, 5610);

  // The BOXES view lights the current box.
  const boxes = page.getByRole('img', { name: /^BOXES of learner A/ });
  assert.match(await boxes.getAttribute('aria-label'), /162 boxes; the cart-pole is in box \d+/);
  // The learning curve is drawn.
  const curves = page.getByRole('img', { name: /^Learning curves/ });
  const ink = await inkOf(curves, [36, 86, 166]);
  assert.ok(ink.variance > 50 && ink.near > 200, `curve ${JSON.stringify(ink)}`);

  // Watch the trained policy: real time is 50 steps/s at τ = 0.02.
  await page.getByRole('button', { name: 'Watch A' }).click();
  assert.equal((await data(anim)).driver, 'watch-a');
  // The cart is on the screen, wherever the page was scrolled to press Watch (#17 item 16).
  const seen = await anim.evaluate((el) => { const r = el.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, h: innerHeight }; });
  assert.ok(seen.top >= -1 && seen.bottom <= seen.h + 1, `Watch brings the cart into view: ${JSON.stringify(seen)}`);
  await page.waitForFunction(() => Number(document.querySelector('.cp-anim').dataset.step) >= 5);
  const t0 = Date.now();
  const s0 = Number((await data(anim)).step);
  await sleep(2000);
  const s1 = Number((await data(anim)).step);
  const rate = (s1 - s0) / ((Date.now() - t0) / 1000);
  console.log(`budget: Watch animates at ${rate.toFixed(1)} steps/s at real time (want 50)`);
  assert.ok(rate > 30 && rate < 62, `rate ${rate}`);
  assert.equal((await data(anim)).end, '', 'the trained policy keeps the pole up');
  await page.screenshot({ path: join(OUT, 'cartpole-boxes.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('side by side: two learners on one seed, both curves on one chart; Stop stops', async () => {
  const { context, page, errors } = await openCartpole();
  await page.getByLabel('Learner A').selectOption('finite-difference');
  await page.getByLabel('Learner B (side by side)').selectOption('reinforce');
  await page.getByLabel('Seed').fill('3');
  await page.getByLabel('Seed').press('Enter');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  const a = await finished(page, 'a');
  const b = await finished(page, 'b');
  assert.equal(a.status, 'solved');
  assert.equal(b.status, 'solved');
  assert.equal(a.seed, '3');
  assert.equal(b.seed, '3');
  const curves = page.getByRole('img', { name: /^Learning curves/ });
  assert.match(await curves.getAttribute('aria-label'), /A Finite-difference policy search over \d+ episodes; B REINFORCE over \d+ episodes/);
  const blue = await inkOf(curves, [36, 86, 166]);
  const orange = await inkOf(curves, [214, 110, 20]);
  assert.ok(blue.near > 100 && orange.near > 100, `blue ${blue.near}, orange ${orange.near}`);
  await curves.screenshot({ path: join(OUT, 'cartpole-side-by-side.png') });

  // A long run (BOXES with a high limit) can be stopped, and continues.
  await page.getByLabel('Learner A').selectOption('boxes');
  await page.getByLabel('Learner B (side by side)').selectOption('none');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => Number(document.querySelector('.cp-run-a').dataset.episodes) >= 100);
  await page.getByRole('button', { name: 'Stop' }).click();
  const stopped = await page.locator('.cp-run-a').evaluate((el) => ({ ...el.dataset }));
  assert.equal(stopped.status, 'stopped');
  await sleep(300);
  assert.equal((await page.locator('.cp-run-a').getAttribute('data-episodes')), stopped.episodes, 'no training after Stop');
  assert.deepEqual(errors, []);
  await context.close();
});

test('imitation: the student plays, the clone learns from the recorded play, and the page shows where it fails', async () => {
  const { context, page, errors, anim } = await openCartpole();
  // Without play there is nothing to clone: a message, no crash.
  await page.getByLabel('Learner A').selectOption('imitation-play');
  await page.getByLabel('Learner B (side by side)').selectOption('none');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  assert.match(await page.getByRole('alert').innerText(), /nothing recorded yet/);
  // Play three episodes: push against the lean (a crude controller).
  for (let episode = 0; episode < 3; episode++) {
    await page.keyboard.press('ArrowRight');
    for (let k = 0; k < 200; k++) {
      const d = await data(anim);
      if (d.end !== '') break;
      await page.keyboard.press(Number(d.theta) > 0 ? 'ArrowRight' : 'ArrowLeft');
      await sleep(40);
    }
    await page.waitForFunction(() => document.querySelector('.cp-anim').dataset.end !== '', null, { timeout: 20_000 });
  }
  assert.match(await page.locator('.cp-score').innerText(), /Recorded [3-9] episodes \(\d+ state–action pairs\)/);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  const run = await finished(page, 'a');
  assert.ok(['solved', 'out-of-episodes'].includes(run.status), run.status);
  const panel = page.getByRole('region', { name: 'Where the clone fails' });
  assert.match(await panel.innerText(), /The clone balanced (\d+\/100|all 100) evaluation episodes/);
  assert.match(await panel.innerText(), /Clone: push right iff/);
  if (run.status !== 'solved') {
    await page.getByRole('button', { name: 'Watch it fail' }).click();
    assert.equal((await data(anim)).driver, 'watch-a');
    await page.waitForFunction(() => document.querySelector('.cp-anim').dataset.end !== '', null, { timeout: 20_000 });
  }
  const picture = page.getByRole('img', { name: /recorded states/ });
  const ink = await inkOf(picture, [150, 150, 155]);
  assert.ok(ink.variance > 20, `imitation picture ${JSON.stringify(ink)}`);
  await page.screenshot({ path: join(OUT, 'cartpole-imitation.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});
