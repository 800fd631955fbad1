// End-to-end: editing layouts, undo, autosave, share links, import errors, exports.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readFile, stat } from 'node:fs/promises';
import { join } from 'node:path';
import { openApp, allUtilities, OUT, useBrowser } from './lib.mjs';

const env = useBrowser();

const cell = (page, r, c) => page.locator(`[role=gridcell][data-row="${r}"][data-col="${c}"]`);

/** Drags the mouse from cell a to cell b (a paint stroke in edit mode). */
async function drag(page, [r1, c1], [r2, c2]) {
  const a = await cell(page, r1, c1).boundingBox();
  const b = await cell(page, r2, c2).boundingBox();
  await page.mouse.move(a.x + a.width / 2, a.y + a.height / 2);
  await page.mouse.down();
  await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2, { steps: 8 });
  await page.mouse.up();
}

test('paint a wall, the policy changes; undo restores it; reload keeps the edit', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  assert.equal(await cell(page, 2, 0).getAttribute('data-policy'), 'up');
  const before = await allUtilities(page);
  await page.keyboard.press('e');
  await page.getByRole('radio', { name: 'Wall' }).check();
  // A wall across the middle row (over the existing one) blocks the way up from the start.
  await drag(page, [1, 0], [1, 2]);
  assert.match(await cell(page, 1, 0).getAttribute('aria-label'), /wall/);
  assert.match(await cell(page, 1, 2).getAttribute('aria-label'), /wall/);
  assert.equal(await cell(page, 2, 0).getAttribute('data-policy'), 'right');
  // One stroke is one undo step.
  await page.getByRole('button', { name: 'Undo' }).click();
  assert.equal(await cell(page, 2, 0).getAttribute('data-policy'), 'up');
  assert.deepEqual(await allUtilities(page), before);
  await page.keyboard.press('Control+Shift+Z');
  assert.equal(await cell(page, 2, 0).getAttribute('data-policy'), 'right');
  await page.keyboard.press('Control+z');
  assert.equal(await cell(page, 2, 0).getAttribute('data-policy'), 'up');
  await page.keyboard.press('Control+Shift+Z');
  const edited = await allUtilities(page);
  // Reload: the autosaved layout comes back.
  await page.reload();
  await page.getByRole('grid').waitFor();
  assert.deepEqual(await allUtilities(page), edited);
  assert.match(await cell(page, 1, 0).getAttribute('aria-label'), /wall/);
  await page.screenshot({ path: join(OUT, 'editor.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('Copy link opens the same state in a fresh browser context', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-discount');
  await page.getByLabel('Discount γ, exact value').fill('0.77');
  await page.getByLabel('Discount γ, exact value').press('Enter');
  await page.getByRole('button', { name: 'Edit layout (E)' }).click();
  await page.getByRole('radio', { name: 'Reward cell' }).check();
  await page.getByLabel('Reward of the cell').fill('-2.5');
  await page.getByLabel('Reward of the cell').press('Enter');
  await page.getByRole('radio', { name: 'Reward cell' }).check();
  await cell(page, 0, 2).click();
  await page.getByLabel('Algorithm').selectOption('value-iteration');
  await page.getByLabel('Algorithm').selectOption('live');
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await page.getByLabel('Share link').inputValue();
  assert.match(link, /#v2:.*;check=\d+\.[0-9a-f]{8};lang=en$/);
  const want = await allUtilities(page);
  await context.close();
  const fresh = await env.browser.newContext();
  const p2 = await fresh.newPage();
  const errs2 = [];
  p2.on('pageerror', (e) => errs2.push(String(e)));
  p2.on('console', (m) => { if (m.type() === 'error') errs2.push(m.text()); });
  await p2.goto(link);
  await p2.getByRole('grid').waitFor();
  assert.deepEqual(await allUtilities(p2), want);
  assert.equal(await p2.getByLabel('Discount γ, exact value').inputValue(), '0.77');
  assert.match(await cell(p2, 0, 2).getAttribute('aria-label'), /reward -2\.5/);
  // The mode travels too.
  await p2.getByLabel('Algorithm').selectOption('policy-iteration');
  await p2.getByRole('button', { name: 'Copy link' }).click();
  const link2 = await p2.getByLabel('Share link').inputValue();
  assert.match(link2, /;mode=policy-iteration/);
  const p3 = await fresh.newPage();
  await p3.goto(link2);
  await p3.getByRole('grid').waitFor();
  assert.equal(await p3.getByLabel('Algorithm').inputValue(), 'policy-iteration');
  await p3.getByRole('button', { name: 'Run' }).click();
  await p3.getByText(/— converged/).first().waitFor();
  const got = await allUtilities(p3);
  for (const k of Object.keys(want)) assert.ok(Math.abs(got[k] - want[k]) < 1e-5, k);
  assert.deepEqual(errors.concat(errs2), []);
  await fresh.close();
});

test('a text layout with an error shows the line and keeps the grid; a good one applies', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  const before = await allUtilities(page);
  const box = page.getByLabel('Layout text');
  await box.fill('gamma: 0.9\n. . +1\n. x .\n');
  await page.getByRole('button', { name: 'Apply' }).click();
  const alert = page.locator('#layout-text-error');
  assert.match(await alert.innerText(), /^Line 3, column 3: unknown cell `x`/);
  assert.deepEqual(await allUtilities(page), before);
  await box.fill('name: tiny\ngamma: 0.9\n. . +1\n. # .\n');
  await page.getByRole('button', { name: 'Apply' }).click();
  assert.equal(await page.locator('[role=gridcell]').count(), 6);
  assert.equal(await alert.innerText(), '');
  // A JSON file loaded through the file picker.
  const json = JSON.stringify({ name: 'from file', gamma: 0.9, noise: 0, noise_model: 'stay', living_reward: 0, reward_convention: 'transition', grid: [['.', '.', '100'], ['S', '.', '.']] });
  await page.getByLabel('Load a layout file').setInputFiles({ name: 'robot.json', mimeType: 'application/json', buffer: Buffer.from(json) });
  await page.getByText('Loaded robot.json.').waitFor();
  const u = await allUtilities(page);
  assert.deepEqual([u['0,0'], u['0,1'], u['1,0'], u['1,1'], u['1,2']].map((x) => Math.round(x)), [90, 100, 81, 90, 100]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a corrupt saved entry gives a notice, the default layout, and a backup key', async () => {
  const context = await env.browser.newContext();
  await context.addInitScript(() => {
    if (!sessionStorage.getItem('seeded')) {
      localStorage.setItem('rl-lab.state', '{"version": 1, "current": {broken');
      sessionStorage.setItem('seeded', '1');
    }
  });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(env.server.url);
  await page.getByRole('grid').waitFor();
  await page.getByRole('alert').filter({ hasText: 'Could not restore your saved layout' }).waitFor();
  assert.match(await page.getByRole('grid').getAttribute('aria-label'), /AIMA 4x3/);
  const keys = await page.evaluate(() => Object.keys(localStorage));
  const backup = keys.find((k) => k.startsWith('rl-lab.state.unreadable.'));
  assert.ok(backup, `backup key among ${keys}`);
  assert.equal(await page.evaluate((k) => localStorage.getItem(k), backup), '{"version": 1, "current": {broken');
  assert.deepEqual(errors, []);
  await context.close();
});

test('exports: PNG, SVG, CSV and LaTeX download non-empty files; My layouts save, rename, load, delete', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  const download = async (name) => {
    const [d] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name }).click()]);
    const path = join(OUT, d.suggestedFilename());
    await d.saveAs(path);
    return { path, file: d.suggestedFilename(), size: (await stat(path)).size };
  };
  const png = await download('Export PNG');
  assert.match(png.file, /\.png$/);
  const head = (await readFile(png.path)).subarray(0, 8);
  assert.deepEqual([...head], [137, 80, 78, 71, 13, 10, 26, 10], 'PNG signature');
  assert.ok(png.size > 5000, `png ${png.size} bytes`);
  const svg = await download('Export SVG');
  assert.match(await readFile(svg.path, 'utf8'), /^<svg xmlns/);
  const csv = await download('Export CSV');
  // A header and a line per cell of the 4 × 3 grid, each with its label in
  // the page's notation, its U and its greedy action.
  const lines = (await readFile(csv.path, 'utf8')).trim().split('\n');
  assert.equal(lines.length, 1 + 12);
  assert.equal(lines[0], 'cell,row,col,type,utility,policy,q_up,q_right,q_down,q_left');
  assert.match(lines.find((l) => l.startsWith('"(1,1)"')), /^"\(1,1\)",2,0,start,0\.7\d*,up,/);
  const tex = await download('Export LaTeX');
  assert.match(await readFile(tex.path, 'utf8'), /\\begin\{tabular\}/);
  const txt = await download('Download .txt');
  assert.match(await readFile(txt.path, 'utf8'), /living_reward: -0\.04/);
  // My layouts: a name is needed, and a name in use asks before it replaces.
  await page.getByRole('button', { name: 'Save', exact: true }).click();
  assert.match(await page.locator('.notice.error').innerText(), /Give the layout a name/);
  assert.equal(await page.locator('.saved-name').count(), 0);
  await page.getByLabel('Layout name').fill('my maze');
  await page.getByRole('button', { name: 'Save', exact: true }).click();
  await page.getByRole('button', { name: 'Save', exact: true }).click();
  await page.getByRole('alert').filter({ hasText: 'already has a layout named “my maze”' }).waitFor();
  await page.getByRole('button', { name: 'Keep the old one' }).click();
  assert.equal(await page.locator('.saved-name').count(), 1);
  await page.getByRole('button', { name: 'Save', exact: true }).click();
  await page.getByRole('button', { name: 'Replace it' }).click();
  assert.equal(await page.locator('.saved-name').count(), 1);
  assert.equal(await page.getByRole('button', { name: 'Replace it' }).count(), 0);
  await page.getByLabel('New name for my maze').fill('renamed');
  await page.getByRole('button', { name: 'Rename' }).click();
  assert.equal(await page.locator('.saved-name').innerText(), 'renamed');
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-bridge');
  await page.getByRole('button', { name: 'Load', exact: true }).click();
  assert.match(await page.getByRole('grid').getAttribute('aria-label'), /renamed/);
  await page.getByRole('button', { name: 'Delete' }).click();
  assert.equal(await page.locator('.saved-name').count(), 0);
  assert.deepEqual(errors, []);
  await context.close();
});
