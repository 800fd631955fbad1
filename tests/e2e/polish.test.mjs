// End-to-end: the lecture-hall defects a lecturer, a student and a phone user
// ran into (issue 17), each as a person would meet it.
import test from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { openApp, allUtilities, bigLayoutFragment, OUT, useBrowser, viewReady } from './lib.mjs';

const env = useBrowser();
const cell = (page, r, c) => page.locator(`[role=gridcell][data-row="${r}"][data-col="${c}"]`);
const sweeps = async (page) => Number((await page.locator('.step-status').innerText()).match(/sweep (\d+)/)?.[1]);
// Focus leaves the control (as a click on the page's background does).
const blur = (page) => page.evaluate(() => document.activeElement?.blur());
const presenter = async (page) => /presenter/.test(await page.locator('.app').getAttribute('class'));

test('presenter mode shows the grid and its own way out on a phone, a tablet and a small window', async () => {
  for (const viewport of [{ width: 390, height: 844 }, { width: 768, height: 1024 }, { width: 800, height: 700 }]) {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport });
    const toggle = page.getByRole('button', { name: 'Presenter mode (F)' });
    await toggle.click();
    assert.ok(await presenter(page), `${viewport.width}: presenter mode on`);
    assert.equal(await toggle.getAttribute('aria-pressed'), 'true');
    const box = await page.getByRole('grid').boundingBox();
    assert.ok(box.width >= Math.min(viewport.width - 40, 540), `${viewport.width}: grid ${box.width} px wide`);
    assert.ok(box.y + box.height <= viewport.height, `${viewport.width}: the grid fits the first screen`);
    assert.ok(await toggle.isVisible(), `${viewport.width}: the way out stays visible`);
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(width <= viewport.width, `${viewport.width}: page ${width} px wide`);
    await page.screenshot({ path: join(OUT, `presenter-${viewport.width}x${viewport.height}.png`) });
    await toggle.click();
    assert.ok(!(await presenter(page)), `${viewport.width}: left by the button`);
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('presenter mode and F on every tab; a reload comes back to the tab and the algorithm', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1024, height: 768 } });
  await page.getByLabel('Algorithm').selectOption('policy-iteration');
  for (const name of [/^Learn/, /^Cart-pole/, /^Deep RL/]) {
    await page.getByRole('tab', { name }).click();
    await page.locator('body').press('f');
    assert.ok(await presenter(page), `F on ${name}`);
    await page.screenshot({ path: join(OUT, `presenter-${String(name).replace(/\W/g, '')}-1024x768.png`) });
    await page.locator('body').press('f');
    assert.ok(!(await presenter(page)), `F again on ${name}`);
  }
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await page.reload();
  await page.getByRole('tab', { name: /^Learn/, selected: true }).waitFor();
  await page.getByRole('tab', { name: /^Plan/ }).click();
  assert.equal(await page.getByLabel('Algorithm').inputValue(), 'policy-iteration');
  await page.reload();
  await page.getByRole('tab', { name: /^Plan/, selected: true }).waitFor();
  assert.equal(await page.getByLabel('Algorithm').inputValue(), 'policy-iteration');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a shortcut does not fire when the focused control uses its key', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByLabel('Algorithm').selectOption('value-iteration');
  const step = page.getByRole('button', { name: 'Step', exact: true });
  for (let i = 0; i < 4; i++) await step.click();
  assert.equal(await sweeps(page), 4);
  // Space on a focused button presses that button, and only it.
  await page.getByRole('button', { name: 'Back' }).focus();
  await page.keyboard.press('Space');
  assert.equal(await sweeps(page), 3, 'Space on Back goes back');
  await page.getByRole('button', { name: 'Reset' }).focus();
  await page.keyboard.press('Space');
  assert.equal(await sweeps(page), 0, 'Space on Reset resets');
  await step.click();
  // Space on a checkbox ticks it.
  const q = page.getByLabel('Q-values');
  const before = await q.isChecked();
  await q.focus();
  await page.keyboard.press('Space');
  assert.equal(await q.isChecked(), !before);
  assert.equal(await sweeps(page), 1, 'Space on the checkbox does not step');
  // Enter on the help button opens the help.
  await page.getByRole('button', { name: 'Keyboard shortcuts (?)' }).focus();
  await page.keyboard.press('Enter');
  await page.getByRole('dialog', { name: 'Keyboard shortcuts' }).waitFor();
  await page.keyboard.press('Escape');
  // A letter typed on a list picks from it; it does not reset (no algorithm starts with R).
  await step.click();
  await page.getByLabel('Algorithm').focus();
  await page.keyboard.press('r');
  assert.equal(await page.getByLabel('Algorithm').inputValue(), 'value-iteration');
  assert.equal(await sweeps(page), 2, 'r on the algorithm list does not reset');
  // On the layout list, R picks the robot layout (a new layout starts at sweep 0).
  await page.getByLabel('Layout', { exact: true }).focus();
  await page.keyboard.press('r');
  assert.match(await page.getByLabel('Layout', { exact: true }).inputValue(), /^r/);
  // On the page itself the shortcuts work.
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('r');
  assert.equal(await sweeps(page), 0, 'R on the page resets');
  assert.deepEqual(errors, []);
  await context.close();
});

