// End-to-end: accessibility audited with axe-core on every tab and mode of
// the app (no violation of any impact), and the views used by keyboard alone.
import test from 'node:test';
import assert from 'node:assert/strict';
import AxeBuilder from '@axe-core/playwright';
import { openApp, useBrowser, viewReady } from './lib.mjs';

const env = useBrowser();

/** axe's violations on the page as "rule: target" lines. */
async function violations(page) {
  const result = await new AxeBuilder({ page }).analyze();
  return result.violations.flatMap((v) =>
    v.nodes.slice(0, 3).map((n) => `${v.id} (${v.impact}): ${n.target.join(' ')} — ${n.failureSummary.split('\n')[1] ?? ''}`));
}

const STATES = [
  ['Plan', async () => {}],
  ['Plan, stepping value iteration', async (page) => {
    await page.getByLabel('Algorithm').selectOption({ index: 1 });
    await page.getByRole('button', { name: 'Step', exact: true }).click();
  }],
  ['Plan, edit mode', async (page) => { await page.keyboard.press('e'); }],
  ['Plan, exercise', async (page) => {
    await page.getByRole('button', { name: 'Exercise', exact: true }).click();
    await page.locator('[role=gridcell][data-row="2"][data-col="0"]').click();
    await page.getByLabel('Your answer').fill('0.1');
    await page.getByRole('button', { name: 'Check', exact: true }).click();
  }],
  ['Plan, presenter mode', async (page) => { await page.keyboard.press('f'); }],
  ['Learn', async (page) => { await page.getByRole('tab', { name: /^Learn/ }).click(); }],
  ['Cart-pole', async (page) => { await page.getByRole('tab', { name: 'Cart-pole' }).click(); }],
  ['Demonstrations', async (page) => { await page.getByRole('tab', { name: 'Demonstrations' }).click(); }],
  ['Deep RL', async (page) => { await page.locator('#tab-deep').click(); }],
  ['Policy search', async (page) => { await page.locator('#tab-policy-search').click(); }],
];

for (const [name, reach] of STATES) {
  test(`axe finds no violation: ${name}`, async () => {
    const { context, page, errors } = await openApp(env.browser, env.server.url);
    await reach(page);
    await viewReady(page);
    await page.waitForTimeout(100);
    const found = await violations(page);
    assert.deepEqual(found, [], found.join('\n'));
    assert.deepEqual(errors, []);
    await context.close();
  });
}

test('axe finds no violation in Slovenian and German (Plan, Demonstrations)', async () => {
  for (const locale of ['sl', 'de']) {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { locale });
    assert.equal(await page.locator('html').getAttribute('lang'), locale);
    let found = await violations(page);
    assert.deepEqual(found, [], found.join('\n'));
    await page.locator('#tab-demos').click();
    await viewReady(page);
    found = await violations(page);
    assert.deepEqual(found, [], found.join('\n'));
    assert.deepEqual(errors, []);
    await context.close();
  }
});

/**
 * Tabs through the page from the top and returns the visible, enabled
 * controls that Tab never reached (a radio group counts once), and those reached without a visible
 * focus indicator (outline or box-shadow).
 */
async function tabThrough(page) {
  const total = await page.evaluate(() => {
    const sel = 'a[href], button, input, select, textarea, [tabindex]:not([tabindex="-1"])';
    const visible = (el) => {
      const r = el.getBoundingClientRect();
      const s = getComputedStyle(el);
      return r.width > 0 && r.height > 0 && s.visibility !== 'hidden' && s.display !== 'none';
    };
    const list = [...document.querySelectorAll(sel)].filter((el) => !el.disabled && visible(el));
    // A radio group is one Tab stop (the arrow keys move within it).
    list.forEach((el, i) => el.setAttribute('data-kbd', el.type === 'radio' && el.name ? `radio:${el.name}` : String(i)));
    window.__reached = new Set();
    window.__unmarked = [];
    document.addEventListener('focusin', (e) => {
      const el = e.target;
      const k = el.getAttribute && el.getAttribute('data-kbd');
      if (k !== null) window.__reached.add(k);
      const s = getComputedStyle(el);
      const ring = (s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) > 0) || s.boxShadow !== 'none';
      if (!ring) window.__unmarked.push(el.id || el.getAttribute('aria-label') || el.textContent.trim().slice(0, 30));
    });
    document.activeElement?.blur();
    return list.length;
  });
  for (let i = 0; i < total + 15; i++) await page.keyboard.press('Tab');
  return page.evaluate(() => ({
    missed: [...document.querySelectorAll('[data-kbd]')]
      .filter((el) => !window.__reached.has(el.getAttribute('data-kbd')))
      .map((el) => el.id || el.getAttribute('aria-label') || el.textContent.trim().slice(0, 30)),
    unmarked: [...new Set(window.__unmarked)],
  }));
}

for (const [name, tab] of [['Plan', null], ['Learn', '#tab-learn'], ['Cart-pole', '#tab-cartpole'], ['Demonstrations', '#tab-demos'], ['Deep RL', '#tab-deep'],
  ['Policy search', '#tab-policy-search']]) {
  test(`keyboard alone reaches every control of ${name}, each with a visible focus ring`, async () => {
    const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1280, height: 2400 } });
    if (tab) await page.locator(tab).click();
    await viewReady(page);
    const { missed, unmarked } = await tabThrough(page);
    assert.deepEqual(missed, [], `not reached by Tab: ${missed.join(', ')}`);
    assert.deepEqual(unmarked, [], `no visible focus: ${unmarked.join(', ')}`);
    assert.deepEqual(errors, []);
    await context.close();
  });
}
