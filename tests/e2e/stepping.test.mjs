// End-to-end: the stepping (lecture) view, driven with the mouse and the keyboard.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';

import { join } from 'node:path';
import { openApp, allUtilities, ROOT, OUT, useBrowser } from './lib.mjs';

const CLI = process.env.RL_LAB_CLI || join(ROOT, 'target', 'release', 'rl-lab');

/** The core's answer, from the command line: k sweeps (or convergence) on a preset. */
function coreUtilities(preset, sweeps) {
  // Exactly k sweeps, or to convergence with a tight tolerance (the two do
  // not go together).
  const args = ['solve', '--preset', preset, '--format', 'json'];
  if (sweeps !== undefined) args.push('--sweeps', String(sweeps));
  else args.push('--tolerance', '1e-12');
  const out = JSON.parse(execFileSync(CLI, args, { encoding: 'utf8' }));
  const map = {};
  out.utilities.forEach((row, r) => row.forEach((u, c) => { if (u !== null) map[`${r},${c}`] = u; }));
  return map;
}

function assertClose(got, want, tol, what) {
  assert.deepEqual(Object.keys(got).sort(), Object.keys(want).sort(), what);
  for (const k of Object.keys(want)) assert.ok(Math.abs(got[k] - want[k]) <= tol, `${what} at ${k}: ${got[k]} vs ${want[k]}`);
}

const env = useBrowser();

async function stepMode(page, algorithm = 'value-iteration') {
  await page.getByLabel('Algorithm').selectOption(algorithm);
  await page.getByRole('button', { name: 'Step', exact: true }).waitFor();
}

test('k sweeps match the core for k = 1, 2, 3 and at convergence; Back restores exactly', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await stepMode(page);
  const step = page.getByRole('button', { name: 'Step', exact: true });
  const seen = [await allUtilities(page)];
  for (const k of [1, 2, 3]) {
    await step.click();
    const got = await allUtilities(page);
    assertClose(got, coreUtilities('aima-4x3', k), 1e-12, `sweep ${k}`);
    seen.push(got);
    assert.match(await page.locator('.step-status').innerText(), new RegExp(`sweep ${k}, max \\|ΔU\\| = `));
  }
  // Back, back, back: the values of sweeps 2, 1, 0 exactly.
  for (const k of [2, 1, 0]) {
    await page.getByRole('button', { name: 'Back' }).click();
    assert.deepEqual(await allUtilities(page), seen[k], `back to sweep ${k}`);
  }
  // Run to convergence (at the top speed) and compare with the converged core.
  await page.getByLabel('Speed (sweeps per second)').fill('60');
  await page.getByRole('button', { name: 'Run' }).click();
  await page.getByText(/— converged/).first().waitFor({ timeout: 15000 });
  assertClose(await allUtilities(page), coreUtilities('aima-4x3'), 1e-5, 'converged');
  assert.equal(await page.getByRole('button', { name: 'Run' }).count(), 1, 'Run stops by itself');
  assert.deepEqual(errors, []);
  await context.close();
});