test('policy iteration: the overlay lists V and I, and V and I evaluate and improve', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByLabel('Algorithm').selectOption('policy-iteration');
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('?');
  const help = await page.getByRole('dialog', { name: 'Keyboard shortcuts' }).innerText();
  assert.match(help, /V\s+Policy iteration: Evaluate/);
  assert.match(help, /I\s+Policy iteration: Improve/);
  assert.doesNotMatch(help, /E \/ I/);
  await page.keyboard.press('Escape');
  await page.keyboard.press('v');
  assert.match(await page.locator('.last-event').innerText(), /Evaluat/);
  await page.keyboard.press('i');
  assert.match(await page.locator('.last-event').innerText(), /Improved|no action changed/);
  assert.equal(await page.locator('.mode-line', { hasText: 'Editing' }).count(), 0, 'E is not what V does');
  // Phases are counted as phases, and once optimal none is offered (#17 item 16).
  assert.match(await page.locator('.step-status').innerText(), /— 1 evaluation, 1 improvement/);
  // Space takes the next phase; Evaluate and Improve are offered in turn.
  for (let k = 0; k < 40 && !/converged/.test(await page.locator('.step-status').innerText()); k++) {
    const evaluated = /next: improve/.test(await page.locator('.step-status').innerText());
    assert.equal(await page.getByRole('button', { name: 'Evaluate' }).isDisabled(), evaluated);
    assert.equal(await page.getByRole('button', { name: 'Improve' }).isDisabled(), !evaluated);
    await page.keyboard.press('Space');
  }
  const status = await page.locator('.step-status').innerText();
  assert.match(status, /— (\d+) evaluations, \1 improvements.*converged/);
  assert.doesNotMatch(status, /next:/);
  for (const name of ['Evaluate', 'Improve', 'Step']) {
    assert.ok(await page.getByRole('button', { name, exact: true }).isDisabled(), `${name} is disabled once optimal`);
  }
  await page.keyboard.press('Space');
  assert.match(await page.locator('.last-event').innerText(), /^Policy iteration is done/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a typed reward is the reward painted, without Enter; Ctrl+Z works after picking a tool', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('button', { name: 'Edit layout (E)' }).click();
  await page.getByRole('radio', { name: 'Terminal', exact: true }).check();
  await page.getByLabel('Terminal reward').fill('7');
  await cell(page, 2, 2).click();
  assert.match(await cell(page, 2, 2).getAttribute('aria-label'), /\+7|reward 7/);
  assert.equal(await page.getByLabel('Terminal reward').inputValue(), '7');
  await page.getByRole('radio', { name: 'Reward cell' }).check();
  await page.getByLabel('Reward of the cell').fill('-2');
  await cell(page, 2, 1).click();
  assert.match(await cell(page, 2, 1).getAttribute('aria-label'), /-2|−2/);
  assert.equal(await page.getByLabel('Reward of the cell').inputValue(), '-2');
  // Pick a tool (the focus stays on its radio button), then undo and redo.
  await page.getByRole('radio', { name: 'Wall' }).check();
  await page.keyboard.press('Control+z');
  assert.doesNotMatch(await cell(page, 2, 1).getAttribute('aria-label'), /-2|−2/, 'Ctrl+Z undid the reward cell');
  await page.keyboard.press('Control+Shift+Z');
  assert.match(await cell(page, 2, 1).getAttribute('aria-label'), /-2|−2/, 'Ctrl+Shift+Z redid it');
  assert.deepEqual(errors, []);
  await context.close();
});

