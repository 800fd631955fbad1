// End-to-end: the Deep RL tab in Debian's Chromium — the cart-pole DQN
// trained to balancing in the browser (the training budget per seed, and the
// same episode count as the command line's run of that seed), watching the
// greedy agent, the network's JSON downloaded and loaded back, bad files,
// Catch and the gridworld, and screenshots mid-training at three sizes.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { openApp, OUT, ROOT, useBrowser } from './lib.mjs';

const env = useBrowser();
const CLI = process.env.RL_LAB_CLI || join(ROOT, 'target', 'release', 'rl-lab');
/** Seeds whose in-browser training to balancing is measured. */
const SEEDS = (process.env.RL_LAB_DEEP_SEEDS || '0,1,2').split(',').map(Number);

/** Opens the app on the Deep RL tab. */
async function openDeep(options) {
  const opened = await openApp(env.browser, env.server.url, options);
  await opened.page.getByRole('tab', { name: 'Deep RL' }).click();
  await opened.page.locator('section.deep').waitFor({ state: 'visible' });
  return opened;
}

const deep = (page) => page.locator('section.deep').evaluate((el) => ({ ...el.dataset }));

/** Resolves when the run is no longer training; returns the section's data. */
async function finished(page, timeout) {
  await page.waitForFunction(() => document.querySelector('section.deep')?.dataset.status !== 'training', null,
    { timeout, polling: 200 });
  return deep(page);
}

/** Pixels of a canvas that are not white. */
const ink = (locator) => locator.evaluate((c) => {
  const { data } = c.getContext('2d').getImageData(0, 0, c.width, c.height);
  let n = 0;
  for (let i = 0; i < data.length; i += 4) if (data[i] + data[i + 1] + data[i + 2] < 720) n++;
  return n;
});

/** Sets a text field and commits it as a person does (type, Enter). */
async function setField(page, label, value) {
  const field = page.getByLabel(label, { exact: true });
  await field.fill(String(value));
  await field.press('Enter');
}

/** The command line's run of the same seed, if the CLI is built. */
function cliEpisodes(seed) {
  if (!existsSync(CLI)) return null;
  const out = JSON.parse(execFileSync(CLI, ['cartpole', 'train', '--learner', 'dqn', '--seed', String(seed),
    '--until-solved', '--format', 'json'], { encoding: 'utf8' }));
  return { episodes: out.episode_lengths.length, mean: out.evaluation.mean_length };
}

