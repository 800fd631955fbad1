// End-to-end: big grids — the budgets printed for 30 × 30, 50 × 50 and
// 100 × 100 at γ = 0.99 (slider, Step, an edit stroke), the windowed overlay
// of grids over 32 × 32, and values that do not depend on the path the
// parameters took.
import test from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { openApp, allUtilities, dragSlider, clickAndTime, strokeAndTime, settled, bigLayoutFragment, median, OUT, useBrowser } from './lib.mjs';

const env = useBrowser();

test('budgets: slider, Step and an edit stroke on 30 × 30, 50 × 50 and 100 × 100 at γ = 0.99', async () => {
  const lines = [];
  for (const n of [30, 50, 100]) {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { hash: bigLayoutFragment(n, 0.99) });
    await settled(page);
    // Dragging γ between 0.95 and 0.99, one input event a frame.
    const slider = [];
    const sliderParts = [];
    // 0.98, 0.97, 0.96, 0.95, 0.96, …, 0.99, 0.98, … (the slider's step is 0.01)
    const values = Array.from({ length: 21 }, (_, k) => { const p = (k + 1) % 8; return (0.99 - 0.01 * (p <= 4 ? p : 8 - p)).toFixed(2); });
    for (const v of values) {
      const t = await dragSlider(page, 'Discount γ', v);
      assert.ok(t.app > 0, `γ = ${v} redrew the grid`);
      slider.push(t.app);
      sliderParts.push(t.parts);
    }
    await settled(page);
    // Step: value iteration one sweep a click.
    await page.getByLabel('Algorithm').selectOption('value-iteration');
    const step = [];
    const stepParts = [];
    const button = page.getByRole('button', { name: /^Step/ }).first();
    for (let k = 0; k < 21; k++) {
      const t = await clickAndTime(button);
      step.push(t.app);
      stepParts.push(t.parts);
    }
    await page.getByLabel('Algorithm').selectOption('live');
    await settled(page);
    // An edit stroke: walls painted along a row, one cell a frame.
    await page.getByRole('button', { name: 'Edit layout (E)' }).click();
    await page.getByRole('radio', { name: 'Wall' }).check();
    const row = Math.floor(n / 2);
    const cells = Array.from({ length: 21 }, (_, k) => [row, 2 + k]);
    const { times: stroke, parts: strokeParts } = await strokeAndTime(page, cells);
    const painted = await page.getByRole('textbox', { name: 'Layout text' }).inputValue();
    const line = painted.split('\n').filter((l) => /^[.#S+\-\d ]+$/.test(l) && l.includes(' '))[row];
    assert.equal(line.split(' ').slice(2, 23).join(''), '#'.repeat(21), 'the stroke painted its 21 cells');
    await page.screenshot({ path: join(OUT, `grid-${n}x${n}.png`) });
    for (const [what, ms, parts] of [['slider input', slider, sliderParts], ['Step', step, stepParts], ['edit stroke (per cell)', stroke, strokeParts]]) {
      lines.push(`budget: ${what} to the app's redraw done on ${n}x${n} at γ = 0.99, median of ${ms.length}: ${median(ms).toFixed(1)} ms (aim ≤ ${n === 30 ? 8 : 16} ms${n === 50 ? ', printed' : ''})`);
      // Where it went: the parts of the same redraws, each its own median.
      const part = (k) => {
        const ms = parts.map((p) => p[k]).filter(Number.isFinite);
        return ms.length === 0 ? '—' : median(ms).toFixed(1);
      };
      assert.ok(parts.every((p) => p.canvas >= 0 && p.overlay >= 0), `${what}: every redraw says how long its parts took`);
      const solve = part('solve');
      const solved = solve === '—' ? 'no live solve' : `the live solve before it ${solve} ms`;
      lines.push(`budget:   of which (medians) ${solved}, canvas ${part('canvas')} ms, overlay ${part('overlay')} ms; the rest is yew's render and the event`);
    }
    assert.deepEqual(errors, []);
    await context.close();
  }
  for (const l of lines) console.log(l);
});

test('a grid over 32 × 32 exposes the window around the selection, moves it with the keys, and offers the table', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { hash: bigLayoutFragment(40, 0.9) });
  const grid = page.getByRole('grid');
  assert.equal(await grid.getAttribute('data-windowed'), 'true');
  assert.equal(await grid.getAttribute('aria-rowcount'), '40');
  // Around the start (bottom left) until a cell is selected.
  assert.equal(await page.locator('[role=gridcell]').count(), 9);
  assert.ok(await page.locator('[role=gridcell][data-row="39"][data-col="0"]').count() === 1);
  // A click anywhere on the drawing selects that cell.
  const box = await grid.boundingBox();
  await page.mouse.click(box.x + box.width * (10.5 / 40), box.y + box.height * (5.5 / 40));
  const sel = page.locator('[role=gridcell][aria-selected="true"]');
  assert.equal(await sel.getAttribute('data-row'), '5');
  assert.equal(await sel.getAttribute('data-col'), '10');
  assert.match(await sel.getAttribute('aria-label'), /row 6, column 11/);
  await page.keyboard.press('ArrowRight');
  assert.equal(await page.locator('[role=gridcell][aria-selected="true"]').getAttribute('data-col'), '11');
  assert.ok(await page.locator('[role=gridcell][data-row="6"][data-col="12"]').count() === 1, 'the window moved along');
  // The whole grid as a table, on demand.
  await page.getByText('All values as a table').click();
  const table = page.getByRole('table');
  await table.locator('tbody tr').first().waitFor();
  assert.equal(await table.locator('tbody tr').count(), 40);
  await settled(page);
  const u = Number(await page.locator('[role=gridcell][data-row="5"][data-col="11"]').getAttribute('data-utility'));
  const shown = await table.locator('tbody tr').nth(5).locator('td').nth(11).innerText();
  assert.equal(shown.replace('−', '-'), u.toFixed(2));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the values shown do not depend on the path γ took: the same as a fresh load of the link', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { hash: bigLayoutFragment(30, 0.9) });
  for (const g of ['0.93', '0.97', '0.95', '0.99']) await dragSlider(page, 'Discount γ', g);
  await page.getByLabel('Discount γ, exact value').fill('0.985');
  await page.getByLabel('Discount γ, exact value').press('Enter');
  await settled(page);
  const walked = await page.$$eval('[role=gridcell][data-utility]', (cells) => cells.map((c) => c.dataset.utility));
  const fresh = await openApp(env.browser, env.server.url, { hash: bigLayoutFragment(30, 0.985) });
  await settled(fresh.page);
  const loaded = await fresh.page.$$eval('[role=gridcell][data-utility]', (cells) => cells.map((c) => c.dataset.utility));
  assert.equal(walked.length, loaded.length);
  assert.deepEqual(walked, loaded, 'every digit the same');
  assert.deepEqual(errors.concat(fresh.errors), []);
  await fresh.context.close();
  await context.close();
});