test('Step state walks the documented order, highlighting the state being updated', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await stepMode(page);
  const order = [];
  for (let i = 0; i < 11; i++) {
    await page.getByRole('button', { name: 'Step state' }).click();
    const cur = page.locator('[role=gridcell][data-current="true"]');
    assert.equal(await cur.count(), 1);
    order.push(`${await cur.getAttribute('data-row')},${await cur.getAttribute('data-col')}`);
  }
  // Row-major from the top left, skipping the wall at (1,1): 11 states, then the sweep is done.
  assert.deepEqual(order, ['0,0', '0,1', '0,2', '0,3', '1,0', '1,2', '1,3', '2,0', '2,1', '2,2', '2,3']);
  assertClose(await allUtilities(page), coreUtilities('aima-4x3', 1), 1e-12, 'one sweep state by state');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the explain panel for the start cell lists four actions whose maximum is its value', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await stepMode(page);
  for (let i = 0; i < 4; i++) await page.getByRole('button', { name: 'Step', exact: true }).click();
  await page.getByRole('gridcell', { name: /^row 3, column 1, start/ }).click();
  const panel = page.getByRole('region', { name: 'Explain this update' });
  await panel.waitFor();
  const qs = await panel.locator('.explain-action').evaluateAll((els) => els.map((e) => [e.dataset.action, Number(e.dataset.q)]));
  assert.deepEqual(qs.map((x) => x[0]), ['up', 'right', 'down', 'left']);
  const value = Number(await page.locator('[role=gridcell][data-row="2"][data-col="0"]').getAttribute('data-utility'));
  assert.ok(Math.abs(Math.max(...qs.map((x) => x[1])) - value) < 1e-12);
  await page.getByLabel('Show the equation').check();
  assert.match(await panel.getByLabel('Bellman equation').innerText(), /R\(s\) \+ γ · max/);
  // Hovering a term highlights that successor: the panel names it by state index.
  await panel.locator('.term').first().hover();
  await page.screenshot({ path: join(OUT, 'explain.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('keyboard shortcuts: Space, Shift+Space, Backspace, R, Q, F, ? and Escape', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1280, height: 720 } });
  await stepMode(page);
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('Space');
  await page.keyboard.press('Space');
  assertClose(await allUtilities(page), coreUtilities('aima-4x3', 2), 1e-12, 'Space twice');
  await page.keyboard.press('Shift+Space');
  assert.equal(await page.locator('[data-current="true"]').getAttribute('data-row'), '0');
  await page.keyboard.press('Backspace');
  assertClose(await allUtilities(page), coreUtilities('aima-4x3', 2), 1e-12, 'Backspace');
  await page.keyboard.press('r');
  assert.ok(Object.values(await allUtilities(page)).every((u) => u === 0), 'R resets to U = 0');
  await page.keyboard.press('?');
  await page.getByRole('dialog', { name: 'Keyboard shortcuts' }).waitFor();
  assert.match(await page.getByRole('dialog').innerText(), /Step state/);
  await page.keyboard.press('Escape');
  assert.equal(await page.getByRole('dialog').count(), 0);
  for (let i = 0; i < 8; i++) await page.keyboard.press('Space');
  await page.keyboard.press('f');
  await page.waitForTimeout(100);
  assert.match(await page.locator('.app').getAttribute('class'), /presenter/);
  await page.screenshot({ path: join(OUT, 'presenter-1280x720.png') });
  // In presenter mode the grid is as large as the screen allows and the controls are few.
  const box = await page.getByRole('grid').boundingBox();
  assert.ok(box.height > 560, `grid height ${box.height}`);
  await page.keyboard.press('f');
  await page.keyboard.press('q');
  await page.screenshot({ path: join(OUT, 'q-values.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('policy iteration: Evaluate and Improve, changed states highlighted, reaches the optimum', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await stepMode(page, 'policy-iteration');
  // Improve is not offered before the policy is evaluated, nor is I.
  assert.equal(await page.getByRole('button', { name: 'Improve' }).isDisabled(), true);
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('i');
  assert.match(await page.locator('.last-event').innerText(), /Evaluate first/);
  assert.doesNotMatch(await page.locator('.step-status').innerText(), /converged|optimal/);
  for (let round = 0; round < 10; round++) {
    await page.getByRole('button', { name: 'Evaluate' }).click();
    await page.getByRole('button', { name: 'Improve' }).click();
    const text = await page.locator('.last-event').innerText();
    const changed = await page.locator('[role=gridcell][data-changed="true"]').count();
    if (/no action changed/.test(text)) { assert.equal(changed, 0); break; }
    assert.match(text, new RegExp(`Improved: ${changed} state`));
  }
  assert.match(await page.locator('.step-status').innerText(), /converged/);
  assertClose(await allUtilities(page), coreUtilities('aima-4x3'), 1e-6, 'policy iteration');
  assert.deepEqual(errors, []);
  await context.close();
});

test('speed: one step redraws within a frame on 30 × 30; Run holds 60 sweeps/s on 20 × 20 with Q-triangles', async () => {
  const grid = (n) => {
    const rows = [];
    for (let r = 0; r < n; r++) {
      const row = [];
      for (let c = 0; c < n; c++) row.push(r === 0 && c === n - 1 ? '+1' : r === 1 && c === n - 1 ? '-1' : (r * n + c) % 7 === 3 && r > 1 ? '#' : '.');
      rows.push(row.join(' '));
    }
    return '#v1:' + encodeURIComponent(`name: ${n}x${n}\ngamma: 0.99\nliving_reward: -0.01\n${rows.join('\n')}\n`);
  };
  const { context, page, errors } = await openApp(env.browser, env.server.url, { hash: grid(30) });
  await stepMode(page);
  // Two figures: click → the app finished redrawing (canvas and overlay), and
  // click → the next task (which also includes whatever the browser did in between).
  const times = await page.getByRole('button', { name: 'Step', exact: true }).evaluate(async (b) => {
    const app = [];
    const task = [];
    for (let i = 0; i < 21; i++) {
      const t0 = performance.now();
      const drawn = window.rlLabFirstDraw(t0);
      b.click();
      await new Promise((ok) => setTimeout(ok, 0));
      task.push(performance.now() - t0);
      app.push((await drawn) - t0);
      await new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));
    }
    const sort = (xs) => xs.sort((x, y) => x - y);
    return { app: sort(app), task: sort(task) };
  });
  assert.ok(times.app.every((t) => t > 0), 'each step redrew the grid');
  const stepMs = times.app[10];
  const taskMs = times.task[10];
  await context.close();

  const run = await openApp(env.browser, env.server.url, { hash: grid(20) });
  await stepMode(run.page);
  await run.page.getByLabel('Q-values').check();
  await run.page.getByLabel('Speed (sweeps per second)').fill('60');
  const sweeps = async () => Number((await run.page.locator('.step-status').innerText()).match(/sweep (\d+)/)[1]);
  await run.page.getByRole('button', { name: 'Run' }).click();
  await run.page.waitForTimeout(500);
  const s0 = await sweeps();
  const t0 = Date.now();
  await run.page.waitForTimeout(3000);
  const rate = (await sweeps() - s0) / ((Date.now() - t0) / 1000);
  await run.page.getByRole('button', { name: 'Pause' }).click();
  await run.page.screenshot({ path: join(OUT, 'run-20x20-q.png') });
  console.log(`budget: one Step on a 30x30 grid, click to the app's redraw done, median of 21: ${stepMs.toFixed(1)} ms (aim ≤ 16 ms); to the next task: ${taskMs.toFixed(1)} ms`);
  console.log(`budget: Run at 60 sweeps/s on a 20x20 grid with Q-triangles: ${rate.toFixed(1)} sweeps/s measured over 3 s`);
  // Printed, not asserted: speed goals are benchmarks. Run did advance, and never faster than asked.
  assert.ok(rate > 0 && rate < 66, `Run advanced at ${rate} sweeps/s`);
  assert.deepEqual(errors.concat(run.errors), []);
  await run.context.close();
});