test('budget: the cart-pole DQN balances in the browser; the same run as the CLI; screenshots mid-training', async () => {
  const { context, page, errors } = await openDeep({ viewport: { width: 1920, height: 1080 } });
  const results = [];
  for (const seed of SEEDS) {
    await setField(page, 'Seed', seed);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    assert.equal((await deep(page)).status, 'training');
    if (seed === SEEDS[0]) {
      // Mid-training: the replay memory is filling and the minibatches run.
      await page.waitForFunction(() => Number(document.querySelector('section.deep').dataset.episodes) >= 60,
        null, { timeout: 120_000, polling: 100 });
      await page.screenshot({ path: join(OUT, 'deep-1920x1080.png') });
      await page.screenshot({ path: join(OUT, 'deep-1920x1080-full.png'), fullPage: true });
      await page.setViewportSize({ width: 1024, height: 768 });
      await page.waitForFunction(() => document.querySelector('.deep-chart').width > 0);
      await page.waitForTimeout(400); // a snapshot of the pictures at the new size
      await page.screenshot({ path: join(OUT, 'deep-1024x768.png') });
      await page.setViewportSize({ width: 390, height: 844 });
      await page.waitForTimeout(400);
      await page.screenshot({ path: join(OUT, 'deep-390x844.png') });
      await page.screenshot({ path: join(OUT, 'deep-390x844-full.png'), fullPage: true });
      await page.setViewportSize({ width: 1920, height: 1080 });
      // The page answers while training: the charts' labels follow the episodes.
      const label = await page.locator('canvas.deep-returns').getAttribute('aria-label');
      assert.match(label, /^Return per episode \(moving average of \d+\): \d+ episodes/);
    }
    const run = await finished(page, 300_000);
    assert.equal(run.status, 'solved', `seed ${seed}: ${JSON.stringify(run)}`);
    const r = {
      seed,
      seconds: Number(run.solvedMs) / 1000,
      computeS: Number(run.computeMs) / 1000,
      episodes: Number(run.solvedEpisodes),
      steps: Number(run.solvedSteps),
    };
    results.push(r);
    console.log(`budget: seconds of in-browser DQN training to balance the cart-pole, seed ${seed}: `
      + `${r.seconds.toFixed(1)} s (${r.episodes} episodes, ${r.steps} environment steps, `
      + `${r.computeS.toFixed(1)} s of compute; want ≤ 30 s)`);
    assert.match(await page.locator('output.run-status').innerText(),
      /^Balanced: the greedy policy's mean length over 100 evaluation episodes is (47[5-9]|4[89]\d|500)(\.\d)? \(goal 475\)/);
    // One seed is one run, in the browser and on the command line.
    const cli = cliEpisodes(seed);
    if (cli) {
      assert.equal(r.episodes, cli.episodes, `seed ${seed}: browser ${r.episodes} episodes, CLI ${cli.episodes}`);
      assert.ok(cli.mean >= 475);
    }
  }
  // Every picture has ink after a run.
  for (const sel of ['canvas.deep-returns', 'canvas.deep-loss', 'canvas.deep-value', 'canvas.deep-epsilon',
    'canvas.deep-replay-canvas', 'canvas.deep-td-canvas', 'canvas.deep-phase', 'canvas.deep-network-canvas']) {
    assert.ok(await ink(page.locator(sel)) > 2000, sel);
  }
  const replay = page.locator('.deep-replay-count');
  assert.match(await replay.innerText(), /^D holds \d+ of N = 50000 transitions\. The last minibatch replayed 64 of them/);

  // Watch the balancing agent: it moves at real time (50 steps/s) and keeps the pole up.
  await page.getByRole('button', { name: 'Watch the greedy agent' }).click();
  const anim = page.locator('canvas.deep-anim');
  await page.waitForFunction(() => Number(document.querySelector('canvas.deep-anim').dataset.step) >= 5);
  const t0 = Date.now();
  const s0 = Number(await anim.getAttribute('data-step'));
  await page.waitForTimeout(2000);
  const s1 = Number(await anim.getAttribute('data-step'));
  const rate = (s1 - s0) / ((Date.now() - t0) / 1000);
  console.log(`budget: watching the greedy DQN agent animates at ${rate.toFixed(1)} steps/s (want 50)`);
  assert.ok(rate > 30 && rate < 62, `rate ${rate}`);
  assert.notEqual(await anim.getAttribute('data-end'), 'terminated', 'the trained agent keeps the pole up');
  assert.match(await anim.getAttribute('aria-label'), /^Cart-pole of the greedy agent: step \d+, θ = /);
  await page.screenshot({ path: join(OUT, 'deep-watch.png') });
  await page.getByRole('button', { name: 'Stop watching' }).click();

  // Download the network, forget the run, load the file: the same Q picture
  // and the same file again.
  const phaseLabel = await page.locator('canvas.deep-phase').getAttribute('aria-label');
  const download = async () => {
    const [d] = await Promise.all([page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download the network (JSON)' }).click()]);
    const path = join(OUT, d.suggestedFilename());
    await d.saveAs(path);
    return { path, name: d.suggestedFilename(), text: await readFile(path, 'utf8') };
  };
  const saved = await download();
  assert.equal(saved.name, 'rl-lab-dqn-cartpole-network.json');
  const json = JSON.parse(saved.text);
  assert.equal(json.format, 'rl-lab-network');
  assert.deepEqual(json.layers.map((l) => [l.inputs, l.outputs]), [[4, 128], [128, 2]]);
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  assert.equal((await deep(page)).status, 'idle');
  await page.getByLabel('Load a network file').setInputFiles(saved.path);
  await page.getByRole('status').filter({ hasText: 'Loaded the network rl-lab-dqn-cartpole-network.json (4 → 128 → 2)' }).waitFor();
  await page.waitForFunction((before) => document.querySelector('canvas.deep-phase').getAttribute('aria-label') === before,
    phaseLabel, { timeout: 5000 });
  assert.equal((await deep(page)).status, 'stopped');
  const again = await download();
  assert.equal(again.text, saved.text, 'the round trip is exact');
  // The loaded network balances too.
  await page.getByRole('button', { name: 'Watch the greedy agent' }).click();
  await page.waitForFunction(() => Number(document.querySelector('canvas.deep-anim').dataset.step) >= 100, null,
    { timeout: 10_000 });
  assert.notEqual(await anim.getAttribute('data-end'), 'terminated');
  await page.getByRole('button', { name: 'Stop watching' }).click();

  // A bad file: a located message, and the network stays.
  await page.getByLabel('Load a network file').setInputFiles({ name: 'broken.json', mimeType: 'application/json',
    buffer: Buffer.from('{"format": "rl-lab-network", "version": 1, "layers": [') });
  const alert = page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.innerText(), /^broken\.json is not valid JSON: .*line 1 column \d+/);
  await page.getByLabel('Load a network file').setInputFiles({ name: 'catch.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...json, layers: [{ ...json.layers[0], inputs: 50, weights: new Array(50 * 128).fill(0) }, json.layers[1]] })) });
  await page.getByRole('alert').filter({ hasText: 'catch.json: the network takes 50 inputs and gives 2 outputs, but this task needs 4 inputs and 2 outputs' }).waitFor();
  assert.equal((await download()).text, saved.text, 'the network is kept');
  assert.deepEqual(errors, []);
  await context.close();
});

test('Catch from pixels and the gridworld beside value iteration; the Q table goes out and comes back', async () => {
  const { context, page, errors } = await openDeep({ viewport: { width: 1600, height: 1000 } });
  await page.getByLabel('Task').selectOption('catch');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  const run = await finished(page, 120_000);
  assert.equal(run.status, 'solved', JSON.stringify(run));
  console.log(`budget: seconds of in-browser DQN training to catch 90 % in Catch, seed 0: ${(Number(run.solvedMs) / 1000).toFixed(1)} s (${run.solvedEpisodes} games)`);
  assert.match(await page.locator('.deep-check').innerText(), /catch rate (9\d|100) % over 100 games/);
  // The policy table: under the ball the paddle stays (mostly).
  const under = await page.locator('.deep-policy-table td.under').evaluateAll((tds) => tds.map((t) => t.dataset.action));
  assert.equal(under.length, 5);
  await page.locator('.deep-catch').screenshot({ path: join(OUT, 'deep-catch.png') });
  await page.getByRole('button', { name: 'Watch the greedy agent' }).click();
  await page.waitForFunction(() => document.querySelector('section.deep').dataset.watching === 'true');
  assert.match(await page.locator('canvas.deep-catch').getAttribute('aria-label'), /^Catch screen: the ball in row \d+, column \d, the paddle in column \d; the network chooses (left|stay|right)/);
  await page.getByRole('button', { name: 'Stop watching' }).click();

  // The gridworld (the Plan view's AIMA 4 × 3).
  await page.getByLabel('Task').selectOption('gridworld');
  await setField(page, 'Episode limit', 300);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  assert.equal((await finished(page, 120_000)).status, 'out-of-episodes');
  assert.equal(await page.locator('section.deep [role=grid]').count(), 2);
  await page.locator('.deep-stage').screenshot({ path: join(OUT, 'deep-gridworld.png') });
  const [d] = await Promise.all([page.waitForEvent('download'),
    page.getByRole('button', { name: 'Download the Q table (JSON)' }).click()]);
  const path = join(OUT, d.suggestedFilename());
  await d.saveAs(path);
  const table = JSON.parse(await readFile(path, 'utf8'));
  assert.equal(table.format, 'rl-lab-q-table');
  assert.deepEqual([table.rows, table.cols], [3, 4]);
  assert.equal(table.q[1][1], null, 'the wall');
  await page.getByLabel('Load a Q table to compare').setInputFiles(path);
  await page.getByRole('status').filter({ hasText: `Loaded the Q table ${d.suggestedFilename()}` }).waitFor();
  assert.equal(await page.locator('.deep-truth').getAttribute('data-disagreements'), '0', 'its own table agrees');
  await page.getByRole('button', { name: 'Compare with value iteration again' }).click();
  // A table of another size is refused with both sizes.
  await page.getByLabel('Load a Q table to compare').setInputFiles({ name: 'small.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...table, rows: 1, cols: 1, q: [[null]] })) });
  await page.getByRole('alert').filter({ hasText: 'small.json is a 1 × 1 table, but the layout is 3 × 4.' }).waitFor();
  assert.deepEqual(errors, []);
  await context.close();
});

test('a Deep RL run keeps training while another tab is shown; the tab draws in a 320 × 480 window', async () => {
  const { context, page, errors } = await openDeep({ viewport: { width: 320, height: 480 } });
  await page.getByLabel('Task').selectOption('catch');
  await page.getByRole('checkbox', { name: /^Stop once solved/ }).uncheck();
  await setField(page, 'Episode limit', 100000);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => Number(document.querySelector('section.deep').dataset.episodes) > 0);
  const before = Number((await deep(page)).episodes);
  await page.getByRole('tab', { name: 'Plan: value & policy iteration' }).click();
  await page.getByRole('grid').waitFor();
  assert.equal(await page.locator('section.deep').count(), 0, 'only the shown view is in the page');
  await page.waitForTimeout(1000);
  await page.getByRole('tab', { name: 'Deep RL' }).click();
  await page.locator('section.deep').waitFor();
  const after = Number((await deep(page)).episodes);
  assert.ok(after > before + 50, `the run went on while Plan was shown: ${before} → ${after} games`);
  // The pictures are drawn again in the new canvases.
  await page.waitForFunction(() => {
    const c = document.querySelector('canvas.deep-returns');
    return c && c.width > 0 && c.getContext('2d').getImageData(0, 0, c.width, c.height).data.some((v, i) => i % 4 === 0 && v < 200);
  });
  await page.getByRole('button', { name: 'Stop', exact: true }).click();
  await page.screenshot({ path: join(OUT, 'narrow-deep.png'), fullPage: true });
  const overflow = await page.evaluate(() => document.querySelector('section.deep').scrollWidth - document.querySelector('section.deep').clientWidth);
  assert.ok(overflow <= 1, `the view fits the width (overflow ${overflow} px)`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a field typed into while training redraws the pictures keeps what is typed until Enter', async () => {
  const { context, page, errors } = await openDeep({ viewport: { width: 1280, height: 800 } });
  await page.getByLabel('Task').selectOption('catch');
  await page.getByRole('checkbox', { name: /^Stop once solved/ }).uncheck();
  await setField(page, 'Episode limit', 100000);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => Number(document.querySelector('section.deep').dataset.pictures) > 2);
  const seed = page.getByLabel('Seed', { exact: true });
  await seed.click();
  await seed.press('Control+a');
  // Typed a key at a time; the view re-renders with new pictures meanwhile.
  const before = Number((await deep(page)).pictures);
  await seed.pressSequentially('12345', { delay: 150 });
  await page.waitForFunction((n) => Number(document.querySelector('section.deep').dataset.pictures) > n + 1, before);
  assert.equal((await deep(page)).status, 'training');
  assert.equal(await seed.inputValue(), '12345', 'the re-renders left the typed text alone');
  await seed.press('Enter');
  await page.getByRole('button', { name: 'Stop', exact: true }).click();
  await page.waitForFunction(() => document.querySelector('section.deep').dataset.status !== 'training');
  // The committed seed is the next run's.
  assert.equal(await seed.inputValue(), '12345');
  assert.deepEqual(errors, []);
  await context.close();
});