test('resize messages name the editor\'s limit and the field; the header says the layout was edited; the grid comes back into view', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1024, height: 768 } });
  await page.getByRole('button', { name: 'Edit layout (E)' }).click();
  const rows = page.getByLabel('Rows', { exact: true });
  const resize = page.getByRole('button', { name: 'Resize' });
  await rows.fill('101');
  await resize.click();
  const notice = page.locator('.notice.error');
  assert.match(await notice.innerText(), /^Rows: 101 is out of range: it must lie in \[1, 100\]; it stays 3\.$/);
  await rows.fill('-3');
  await resize.click();
  assert.match(await notice.innerText(), /^Rows: [−-]3 is out of range: it must lie in \[1, 100\]; it stays 3\.$/);
  await rows.fill('5');
  await resize.click();
  assert.equal(await page.locator('[role=gridcell][data-row="4"]').count(), 4);
  assert.equal(await page.locator('.subtitle').innerText(), 'AIMA 4x3 (edited)');
  const box = await page.getByRole('grid').boundingBox();
  assert.ok(box.y < 768 && box.y + 40 > 0, `the grid is in view after Resize (top at ${box.y})`);
  await page.getByRole('tab', { name: /^Cart-pole/ }).click();
  assert.match(await page.locator('.subtitle').innerText(), /^CartPole-v1/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('Learn says when the noise made the agent slip', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('tab', { name: /^Learn/ }).click();
  const step = page.getByRole('button', { name: 'Step', exact: true });
  await step.waitFor();
  // The AIMA grid's noise is 0.2: within 100 steps from seed 0 the agent slips.
  let text = '';
  for (let k = 0; k < 100 && !/slipped/.test(text); k++) {
    await step.click();
    text = await page.locator('.learn-explain .transition').innerText();
  }
  assert.match(text, /a = (up|right|down|left) .*— tried \1, slipped (up|right|down|left|into a wall and stayed)/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a Content-Security-Policy without unsafe-inline scripts: no violation on any tab, and a hostile link stays inert', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('dialog', (d) => { errors.push(`dialog: ${d.message()}`); d.dismiss(); });
  // A link whose layout name carries markup and script.
  const hostile = encodeURIComponent('name: <img src=x onerror=alert(1)><script>alert(2)</script>\ngamma: 0.9\n. . +1\nS . -1\n');
  await page.goto(env.server.url + '#v1:' + hostile);
  await page.getByRole('grid').waitFor();
  const policy = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  assert.match(policy, /script-src 'self' 'wasm-unsafe-eval' 'sha256-[A-Za-z0-9+/=]+'/);
  assert.doesNotMatch(policy.match(/script-src[^;]*/)[0], /unsafe-inline/);
  assert.match(await page.locator('.subtitle').innerText(), /<img src=x onerror=alert\(1\)>/, 'the name is shown as text');
  assert.equal(await page.locator('img[src=x]').count(), 0);
  for (const tab of await page.getByRole('tab').all()) {
    await tab.click();
    await page.waitForTimeout(300);
  }
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.waitForTimeout(500);
  assert.deepEqual(await page.evaluate(() => window.__csp), []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a Learn setting changed after training waits for a reset, and the page says so', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.locator('progress[data-finished="true"]').waitFor({ timeout: 20000 });
  const learner = page.locator('.learner-1');
  const episodes = await learner.getAttribute('data-episodes');
  assert.ok(Number(episodes) >= 100, episodes);
  // Idle, after 200 episodes: ε at the end and α change (#17 item 10).
  for (const [label, v] of [['ε at the end, exact value', '0.2'], ['Learning rate α, exact value', '0.3']]) {
    await page.getByLabel(label).fill(v);
    await page.getByLabel(label).press('Enter');
    assert.equal(await learner.getAttribute('data-episodes'), episodes, `${label}: training kept`);
  }
  const notice = page.locator('.settings-pending');
  assert.match(await notice.innerText(), /The new settings start with the next reset; until then the learners go on as they were \(α = 0\.1/);
  // Training goes on with the old settings; the button applies the new ones.
  await page.getByRole('button', { name: 'Step', exact: true }).click();
  assert.match(await learner.getAttribute('data-steps'), /^\d+$/);
  await page.getByRole('button', { name: 'Reset with the new settings' }).click();
  assert.equal(await learner.getAttribute('data-episodes'), '0');
  assert.equal(await notice.count(), 0);
  assert.match(await learner.locator('.panel-settings').innerText(), /α = 0\.3/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('presenter mode keeps the grid, the explanation and the Step button on the first screen, for wide grids too', async () => {
  for (const [width, height, preset] of [[1920, 1080, 'aima-4x3'], [1024, 768, 'cliff-walking'], [1920, 1080, 'cliff-walking']]) {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width, height } });
    await page.getByLabel('Layout', { exact: true }).selectOption(preset);
    await page.getByLabel('Algorithm').selectOption('value-iteration');
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await page.locator('[role=gridcell][data-row="2"][data-col="1"]').click();
    await page.getByRole('button', { name: 'Presenter mode (F)' }).click();
    const what = `${preset} at ${width} × ${height}`;
    const grid = await page.getByRole('grid').boundingBox();
    const explain = await page.locator('.explain').boundingBox();
    const step = await page.getByRole('button', { name: 'Step', exact: true }).boundingBox();
    const cols = preset === 'aima-4x3' ? 4 : 12;
    assert.ok(grid.width / cols >= 80, `${what}: cells ${grid.width / cols} px wide`);
    assert.ok(grid.y + grid.height <= height, `${what}: the grid on the first screen`);
    assert.ok(explain.y < height - 150, `${what}: the explanation starts on the first screen (at ${explain.y})`);
    assert.ok(step.y + step.height <= height, `${what}: Step on the first screen (at ${step.y})`);
    const font = await page.locator('.explain').evaluate((el) => parseFloat(getComputedStyle(el).fontSize));
    assert.ok(font >= 20, `${what}: the explanation in ${font} px type`);
    await page.screenshot({ path: join(OUT, `presenter-${preset}-${width}x${height}.png`) });
    assert.deepEqual(errors, []);
    await context.close();
  }
});

test('in edit mode the tools sit next to the grid, on the first screen at 1280 × 900', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1280, height: 900 } });
  await page.keyboard.press('e');
  const wall = await page.getByRole('radio', { name: 'Wall' }).boundingBox();
  const grid = await page.getByRole('grid').boundingBox();
  assert.ok(wall.y + wall.height <= 900, `the Wall tool at ${wall.y}`);
  assert.ok(wall.x > grid.x + grid.width, 'beside the grid');
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a phone the grid and its main buttons share the first screen, targets are 24 px, and Learn has arrows on the screen', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 390, height: 844 } });
  const fits = async (what) => {
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(width <= 390, `${what}: page ${width} px wide`);
    const grid = await page.getByRole('grid').first().boundingBox();
    const step = await page.getByRole('button', { name: 'Step', exact: true }).boundingBox();
    assert.ok(grid.y + grid.height <= 844 && step.y + step.height <= 844, `${what}: grid to ${grid.y + grid.height}, Step at ${step.y}`);
    const small = await page.evaluate(() => [...document.querySelectorAll('input[type=checkbox], input[type=radio]')]
      .filter((e) => e.offsetParent).map((e) => e.getBoundingClientRect()).filter((b) => b.width < 24 || b.height < 24).length);
    assert.equal(small, 0, `${what}: every checkbox and radio button at least 24 × 24 px`);
  };
  await page.getByLabel('Algorithm').selectOption('value-iteration');
  await fits('Plan');
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await page.getByRole('button', { name: 'Step', exact: true }).waitFor();
  await fits('Learn');
  await page.getByRole('group', { name: 'Drive learner 1' }).getByRole('button', { name: 'Drive up' }).click();
  assert.equal(await page.locator('.learner-1').getAttribute('data-steps'), '1');
  await page.screenshot({ path: join(OUT, 'phone-learn-390x844.png') });
  await page.getByRole('tab', { name: /^Cart-pole/ }).click();
  await page.waitForTimeout(300);
  await page.screenshot({ path: join(OUT, 'phone-cartpole-390x844.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('a finger paints walls across the grid in edit mode, and the page does not scroll', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 390, height: 844 } });
  await page.keyboard.press('e');
  await page.getByRole('radio', { name: 'Wall' }).check();
  await page.evaluate(() => window.scrollTo(0, 0));
  const cdp = await context.newCDPSession(page);
  const centre = async (r, c) => {
    const b = await cell(page, r, c).boundingBox();
    return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
  };
  const [a, b] = [await centre(0, 0), await centre(0, 2)];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [a] });
  for (let k = 1; k <= 10; k++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: a.x + (b.x - a.x) * k / 10, y: a.y }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  for (const c of [0, 1, 2]) assert.match(await cell(page, 0, c).getAttribute('aria-label'), /wall/, `cell (0, ${c})`);
  assert.equal(await page.evaluate(() => window.scrollY), 0);
  // One stroke is one undo step.
  await page.getByRole('button', { name: 'Undo' }).click();
  assert.doesNotMatch(await cell(page, 0, 1).getAttribute('aria-label'), /wall/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a colour-blind-safe palette: blue–orange values and a viridis heat map, kept on reload, with a clean axe run', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1280, height: 800 } });
  const pixel = (sel, fx, fy) => page.locator(sel).first().evaluate((c, [fx, fy]) => {
    const ctx = c.getContext('2d');
    const d = ctx.getImageData(Math.floor(c.width * fx), Math.floor(c.height * fy), 1, 1).data;
    return [d[0], d[1], d[2]];
  }, [fx, fy]);
  // The +1 terminal of AIMA 4x3 (top right): green, then blue.
  const before = await pixel('.grid-canvas', 0.9, 0.1);
  assert.ok(before[1] > before[2], `green at first: ${before}`);
  await page.getByLabel('Colours').selectOption('blue-orange');
  await page.waitForTimeout(200);
  const after = await pixel('.grid-canvas', 0.9, 0.1);
  assert.ok(after[2] > after[1] && after[2] > after[0], `blue after: ${after}`);
  // The −1 terminal: orange (red above blue, green between).
  const negative = await pixel('.grid-canvas', 0.9, 0.45);
  assert.ok(negative[0] > negative[2], `orange: ${negative}`);
  await page.screenshot({ path: join(OUT, 'palette-blue-orange-1280x800.png') });
  await page.reload();
  await page.getByRole('grid').waitFor();
  assert.equal(await page.getByLabel('Colours').inputValue(), 'blue-orange');
  assert.equal(await page.locator('main').getAttribute('data-palette'), 'blue-orange');
  // Learn's visit counts in viridis.
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await page.getByLabel('Visit counts N(s,a) (heat map)').check();
  for (let i = 0; i < 5; i++) await page.getByRole('button', { name: 'Step', exact: true }).click();
  const bar = await page.locator('.heat-legend .legend-bar').getAttribute('style');
  assert.match(bar, /rgb\(\d+, \d+, \d+\).*rgb\(68, 1, 84\)/, `the legend ends in viridis' dark purple: ${bar}`);
  await page.screenshot({ path: join(OUT, 'palette-blue-orange-learn.png') });
  const { default: AxeBuilder } = await import('@axe-core/playwright');
  const axe = await new AxeBuilder({ page }).analyze();
  assert.deepEqual(axe.violations.map((v) => v.id), []);
  assert.deepEqual(errors, []);
  await context.close();
});

test('Learn and Cart-pole have the shortcuts of Plan: ? lists them, Space, Enter, R, E, N and F do what the list says', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1280, height: 800 } });
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await viewReady(page);
  const learner = page.locator('.learner-1');
  const steps = async () => Number(await learner.getAttribute('data-steps'));
  const episodes = async () => Number(await learner.getAttribute('data-episodes'));
  assert.equal(await steps(), 0);
  // Space on the focused tab is the tab's: the shortcut works once focus leaves it.
  await blur(page);
  await page.keyboard.press('Space');
  assert.equal(await steps(), 1, 'Space steps learner 1');
  // Space on a focused button presses that button only.
  await page.getByRole('button', { name: 'Step', exact: true }).focus();
  await page.keyboard.press('Space');
  assert.equal(await steps(), 2, 'Space on Step: one step, not two');
  await blur(page);
  await page.getByLabel('Episodes per Run').fill('30');
  await page.getByLabel('Episodes per Run').press('Tab');
  await blur(page);
  await page.keyboard.press('Enter');
  await page.locator('#train-progress[data-finished="true"]').waitFor({ timeout: 30000 });
  assert.ok(await episodes() >= 30, `Enter ran 30 episodes (${await episodes()})`);
  await page.keyboard.press('r');
  assert.equal(await steps(), 0, 'R resets');
  const q = page.getByLabel('Show Q-values (triangles)');
  const shown = await q.isChecked();
  await page.keyboard.press('q');
  assert.equal(await q.isChecked(), !shown, 'Q toggles the Q-values');
  // The list comes from the same table: every row's key is a key that works.
  await page.keyboard.press('?');
  const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await help.waitFor();
  const keys = await help.locator('kbd').allInnerTexts();
  for (const k of ['Space', 'E', 'Enter', 'R', 'Q', 'F', '?', 'Esc']) assert.ok(keys.includes(k), `Learn lists ${k}: ${keys}`);
  await page.screenshot({ path: join(OUT, 'learn-shortcuts.png') });
  await page.keyboard.press('Escape');
  assert.equal(await help.count(), 0, 'Esc closes the list');
  await page.keyboard.press('e');
  await page.waitForFunction(() => Number(document.querySelector('.learner-1').dataset.episodes) >= 1, null, { timeout: 30000 });
  await page.keyboard.press('f');
  assert.ok(await presenter(page), 'F on Learn');
  await page.keyboard.press('f');

  await page.getByRole('tab', { name: /^Cart-pole/ }).click();
  await viewReady(page);
  const anim = page.getByRole('img', { name: /^Cart-pole animation/ });
  await blur(page);
  const paused = await anim.getAttribute('data-paused');
  await page.keyboard.press('Space');
  assert.notEqual(await anim.getAttribute('data-paused'), paused, 'Space pauses or resumes the cart');
  await page.keyboard.press('?');
  const cpHelp = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await cpHelp.waitFor();
  const cpKeys = await cpHelp.locator('kbd').allInnerTexts();
  for (const k of ['←', '→', 'Space', 'N', 'Enter', 'F', '?', 'Esc']) assert.ok(cpKeys.includes(k), `Cart-pole lists ${k}: ${cpKeys}`);
  await page.screenshot({ path: join(OUT, 'cartpole-shortcuts.png') });
  await page.getByRole('button', { name: 'Close' }).click();
  assert.equal(await cpHelp.count(), 0, 'the Close button closes the list');
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction(() => Number(document.querySelector('.cp-anim').dataset.step) > 0, null, { timeout: 10000 });
  await page.keyboard.press('n');
  await page.waitForFunction(() => Number(document.querySelector('.cp-anim').dataset.step) < 5, null, { timeout: 10000 });
  await page.keyboard.press('f');
  assert.ok(await presenter(page), 'F on Cart-pole');
  assert.deepEqual(errors, []);
  await context.close();
});

