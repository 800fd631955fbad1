// End-to-end: every view but Plan is a module of its own (src/view_module.rs).
// A first visit fetches only the page's module; a view's module comes the
// first time its tab is opened, and only then; a module that cannot be
// fetched says so and is fetched again on "Try again"; a view keeps its
// state and its running work while hidden, and follows the page's language
// and presenter mode.
import test from 'node:test';
import assert from 'node:assert/strict';
import { openApp, recordRequests, useBrowser, viewReady } from './lib.mjs';

const env = useBrowser();
const VIEWS = ['learn', 'cartpole', 'demos', 'deep', 'policy-search'];

/** The view modules' files the page has asked for so far ("deep_bg.wasm"). */
function moduleRequests(page) {
  return recordRequests(page, (url) => {
    const m = url.match(/rl-lab-([a-z-]+?)(_bg)?\.(js|wasm)$/);
    return m && VIEWS.includes(m[1]) ? `${m[1]}${m[2] ?? ''}.${m[3]}` : null;
  });
}

test('a first visit fetches no view module; each comes once, when its tab is first opened', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { hash: '' });
  const seen = moduleRequests(page);
  await page.reload();
  await page.getByRole('grid').waitFor();
  await page.waitForTimeout(300);
  assert.deepEqual(seen, [], 'the Plan view needs no other module');
  for (const [tab, id] of [['Deep RL', 'deep'], ['Cart-pole', 'cartpole']]) {
    await page.getByRole('tab', { name: tab }).click();
    await viewReady(page);
    assert.deepEqual(seen.filter((f) => f.startsWith(id)).sort(), [`${id}.js`, `${id}_bg.wasm`]);
  }
  // Back and forth: nothing fetched again.
  const before = seen.length;
  await page.getByRole('tab', { name: /^Plan/ }).click();
  await page.getByRole('grid').waitFor();
  await page.getByRole('tab', { name: 'Deep RL' }).click();
  await viewReady(page);
  assert.equal(seen.length, before, `fetched again: ${seen.slice(before)}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a module that cannot be fetched says so, and Try again fetches it', async () => {
  const { context, page } = await openApp(env.browser, env.server.url);
  let block = true;
  await page.route(/rl-lab-policy-search\.js$/, (route) => (block ? route.abort('connectionrefused') : route.continue()));
  await page.getByRole('tab', { name: 'Policy search' }).click();
  const alert = page.getByRole('alert').filter({ hasText: 'could not be loaded' });
  await alert.waitFor();
  assert.match(await alert.innerText(), /^Policy search could not be loaded: .+\. Check the connection/);
  assert.equal(await page.locator('[role=tabpanel]').getAttribute('data-module'), 'failed');
  block = false;
  await page.getByRole('button', { name: 'Try again' }).click();
  await viewReady(page);
  await page.getByRole('button', { name: 'Train', exact: true }).waitFor();
  assert.equal(await alert.count(), 0);
  await context.close();
});

test('a view keeps its state while hidden and follows the page: language, presenter mode, colours', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('tab', { name: /^Learn/ }).click();
  await viewReady(page);
  const step = page.getByRole('button', { name: 'Step', exact: true });
  for (let i = 0; i < 3; i++) await step.click();
  const steps = async () => Number(await page.locator('[data-steps]').first().getAttribute('data-steps'));
  assert.equal(await steps(), 3);
  await page.getByRole('tab', { name: /^Plan/ }).click();
  await page.getByRole('grid').waitFor();
  assert.equal(await page.locator('[data-steps]').count(), 0, 'a hidden view renders nothing');
  // Changed while the Learn view is hidden: its module follows.
  await page.locator('#language').selectOption('sl');
  await page.getByLabel('Barve').selectOption('blue-orange');
  await page.getByRole('tab', { name: /^Učenje/ }).click();
  await page.getByRole('button', { name: 'Korak', exact: true }).waitFor();
  assert.equal(await steps(), 3, 'the Learn view kept its learner');
  assert.equal(await page.locator('main').getAttribute('data-palette'), 'blue-orange');
  assert.equal(await page.locator('main').count(), 1, 'one main landmark');
  await page.locator('body').press('f');
  await page.locator('.app-view.presenter').waitFor();
  await page.locator('body').press('f');
  await page.locator('.app-view:not(.presenter)').waitFor();
  assert.deepEqual(errors, []);
  await context.close();
});
