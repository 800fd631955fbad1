// End-to-end: the Learn view (TD, Q-learning, SARSA, ADP) driven as a lecturer would.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';

import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { openApp, dragSlider, ROOT, OUT, useBrowser } from './lib.mjs';

const CLI = process.env.RL_LAB_CLI || join(ROOT, 'target', 'release', 'rl-lab');

/** The core's optimal policy from the command line: per "r,c" the tied best actions (sorted). */
function coreTies(args) {
  const out = JSON.parse(execFileSync(CLI, ['solve', ...args, '--format', 'json', '--tolerance', '1e-12'], { encoding: 'utf8' }));
  const ties = {};
  const utilities = {};
  out.q_values.forEach((row, r) => row.forEach((q, c) => {
    if (!q) return;
    const best = Math.max(...Object.values(q));
    ties[`${r},${c}`] = Object.keys(q).filter((a) => Math.abs(q[a] - best) <= 1e-9 * Math.max(1, Math.abs(best))).sort();
  }));
  out.utilities.forEach((row, r) => row.forEach((u, c) => { if (u !== null) utilities[`${r},${c}`] = u; }));
  return { ties, utilities, policy: out.policy };
}

const env = useBrowser();

async function openLearn(page) {
  await page.getByRole('tab', { name: 'Learn: TD & Q-learning' }).click();
  await page.getByRole('button', { name: 'Step', exact: true }).waitFor();
}

/** Types into a labelled text field and commits it (a change event). */
async function setField(page, label, value) {
  const field = page.getByLabel(label, { exact: true });
  await field.fill(String(value));
  await field.press('Tab');
}

/** The learner panel's cells: "r,c" -> { policy, ties, utility } for cells with a value. */
async function panelCells(page, n = 1) {
  return page.locator(`.learner-${n} [role=gridcell][data-utility]`).evaluateAll((cells) => Object.fromEntries(cells.map((c) => [
    `${c.dataset.row},${c.dataset.col}`,
    { policy: c.dataset.policy, ties: (c.dataset.ties || '').split(' ').filter(Boolean).sort(), utility: Number(c.dataset.utility) },
  ])));
}

/** Pixel statistics of a canvas: how many pixels are not white, and the variance of their brightness. */
async function canvasInk(page, selector) {
  return page.locator(selector).evaluate((cv) => {
    const ctx = cv.getContext('2d');
    const { data } = ctx.getImageData(0, 0, cv.width, cv.height);
    let ink = 0; let sum = 0; let sum2 = 0; const n = data.length / 4;
    for (let i = 0; i < data.length; i += 4) {
      const v = (data[i] + data[i + 1] + data[i + 2]) / 3;
      if (v < 245) ink++;
      sum += v; sum2 += v * v;
    }
    return { ink, variance: sum2 / n - (sum / n) ** 2, dataUrl: cv.toDataURL().length, width: cv.width };
  });
}

async function runAndWait(page, timeout = 20000) {
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.locator('progress[data-finished="true"]').waitFor({ timeout });
}

