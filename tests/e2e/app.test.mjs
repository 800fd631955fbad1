// End-to-end: the release build in Debian's Chromium, driven as a person would.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readdir, readFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import { serve, openApp, utilityAt, allUtilities, dragSlider, bigLayoutFragment, median, DIST, OUT, useBrowser } from './lib.mjs';

const env = useBrowser();


test('AIMA 4x3: U = 0.705 at the start, the textbook policy, γ slider re-solves, no console errors', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByLabel('Layout', { exact: true }).selectOption('aima-4x3');
  const grid = page.getByRole('grid');
  assert.match(await grid.getAttribute('aria-label'), /AIMA 4x3/);
  const start = await utilityAt(page, 2, 0);
  assert.ok(Math.abs(start - 0.705) < 5e-4, `start utility ${start}`);
  // Figure 17.2(a): → → → / ↑ · ↑ / ↑ ← ← ←.
  const want = { '0,0': 'right', '0,1': 'right', '0,2': 'right', '1,0': 'up', '1,2': 'up', '2,0': 'up', '2,1': 'left', '2,2': 'left', '2,3': 'left' };
  for (const [rc, action] of Object.entries(want)) {
    const [r, c] = rc.split(',');
    const got = await page.locator(`[role=gridcell][data-row="${r}"][data-col="${c}"]`).getAttribute('data-policy');
    assert.equal(got, action, `policy at ${rc}`);
  }
  const cell = page.getByRole('gridcell', { name: /^row 3, column 1, start: utility 0\.705, best action up/ });
  await cell.waitFor();
  const before = await allUtilities(page);
  await dragSlider(page, 'Discount γ', 0.8);
  const after = await allUtilities(page);
  assert.notDeepEqual(after, before);
  assert.ok(after['2,0'] < before['2,0'], 'a lower γ lowers the start utility');
  assert.match(await page.getByLabel('Discount γ, exact value').inputValue(), /^0\.8$/);
  await page.screenshot({ path: join(OUT, 'aima-gamma-0.8.png') });
  await dragSlider(page, 'Discount γ', 1);
  assert.ok(Math.abs((await utilityAt(page, 2, 0)) - 0.705) < 5e-4);
  await page.screenshot({ path: join(OUT, 'aima.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('every preset loads from the Layout picker without errors', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  const ids = await page.getByLabel('Layout', { exact: true }).locator('option').evaluateAll((os) => os.map((o) => o.value));
  assert.ok(ids.length >= 12, `${ids.length} presets`);
  for (const id of ids) {
    await page.getByLabel('Layout', { exact: true }).selectOption(id);
    const n = await page.locator('[role=gridcell]').count();
    assert.ok(n > 0, id);
    const values = Object.values(await allUtilities(page));
    assert.ok(values.every(Number.isFinite), id);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a damaged share link shows a message and the default layout', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { hash: '#v1:%zz' });
  await assert.doesNotReject(page.getByRole('alert').filter({ hasText: 'Could not open the link' }).waitFor());
  assert.ok(Math.abs((await utilityAt(page, 2, 0)) - 0.705) < 5e-4);
  assert.deepEqual(errors, []);
  await context.close();
});

test('budgets: bundle size, time to grid, slider-to-redraw', async () => {
  // Bundle: the wasm and JS of dist/, gzipped. What a first visit loads is
  // the page's module (the files index.html names); each other view's
  // module (rl-lab-<view>.js and _bg.wasm) comes when its tab is opened.
  const index = await readFile(join(DIST, 'index.html'), 'utf8');
  const files = (await readdir(DIST)).filter((f) => f.endsWith('.wasm') || f.endsWith('.js'));
  const sizes = new Map();
  for (const f of files) {
    const body = await readFile(join(DIST, f));
    const module = index.includes(f) ? 'page' : f.replace(/(_bg)?\.(wasm|js)$/, '');
    const s = sizes.get(module) ?? { raw: 0, gz: 0 };
    s.raw += body.length;
    s.gz += gzipSync(body, { level: 9 }).length;
    sizes.set(module, s);
  }
  const { raw, gz } = sizes.get('page');
  assert.ok(sizes.size >= 6, `the page and five view modules in dist/: ${[...sizes.keys()]}`);
  // A first visit in Slovenian or German also fetches the page's catalogue
  // files in that language, as one file (src/ui/language.rs).
  const catalogue = {};
  for (const lang of ['sl', 'de']) {
    catalogue[lang] = gzipSync(await readFile(join(DIST, 'i18n', lang, 'page.ftl')), { level: 9 }).length;
  }
  // Time from navigation to the grid being visible (median of 5 fresh contexts).
  const loads = [];
  for (let i = 0; i < 5; i++) {
    const { context, loadMs } = await openApp(env.browser, env.server.url);
    loads.push(loadMs);
    await context.close();
  }
  // Slider input → redrawn grid, on AIMA and on a 30 × 30 grid.
  const sliderMs = {};
  const sliderTaskMs = {};
  for (const [name, hash] of [['AIMA 4x3', ''], ['30x30', bigLayoutFragment(30)]]) {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { hash });
    if (name === '30x30') assert.equal(await page.locator('[role=gridcell]').count(), 900);
    const times = [];
    const tasks = [];
    for (let k = 0; k < 21; k++) {
      const g = (0.5 + 0.02 * k).toFixed(2);
      const before = await page.locator('[role=gridcell][data-row="2"][data-col="0"]').getAttribute('data-utility');
      const t = await dragSlider(page, 'Discount γ', g);
      assert.ok(t.app > 0, 'the grid redrew');
      times.push(t.app);
      tasks.push(t.task);
      const after = await page.locator('[role=gridcell][data-row="2"][data-col="0"]').getAttribute('data-utility');
      assert.notEqual(after, before, `${name}: γ = ${g} changed nothing`);
    }
    sliderMs[name] = median(times);
    sliderTaskMs[name] = median(tasks);
    if (name === '30x30') await page.screenshot({ path: join(OUT, 'grid-30x30.png') });
    assert.deepEqual(errors, []);
    await context.close();
  }
  console.log(`budget: bundle (wasm + js) a first visit loads ${(raw / 1024).toFixed(0)} KiB raw, ${(gz / 1024).toFixed(1)} KiB gzipped (aim ≤ 400 KB)`);
  for (const [lang, size] of Object.entries(catalogue)) {
    console.log(`budget: a first visit in ${lang} also fetches its page.ftl, ${(size / 1024).toFixed(1)} KiB gzipped: ${((gz + size) / 1024).toFixed(1)} KiB in all (aim ≤ 400 KB)`);
  }
  for (const [module, s] of sizes) {
    if (module !== 'page') console.log(`budget: the ${module} module, loaded when its tab is opened: ${(s.gz / 1024).toFixed(1)} KiB gzipped`);
  }
  console.log(`budget: navigation to visible grid, median of 5: ${median(loads)} ms (aim ≤ 1000 ms)`);
  for (const [name, ms] of Object.entries(sliderMs)) {
    console.log(`budget: slider input to the app's redraw done on ${name}, median of 21: ${ms.toFixed(1)} ms (aim ≤ 16 ms); to the next task: ${sliderTaskMs[name].toFixed(1)} ms`);
  }
  // Figures, not timed assertions: the speed goals are read from these lines.
});

test('the built site works from a sub-folder (relative paths)', async () => {
  const { serve: serveDir, ROOT: root } = await import('./lib.mjs');
  const parent = await serveDir(root);
  const { context, page, errors } = await openApp(env.browser, parent.url + 'dist/');
  assert.ok(Math.abs((await utilityAt(page, 2, 0)) - 0.705) < 5e-4);
  assert.deepEqual(errors, []);
  await context.close();
  await parent.close();
});