test('presenter mode says when a grid is too big to read from the back of the room', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1024, height: 768 } });
  const notice = page.locator('.presenter-too-big');
  await page.getByRole('button', { name: 'Presenter mode (F)' }).click();
  assert.equal(await notice.count(), 0, 'AIMA 4x3 reads well');
  await page.getByRole('button', { name: 'Presenter mode (F)' }).click();
  await page.goto(env.server.url + bigLayoutFragment(30));
  await page.getByRole('grid').waitFor();
  assert.equal(await notice.count(), 0, 'no notice outside presenter mode');
  await page.getByRole('button', { name: 'Presenter mode (F)' }).click();
  await notice.waitFor();
  assert.match(await notice.innerText(), /30 × 30 grid is too big to read from the back of the room/);
  const cell = Number(await notice.getAttribute('data-cell-px'));
  const grid = await page.getByRole('grid').boundingBox();
  assert.ok(Math.abs(cell - grid.width / 30) <= 1.5, `the notice's ${cell} px is the drawn cell (${grid.width / 30})`);
  await page.screenshot({ path: join(OUT, 'presenter-too-big-1024x768.png') });
  assert.deepEqual(errors, []);
  await context.close();
});

test('presenter mode on Learn and Cart-pole gives the width to the grids and the cart; wide grids side by side stack', async () => {
  for (const [width, height, least] of [[1024, 768, 50], [1920, 1080, 90]]) {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width, height } });
    await page.getByLabel('Layout', { exact: true }).selectOption('cliff-walking');
    await page.getByRole('tab', { name: /^Learn/ }).click();
    await page.getByLabel('Side by side: a second learner').check();
    await blur(page);
    await page.keyboard.press('f');
    const one = await page.getByRole('grid', { name: /^Learner 1/ }).boundingBox();
    const two = await page.getByRole('grid', { name: /^Learner 2/ }).boundingBox();
    assert.ok(one.width / 12 >= least, `${width}: side-by-side cliff cells ${one.width / 12} px`);
    const cell = await page.getByRole('grid', { name: /^Learner 1/ }).getByRole('gridcell').first().boundingBox();
    console.log(`presenter mode, Learn, cliff walking side by side at ${width} × ${height}: gridcells ${cell.width.toFixed(1)} px wide`);
    assert.ok(two.y >= one.y + one.height, `${width}: the second learner below the first`);
    assert.ok(await page.getByRole('button', { name: 'Step', exact: true }).isVisible(), 'Step stays');
    assert.ok(!(await page.getByLabel('Learner', { exact: true }).isVisible()), 'the settings wait outside presenter mode');
    await page.screenshot({ path: join(OUT, `presenter-learn-cliff-${width}x${height}.png`) });
    await page.keyboard.press('f');
    await page.getByRole('tab', { name: /^Cart-pole/ }).click();
    const before = await page.getByRole('img', { name: /^Cart-pole animation/ }).boundingBox();
    await blur(page);
    await page.keyboard.press('f');
    const after = await page.getByRole('img', { name: /^Cart-pole animation/ }).boundingBox();
    assert.ok(after.width > before.width && after.height >= before.height, `${width}: the cart's stage grows (${before.width} → ${after.width})`);
    assert.ok(after.y + after.height <= height, `${width}: the stage on the first screen`);
    await page.screenshot({ path: join(OUT, `presenter-cartpole-${width}x${height}.png`) });
    assert.deepEqual(errors, []);
    await context.close();
  }
});