test('200 Q-learning episodes on the (deterministic) AIMA grid: progress finishes, charts drawn, policy optimal', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1440, height: 900 } });
  // Noise 0 in the Plan view: with α = 1 Q-learning then learns Q* exactly, so
  // the learned arrows (ties included) must be value iteration's.
  await dragSlider(page, 'Noise', 0);
  await openLearn(page);
  await setField(page, 'Learning rate α, exact value', 1);
  assert.equal(await page.getByLabel('Episodes per Run').inputValue(), '200');
  await runAndWait(page);
  const progress = page.getByRole('progressbar', { name: 'Training progress' });
  assert.equal(await progress.getAttribute('value'), '200');
  assert.equal(await progress.getAttribute('max'), '200');
  assert.match(await page.locator('.run-status').innerText(), /Ran 200 episodes in \d+ ms/);
  assert.equal(await page.locator('.learner-1').getAttribute('data-episodes'), '200');
  // The charts are drawn (on the next frame): not blank.
  await page.locator('.learn-charts[data-drawn-points="200"]').waitFor();
  for (const sel of ['#returns-chart', '#rms-chart']) {
    const ink = await canvasInk(page, sel);
    assert.ok(ink.ink > 2000 && ink.variance > 100, `${sel} looks blank: ${JSON.stringify(ink)}`);
  }
  const want = coreTies(['--preset', 'aima-4x3', '--noise', '0']);
  const got = await panelCells(page);
  let compared = 0;
  for (const [key, ties] of Object.entries(want.ties)) {
    assert.ok(got[key], `cell ${key} on the page`);
    assert.ok(ties.includes(got[key].policy), `cell ${key}: learned ${got[key].policy}, optimal ${ties}`);
    assert.deepEqual(got[key].ties, ties, `cell ${key}: tied best actions`);
    assert.ok(Math.abs(got[key].utility - want.utilities[key]) < 1e-9, `U at ${key}: ${got[key].utility} vs ${want.utilities[key]}`);
    compared++;
  }
  assert.equal(compared, 9, 'every open non-terminal cell compared');
  const rms = Number(await page.locator('.learner-1').getAttribute('data-rms'));
  assert.ok(rms < 1e-9, `RMS error ${rms}`);
  await page.getByLabel('Show the true values').check();
  await page.waitForTimeout(150);
  await page.screenshot({ path: join(OUT, 'learn-q-learning.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('Q-learning on the noisy AIMA grid: the RMS error against U* falls', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openLearn(page);
  await setField(page, 'Episodes per Run', 500);
  await runAndWait(page);
  const first = await page.locator('.learner-1').getAttribute('data-rms');
  // Learned values approach U* (the first episodes start from 0, RMS ≈ 0.7).
  assert.ok(Number(first) < 0.3, `RMS after 500 episodes: ${first}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('Step and Reset: one transition explained with its numbers, then a fresh learner', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openLearn(page);
  await page.getByRole('button', { name: 'Step', exact: true }).click();
  const panel = page.getByRole('region', { name: 'Last step of Learner 1' });
  const d = await panel.evaluate((el) => ({ ...el.dataset }));
  assert.equal(d.kind, 'value');
  assert.equal(Number(d.state), 8, 'the first step leaves the start cell (2,0)');
  const [oldV, target, alpha, newV] = [d.old, d.target, d.alpha, d.new].map(Number);
  assert.ok(Math.abs(newV - (oldV + alpha * (target - oldV))) < 1e-12);
  assert.match(await panel.locator('.update-numbers').innerText(), /^Q\(1,1\),\w+ ← 0\.000 \+ 0\.1·\(−0\.040 \+ 1·/);
  await page.getByRole('button', { name: 'Reset' }).click();
  assert.equal(await page.locator('.learner-1').getAttribute('data-steps'), '0');
  assert.match(await page.getByRole('region', { name: 'Last step of Learner 1' }).innerText(), /no step yet/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the arrow keys drive the agent (passive TD learns from it); SARSA says it cannot be driven', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openLearn(page);
  await page.getByLabel('Learner', { exact: true }).selectOption('td-optimal');
  const board = page.locator('.learner-1 .learn-grid');
  // A model-free learner of U shows no Q it never learned, and says what its arrows are (#17 item 14).
  await page.getByLabel('Show Q-values (triangles)').check();
  assert.equal(await board.getAttribute('data-q'), 'false');
  assert.match(await page.locator('.learner-1 .td-note').innerText(), /no Q-triangles to show.*true model P/);
  await page.getByLabel('Show Q-values (triangles)').uncheck();
  assert.match(await page.locator('.learner-1 .td-note').innerText(), /^The arrows are a one-step look-ahead with the true model P/);
  assert.equal(await board.getAttribute('data-agent'), '8', 'the agent waits at the start');
  await page.locator('.learn-explain').click();
  let presses = 0;
  while ((await board.getAttribute('data-agent')) === '8' && presses < 30) {
    await page.keyboard.press('ArrowUp');
    presses++;
  }
  assert.ok(presses < 30, 'the agent moved');
  assert.notEqual(await board.getAttribute('data-agent'), '8');
  assert.equal(await page.locator('.learner-1').getAttribute('data-steps'), String(presses));
  const d = await page.getByRole('region', { name: 'Last step of Learner 1' }).evaluate((el) => ({ ...el.dataset }));
  assert.equal(d.byHand, 'true');
  assert.equal(d.action, 'up');
  assert.match(await page.locator('.learn-explain .update-numbers').innerText(), /^U\(1,1\) ← /);
  // The Plan view's shortcuts stay quiet here: the page did not scroll or switch.
  assert.equal(await page.getByRole('tab', { name: 'Learn: TD & Q-learning' }).getAttribute('aria-selected'), 'true');
  // TD has learned from the keys: SARSA takes over at the reset, as the page says.
  await page.getByLabel('Learner', { exact: true }).selectOption('sarsa');
  await page.getByRole('button', { name: 'Reset with the new settings' }).click();
  await page.locator('.learn-explain').click();
  await page.keyboard.press('ArrowRight');
  assert.match(await page.getByRole('alert').innerText(), /SARSA chooses its next action itself/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a bad typed value gives a clear message and changes nothing', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openLearn(page);
  await setField(page, 'Seed', 'abc');
  assert.match(await page.getByRole('alert').innerText(), /Seed: `abc` is not a whole number/);
  await setField(page, 'Learning rate α, exact value', '1.5');
  assert.match(await page.getByRole('alert').innerText(), /out of range/);
  await page.getByRole('button', { name: 'Step', exact: true }).click();
  assert.equal(await page.locator('.learner-1').getAttribute('data-steps'), '1');
  assert.deepEqual(errors, []);
  await context.close();
});

test('ADP shows the learned P̂ beside the true P', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openLearn(page);
  await page.getByLabel('Learner', { exact: true }).selectOption('adp-active');
  await setField(page, 'Episodes per Run', 50);
  await runAndWait(page);
  await page.locator('.learner-1 [role=gridcell][data-row="2"][data-col="0"]').click();
  await page.getByLabel('Action a').selectOption('up');
  const table = page.getByRole('region', { name: 'Learned model' });
  const rows = await table.locator('tbody tr').evaluateAll((trs) => trs.map((tr) => [
    tr.querySelector('th').innerText, Number(tr.querySelector('.p-hat').innerText), Number(tr.querySelector('.p-true').innerText)]));
  // From (1,1) up: (1,2) with 0.8, (1,1) (bumping left) and (2,1) with 0.1 each.
  assert.deepEqual(rows.map((r) => [r[0], r[2]]).sort(), [['(1,1)', 0.1], ['(1,2)', 0.8], ['(2,1)', 0.1]]);
  const sum = rows.reduce((s, r) => s + r[1], 0);
  assert.ok(Math.abs(sum - 1) < 0.002, `P̂ sums to ${sum}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('side by side on the cliff: SARSA and Q-learning, each with its own grid and curve', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1440, height: 900 } });
  await page.getByLabel('Layout', { exact: true }).selectOption('cliff-walking');
  await openLearn(page);
  await page.getByLabel('Side by side: a second learner').check();
  await setField(page, 'ε at the start, exact value', 0.1);
  await setField(page, 'ε at the end, exact value', 0.1);
  await setField(page, 'Learning rate α, exact value', 0.5);
  await setField(page, 'Episodes per Run', 500);
  await runAndWait(page);
  assert.equal(await page.locator('.learner-1').getAttribute('data-learner'), 'q-learning');
  assert.equal(await page.locator('.learner-2').getAttribute('data-learner'), 'sarsa');
  for (const n of [1, 2]) {
    assert.equal(await page.locator(`.learner-${n} [role=gridcell]`).count(), 48);
    assert.equal(await page.locator(`.learner-${n}`).getAttribute('data-episodes'), '500');
  }
  // Sutton & Barto, Example 6.6: with ε = 0.1 SARSA's online return beats Q-learning's.
  const mean = async (n) => Number(await page.locator(`.learner-${n}`).getAttribute('data-mean-return'));
  const [q, sarsa] = [await mean(1), await mean(2)];
  assert.ok(sarsa > q, `SARSA ${sarsa} vs Q-learning ${q}`);
  // Q-learning's greedy path runs along the cliff edge: right from the cell above the start.
  assert.equal(await page.locator('.learner-1 [role=gridcell][data-row="2"][data-col="1"]').getAttribute('data-policy'), 'right');
  await page.locator('.learn-charts[data-drawn-points="500"]').waitFor();
  await page.waitForTimeout(100);
  await page.screenshot({ path: join(OUT, 'learn-side-by-side.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('Episode animates one episode at the chosen speed; Stop halts it; the heat map counts the visits', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1440, height: 900 } });
  await openLearn(page);
  const section = page.getByRole('region', { name: 'Learning from experience' });
  // Slowly: the episode is still going after a few hundred ms, and Stop halts it.
  await setField(page, 'Speed (steps per second), exact value', 5);
  const t0 = Date.now();
  await page.getByRole('button', { name: 'Episode' }).click();
  await page.locator('.learner-1:not([data-steps="0"])').waitFor();
  await page.waitForTimeout(500);
  assert.equal(await section.getAttribute('data-running'), 'true');
  const steps = Number(await page.locator('.learner-1').getAttribute('data-steps'));
  // The timer never runs ahead of the chosen speed (it may fall behind on a busy machine).
  const most = 5 * (Date.now() - t0) / 1000 + 1;
  assert.ok(steps >= 1 && steps <= most, `${steps} steps at 5 steps/s (at most ${most.toFixed(1)})`);
  await page.getByRole('button', { name: 'Stop' }).click();
  assert.equal(await section.getAttribute('data-running'), 'false');
  const stopped = await page.locator('.learner-1').getAttribute('data-steps');
  await page.waitForTimeout(400);
  assert.equal(await page.locator('.learner-1').getAttribute('data-steps'), stopped, 'nothing moves after Stop');
  // Fast: the episode runs to its end (a terminal) and the animation stops by itself.
  await setField(page, 'Speed (steps per second), exact value', 100);
  await page.getByRole('button', { name: 'Episode' }).click();
  await page.locator('.learn[data-running="false"]').waitFor({ timeout: 30000 });
  assert.equal(await page.locator('.learner-1').getAttribute('data-episodes'), '1');
  assert.ok(['3', '7'].includes(await page.locator('.learner-1 .learn-grid').getAttribute('data-agent')), 'ends in a terminal');
  assert.match(await page.locator('.learn-explain').innerText(), /episode 1 ended after \d+ steps \(reached a terminal\)/);
  // The heat map: drawn over the grid, with the counts N(s,a).
  await page.getByLabel('Visit counts N(s,a) (heat map)').check();
  assert.equal(await page.locator('.learner-1 .learn-grid').getAttribute('data-heat'), 'true');
  const ink = await canvasInk(page, '.learner-1 .agent-layer');
  assert.ok(ink.ink > 10000, `heat map drawn: ${JSON.stringify(ink)}`);
  await page.screenshot({ path: join(OUT, 'learn-heat-map.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('eligibility traces as a heat map: none without λ, e(s,a) with SARSA(λ)', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1440, height: 900 } });
  await openLearn(page);
  await page.getByLabel('Learner', { exact: true }).selectOption('sarsa');
  await page.getByLabel('Eligibility traces e(s,a) (heat map; set λ)').check();
  assert.equal(await page.locator('.learner-1 .learn-grid').getAttribute('data-heat-kind'), 'traces-off');
  await page.getByText('This learner keeps no eligibility traces').waitFor();
  await page.getByLabel('Eligibility traces', { exact: true }).selectOption('accumulating');
  for (let i = 0; i < 6; i++) await page.getByRole('button', { name: 'Step', exact: true }).click();
  assert.equal(await page.locator('.learner-1 .learn-grid').getAttribute('data-heat-kind'), 'traces');
  assert.equal(await page.getByText('This learner keeps no eligibility traces').count(), 0);
  const ink = await canvasInk(page, '.learner-1 .agent-layer');
  assert.ok(ink.ink > 10000, `traces drawn: ${JSON.stringify(ink)}`);
  // Its legend says what the colours count, up to the largest trace.
  const legend = page.locator('.learner-1 .heat-legend');
  assert.equal(await legend.getAttribute('data-heat-kind'), 'traces');
  assert.match(await legend.innerText(), /Eligibility traces e\(s,a\)[\s\S]*0 … \d/);
  // One heat map at a time: ticking visit counts unticks the traces (#17 item 13).
  await page.getByLabel('Visit counts N(s,a) (heat map)').check();
  assert.equal(await page.getByLabel('Eligibility traces e(s,a) (heat map; set λ)').isChecked(), false);
  assert.equal(await page.locator('.learner-1 .learn-grid').getAttribute('data-heat-kind'), 'visits');
  assert.match(await legend.innerText(), /Visit counts N\(s,a\)[\s\S]*0 … [1-6] \(log scale\)/);
  await page.getByLabel('Eligibility traces e(s,a) (heat map; set λ)').check();
  await page.screenshot({ path: join(OUT, 'learn-traces.png') });
  // Each grid on the page has its own accessible name.
  assert.equal(await page.getByRole('grid', { name: 'Learner 1: SARSA: learned values on AIMA 4x3' }).count(), 1);
  assert.deepEqual(errors, []);
  await context.close();
});

test('budget: a 10 000-episode Run on the AIMA grid, timed; the page keeps drawing frames during it', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openLearn(page);
  await setField(page, 'Episodes per Run', 10000);
  const result = await page.evaluate(async () => {
    const button = [...document.querySelectorAll('button')].find((b) => b.textContent === 'Run');
    const progress = document.querySelector('#train-progress');
    let frames = 0; let longest = 0; let last = performance.now(); let done = false;
    const tick = (t) => { frames++; longest = Math.max(longest, t - last); last = t; if (!done) requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
    const t0 = performance.now();
    button.click();
    await new Promise((ok) => {
      const poll = () => (progress.dataset.finished === 'true' ? ok() : setTimeout(poll, 1));
      poll();
    });
    const ms = performance.now() - t0;
    done = true;
    return { ms, frames, longest, reported: Number(progress.dataset.runMs) };
  });
  console.log(`budget: Learn Run of 10000 Q-learning episodes on aima-4x3: ${result.ms.toFixed(0)} ms in the page (the view reports ${result.reported.toFixed(0)} ms); ${result.frames} animation frames during it, longest gap ${result.longest.toFixed(0)} ms`);
  // Printed, not asserted (speed goals are benchmarks); the run yields to the page between chunks.
  assert.ok(result.frames >= 2, `only ${result.frames} frames`);
  assert.equal(await page.locator('.learner-1').getAttribute('data-episodes'), '10000');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the Q table downloads, loads back to compare and to continue from; a bad file is refused', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1440, height: 900 } });
  await openLearn(page);
  await setField(page, 'Episodes per Run', 100);
  await runAndWait(page);
  const learned = await panelCells(page);
  const [d] = await Promise.all([page.waitForEvent('download'),
    page.getByRole('button', { name: 'Download the Q table (JSON)' }).click()]);
  assert.equal(d.suggestedFilename(), 'rl-lab-q-learning-aima-4x3-q-table.json');
  const path = join(OUT, d.suggestedFilename());
  await d.saveAs(path);
  const table = JSON.parse(await readFile(path, 'utf8'));
  assert.equal(table.format, 'rl-lab-q-table');
  assert.deepEqual([table.rows, table.cols], [3, 4]);
  assert.equal(table.q[1][1], null, 'the wall');
  // Back in to compare: learner 1 agrees with its own table everywhere.
  await page.getByLabel('Load a Q table to compare').setInputFiles(path);
  await page.getByRole('status').filter({ hasText: `Loaded the Q table ${d.suggestedFilename()}` }).waitFor();
  const compare = page.locator('.learn-q-compare');
  assert.deepEqual([await compare.getAttribute('data-agree'), await compare.getAttribute('data-open'),
    await compare.getAttribute('data-max-diff')], ['9', '9', '0']);
  assert.equal(await page.locator('.learn-boards [role=grid]').count(), 2);
  // A fresh learner continues from the file: the values are the downloaded ones.
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  assert.notEqual(await compare.getAttribute('data-max-diff'), '0');
  await page.getByLabel('Continue from a Q table').setInputFiles(path);
  await page.getByRole('status').filter({ hasText: 'Learner 1 continues from the Q table' }).waitFor();
  assert.equal(await compare.getAttribute('data-max-diff'), '0');
  // (The terminals' U is what the learner has seen of them: not in the file.)
  const open = (cells) => Object.fromEntries(Object.entries(cells).filter(([k]) => {
    const [r, c] = k.split(',').map(Number);
    return table.q[r][c] !== null;
  }));
  assert.deepEqual(open(await panelCells(page)), open(learned));
  const continued = await panelCells(page);
  // A broken file and a table of another layout are refused, saying where.
  await page.getByLabel('Load a Q table to compare').setInputFiles({ name: 'broken.json', mimeType: 'application/json',
    buffer: Buffer.from('{"format": "rl-lab-q-table", ') });
  await page.getByRole('alert').filter({ hasText: /^broken\.json is not valid JSON: .*line 1/ }).waitFor();
  await page.getByLabel('Continue from a Q table').setInputFiles({ name: 'small.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify({ ...table, rows: 1, cols: 1, q: [[null]] })) });
  await page.getByRole('alert').filter({ hasText: 'small.json is a 1 × 1 table, but the layout is 3 × 4.' }).waitFor();
  assert.deepEqual(await panelCells(page), continued, 'nothing changed');
  await page.getByRole('button', { name: 'Hide the loaded Q table' }).click();
  assert.equal(await page.locator('.loaded-panel').count(), 0);
  assert.deepEqual(errors, []);
  await context.close();
});
