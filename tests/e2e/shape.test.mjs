// End-to-end: what the app's shape promises — a running training keeps its
// state and keeps running while another tab is shown, and every view draws
// without an error in a narrow window.
import test from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { openApp, OUT, useBrowser } from './lib.mjs';

const env = useBrowser();
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

test('a Learn run of 1 000 000 episodes keeps running while the Plan tab is shown, and is there on coming back', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('tab', { name: 'Learn: TD & Q-learning' }).click();
  const episodes = page.getByLabel('Episodes per Run', { exact: true });
  await episodes.fill('1000000');
  await episodes.press('Tab');
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  const progress = page.locator('progress#train-progress');
  await page.waitForFunction(() => Number(document.querySelector('progress#train-progress')?.dataset.done) > 0);
  const before = Number(await progress.getAttribute('data-done'));
  assert.equal(await progress.getAttribute('data-target'), '1000000');

  // Over to Plan: its grid and controls work while the run goes on.
  await page.getByRole('tab', { name: 'Plan: value & policy iteration' }).click();
  await page.getByRole('grid').waitFor();
  assert.equal(await page.locator('progress#train-progress').count(), 0, 'only the shown view is in the page');
  await sleep(400);
  await page.getByRole('tab', { name: 'Learn: TD & Q-learning' }).click();
  await progress.waitFor();
  const after = Number(await progress.getAttribute('data-done'));
  assert.ok(after > before + 100, `the run went on while Plan was shown: ${before} → ${after} episodes`);
  assert.equal(await progress.getAttribute('data-target'), '1000000');
  const panelEpisodes = Number(await page.locator('.learner-1').getAttribute('data-episodes'));
  assert.ok(panelEpisodes >= after, `the learner kept its ${panelEpisodes} episodes`);
  // And it runs to its end (1 000 000 AIMA episodes take about 4 s here).
  await page.locator('progress[data-finished="true"]').waitFor({ timeout: 120_000 });
  assert.equal(await progress.getAttribute('data-done'), '1000000');
  assert.equal(await page.locator('.learner-1').getAttribute('data-episodes'), '1000000');
  assert.deepEqual(errors, []);
  await context.close();
});

test('cart-pole training keeps running on the Learn tab and is reported on coming back', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('tab', { name: 'Cart-pole' }).click();
  await page.getByLabel('Learner B (side by side)').selectOption('none');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.getByRole('tab', { name: 'Plan: value & policy iteration' }).click();
  await sleep(1500);
  await page.getByRole('tab', { name: 'Cart-pole' }).click();
  const run = page.locator('.cp-run-a');
  await run.waitFor();
  assert.ok(Number(await run.getAttribute('data-episodes')) > 100, 'BOXES trained while Plan was shown');
  assert.deepEqual(errors, []);
  await context.close();
});

test('every view and mode draws without an error in a 320 × 480 window', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 320, height: 480 } });
  await page.getByLabel('Algorithm').selectOption('value-iteration');
  await page.getByRole('button', { name: 'Step', exact: true }).click();
  await page.getByLabel('Q-values').check();
  await page.locator('[role=gridcell][data-row="2"][data-col="0"]').click();
  await sleep(200);
  await page.screenshot({ path: join(OUT, 'narrow-plan.png'), fullPage: true });
  await page.getByRole('tab', { name: 'Learn: TD & Q-learning' }).click();
  await page.getByLabel('Visit counts N(s,a) (heat map)').check();
  await page.getByLabel('Side by side: a second learner').check();
  await page.getByRole('button', { name: 'Episode', exact: true }).click();
  await page.locator('section.learn[data-running="false"]').waitFor({ timeout: 20_000 });
  await sleep(200);
  await page.screenshot({ path: join(OUT, 'narrow-learn.png'), fullPage: true });
  await page.getByRole('tab', { name: 'Cart-pole' }).click();
  await page.keyboard.press('ArrowRight');
  await sleep(500);
  await page.screenshot({ path: join(OUT, 'narrow-cartpole.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});
