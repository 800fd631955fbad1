// End-to-end: share links as a person uses them — Copy link copies, says so
// and shows the link in the address bar; an opened link is applied once, so
// a reload keeps the user's own edits.
import test from 'node:test';
import assert from 'node:assert/strict';
import { openApp, useBrowser, allUtilities } from './lib.mjs';

const env = useBrowser();
const cell = (page, r, c) => page.locator(`[role=gridcell][data-row="${r}"][data-col="${c}"]`);

test('Copy link puts the link on the clipboard, says so, and shows it in the address bar', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url,
    { permissions: ['clipboard-read', 'clipboard-write'] });
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-bridge');
  await page.getByRole('button', { name: 'Copy link' }).click();
  await page.getByRole('status').filter({ hasText: 'Copied to the clipboard' }).waitFor();
  const box = await page.getByLabel('Share link').inputValue();
  assert.match(box, /#v2:.*;check=\d+\.[0-9a-f]{8};lang=en$/);
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), box);
  assert.equal(page.url(), box, 'the address bar shows the link');
  // An edit moves the state on: the address bar drops the link again.
  await page.getByLabel('Discount γ, exact value').fill('0.5');
  await page.getByLabel('Discount γ, exact value').press('Enter');
  await page.waitForFunction(() => location.hash === '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('when the browser refuses the clipboard, the link is selected for Ctrl+C', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.evaluate(() => {
    navigator.clipboard.writeText = () => Promise.reject(new DOMException('denied', 'NotAllowedError'));
  });
  await page.getByRole('button', { name: 'Copy link' }).click();
  await page.getByRole('status').filter({ hasText: 'press Ctrl+C' }).waitFor();
  const selected = await page.getByLabel('Share link').evaluate((el) =>
    document.activeElement === el && el.selectionStart === 0 && el.selectionEnd === el.value.length);
  assert.ok(selected, 'the whole link is selected in the focused box');
  assert.deepEqual(errors, []);
  await context.close();
});

test('an opened link is applied once: a reload keeps the wall painted after it, and the link still works', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url,
    { permissions: ['clipboard-read', 'clipboard-write'] });
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-discount');
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await page.getByLabel('Share link').inputValue();
  const linked = await allUtilities(page);
  const page2 = await context.newPage();
  await page2.goto(link);
  await page2.getByRole('grid').waitFor();
  await page2.waitForFunction(() => location.hash === '');
  assert.deepEqual(await allUtilities(page2), linked);
  // Paint a wall, reload: the wall is still there.
  await page2.getByRole('button', { name: 'Edit layout (E)' }).click();
  await page2.getByRole('radio', { name: 'Wall' }).check();
  await cell(page2, 0, 0).click();
  assert.match(await cell(page2, 0, 0).getAttribute('aria-label'), /wall/);
  await page2.reload();
  await page2.getByRole('grid').waitFor();
  assert.match(await cell(page2, 0, 0).getAttribute('aria-label'), /wall/, 'the edit survived the reload');
  // The link opened again, in a new page or pasted into this one, gives the linked state.
  const page3 = await context.newPage();
  await page3.goto(link);
  await page3.getByRole('grid').waitFor();
  assert.doesNotMatch(await cell(page3, 0, 0).getAttribute('aria-label'), /wall/);
  assert.deepEqual(await allUtilities(page3), linked);
  await page2.goto(link);
  await page2.waitForFunction(() => location.hash === '');
  await page2.waitForFunction(() => !/wall/.test(document.querySelector('[role=gridcell][data-row="0"][data-col="0"]').getAttribute('aria-label')));
  assert.deepEqual(await allUtilities(page2), linked);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a damaged link says what is wrong once; a reload does not bring the error back', async () => {
  const { context, page } = await openApp(env.browser, env.server.url, { hash: '#v1:%zz' });
  const alert = page.locator('.notice');
  await alert.first().waitFor();
  assert.match(await alert.first().innerText(), /link/i);
  await page.waitForFunction(() => location.hash === '');
  await page.reload();
  await page.getByRole('grid').waitFor();
  assert.equal(await page.locator('.notice').count(), 0);
  await context.close();
});

test('a link cut in half is refused with a message and the reader\'s own layout stays', async () => {
  // The reader's own work: the Bridge layout, saved in this browser.
  const { context, page } = await openApp(env.browser, env.server.url,
    { permissions: ['clipboard-read', 'clipboard-write'] });
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await page.getByLabel('Share link').inputValue();
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-bridge');
  await page.waitForFunction(() => (localStorage.getItem('rl-lab.state') || '').includes('Bridge'));
  const half = link.slice(0, Math.floor(link.length / 2));
  const other = await context.newPage();
  await other.goto(half);
  const alert = other.getByRole('alert').first();
  await alert.waitFor();
  assert.match(await alert.innerText(), /damaged/);
  // Not a 1 × 4 strip with the link's name: the reader's own Bridge grid.
  assert.equal(await other.getByLabel('Layout', { exact: true }).inputValue(), 'cs188-bridge');
  assert.ok((await other.evaluate(() => localStorage.getItem('rl-lab.state'))).includes('Bridge'));
  await context.close();
});

test('a 100 000-character damaged link is quoted short and the page keeps its width', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url,
    { hash: `#v1:${'q'.repeat(100000)}` });
  const alert = page.getByRole('alert').first();
  await alert.waitFor();
  assert.ok((await alert.textContent()).length < 400, 'the message quotes an excerpt');
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 1280, `the page is ${width} px wide`);
  assert.deepEqual(errors, []);
  await context.close();
});
