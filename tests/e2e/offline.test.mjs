// End-to-end: the app without a network. After one visit the service worker
// (static/sw.js) has cached the whole build, so a reload with the network
// gone shows the grid, and every tab opens, including ones the first visit
// never opened; the manifest makes it installable.
import test from 'node:test';
import assert from 'node:assert/strict';
import { openApp, useBrowser, viewReady } from './lib.mjs';

const env = useBrowser();

test('after one visit an offline reload shows the grid and opens every tab', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('grid').waitFor();
  // The worker is active once its install has cached every file of the build.
  const cached = await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    const keys = (await caches.keys()).filter((k) => k.startsWith('rl-lab-'));
    return keys.length === 1 ? (await (await caches.open(keys[0])).keys()).map((r) => r.url) : [];
  });
  assert.ok(cached.some((u) => /rl-lab-deep(-[0-9a-f]+)?_bg\.wasm$/.test(u)), 'the Deep RL module is cached');
  assert.ok(cached.some((u) => /i18n\/sl\/page\.ftl$/.test(u)), 'the Slovenian catalogue is cached');
  await context.setOffline(true);
  await page.reload();
  await page.getByRole('grid').waitFor();
  assert.ok(Number(await page.locator('[role=gridcell][data-row="2"][data-col="0"]').getAttribute('data-utility')) > 0.7);
  for (const name of ['Learn: TD & Q-learning', 'Cart-pole', 'Demonstrations', 'Deep RL', 'Policy search']) {
    await page.getByRole('tab', { name }).click();
    await viewReady(page);
    assert.equal(await page.locator('[role=tabpanel][data-module="failed"]').count(), 0, `${name} opened offline`);
  }
  // A language not yet loaded comes from the cache too.
  await page.getByRole('tab', { name: 'Plan: value & policy iteration' }).click();
  await page.getByLabel('Language').selectOption('sl');
  await page.waitForFunction(() => document.documentElement.lang === 'sl');
  await context.setOffline(false);
  assert.deepEqual(errors.filter((e) => !/ERR_INTERNET_DISCONNECTED/.test(e)), []);
  await context.close();
});

test('the app can be installed: a manifest with a name, a start URL and an icon', async () => {
  const { context, page } = await openApp(env.browser, env.server.url);
  const href = await page.locator('link[rel=manifest]').getAttribute('href');
  const manifest = await (await page.request.get(new URL(href, env.server.url).href)).json();
  assert.equal(manifest.short_name, 'RL Lab');
  assert.equal(manifest.start_url, './');
  assert.ok(manifest.icons.length >= 1);
  const icon = await page.request.get(new URL(manifest.icons[0].src, env.server.url).href);
  assert.equal(icon.status(), 200);
  await context.close();
});
