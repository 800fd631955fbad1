// End-to-end: the app in the students' languages — the picker, the browser's
// language as the default, the choice kept and carried in share links, the
// seed's Slovenian terms in the Plan view, no English left in the controls,
// and numbers with the locale's decimal separator (data-* stay machine-readable).
import test from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { openApp, OUT, recordRequests, useBrowser } from './lib.mjs';

const env = useBrowser();

/** The visible words of every control, in document order. */
function controlTexts(page) {
  return page.$$eval('header label, main label, main button, main legend, main option, main summary, header button, main th, main h2, main h3',
    (els) => els.map((el) => (el.getAttribute('aria-label') || el.textContent || '').replace(/\s+/g, ' ').trim()));
}

// Words that are the same in English and the other languages (names,
// symbols, numbers), allowed to stay.
const SAME = [
  /^$/, /^[\d\s.,×x−+\-–()γεαλ=:/%|]+$/, /^RL Lab$/, /^(English|Slovenščina|Deutsch)$/,
  /^(AIMA 4x3|CS188 \w+Grid)$/,
  /^α\(N\) = [^a-z]*$/, /^([AB]: )?[A-Z][A-Z-]+$/, /^(Semi-implicit )?Euler \(Gymnasium\)$/, /^[A-Z]$/, /^(Dyna-Q|Q\(λ\)|SARSA\(λ\)|SARSA|ADP|TD\(λ\)|LaTeX|SVG|PNG|CSV|JSON|DQN|BOXES|REINFORCE|PoWER)$/,
];

// Words that are the same word in that language.
const SAME_IN = { sl: ['Integrator'], de: ['Integrator', 'Pause', 'Episode', 'Start', 'Name', 'Reset', 'Status', 'Ziel'] };
const same = (code) => (e) => SAME.some((re) => re.test(e)) || SAME_IN[code].includes(e);

async function pick(page, code) {
  await page.locator('#language').selectOption(code);
  await page.waitForFunction((c) => document.documentElement.lang === c, code);
}

test('in Slovenian the Plan view says koristnost and strategija, and no control keeps its English label', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { locale: 'en-GB' });
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
  const english = await controlTexts(page);
  await pick(page, 'sl');
  const text = await page.locator('main').innerText();
  assert.match(await page.getByRole('tab', { selected: true }).innerText(), /koristnosti in strategije/);
  assert.match(text + await page.locator('select#algorithm, select').allInnerTexts().then((t) => t.join(' ')), /koristnost/i);
  assert.match(await page.locator('body').innerText(), /strategij/i);
  const slovenian = await controlTexts(page);
  assert.equal(slovenian.length, english.length, 'the same controls in both languages');
  const left = english.filter((e, i) => e === slovenian[i] && !SAME.some((re) => re.test(e)));
  assert.deepEqual(left, [], 'controls still in English');
  await page.screenshot({ path: join(OUT, 'plan-sl.png'), fullPage: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('every tab is translated into German and Slovenian', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { locale: 'en-GB' });
  const tabs = await page.getByRole('tab').count();
  for (let t = 0; t < tabs; t++) {
    await page.getByRole('tab').nth(t).click();
    await page.waitForTimeout(100);
    await pick(page, 'en');
    const english = await controlTexts(page);
    for (const code of ['sl', 'de']) {
      await pick(page, code);
      const other = await controlTexts(page);
      assert.equal(other.length, english.length, `tab ${t}: the same controls in ${code}`);
      const left = english.filter((e, i) => e === other[i] && !same(code)(e));
      assert.deepEqual(left, [], `tab ${t} in ${code}: controls still in English`);
      const id = await page.getByRole('tab', { selected: true }).getAttribute('id');
      await page.screenshot({ path: join(OUT, `${id}-${code}.png`), fullPage: true });
    }
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("the browser's language is the default, the choice is kept, and a link carries it", async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { locale: 'de-DE' });
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'de');
  assert.equal(await page.locator('#language').inputValue(), 'de');
  await pick(page, 'sl');
  await page.reload();
  await page.getByRole('grid').waitFor();
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'sl', 'the choice outlives a reload');
  // A link made in Slovenian opens in Slovenian for someone whose browser is English.
  await page.getByRole('button', { name: 'Kopiraj povezavo' }).click();
  const link = await page.locator('#share-link').inputValue();
  assert.match(link, /;lang=sl$/);
  const other = await openApp(env.browser, link, { locale: 'en-US' });
  assert.equal(await other.page.evaluate(() => document.documentElement.lang), 'sl');
  assert.deepEqual(other.errors, []);
  await other.context.close();
  assert.deepEqual(errors, []);
  await context.close();
});

test('numbers are shown with the decimal comma in Slovenian and German; data-* stay machine-readable', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { locale: 'en-GB' });
  const start = page.locator('[role=gridcell][data-row="2"][data-col="0"]');
  const utility = await start.getAttribute('data-utility');
  assert.match(utility, /^0\.\d+$/);
  await start.click();
  const enLabel = await start.getAttribute('aria-label');
  assert.match(enLabel, /0\.\d\d/);
  for (const code of ['sl', 'de']) {
    await pick(page, code);
    assert.equal(await start.getAttribute('data-utility'), utility, 'the test attribute does not change');
    const label = await start.getAttribute('aria-label');
    assert.match(label, /0,\d\d/, `${code}: ${label}`);
    assert.doesNotMatch(label, /\d\.\d/, `${code}: no decimal point in ${label}`);
    assert.equal(await page.locator('#noise').getAttribute('aria-valuetext'), '0,2');
    assert.equal(await page.locator('#noise-exact').inputValue(), '0,2');
  }
  assert.deepEqual(errors, []);
  await context.close();
});

/** The catalogue files the page has fetched so far ("sl/page.ftl"). */
function catalogueRequests(page) {
  return recordRequests(page, (url) => url.match(/i18n\/([a-z]+\/[a-z_]+\.ftl)$/)?.[1]);
}

test('the page embeds English only: another language is fetched once, the first time it is chosen or asked for', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { locale: 'en-GB' });
  const seen = catalogueRequests(page);
  await page.reload();
  await page.getByRole('grid').waitFor();
  assert.deepEqual(seen, [], 'an English visit fetches no catalogue file');
  await pick(page, 'sl');
  assert.deepEqual(seen, ['sl/page.ftl'], 'the page\'s four files in one');
  assert.match(await page.getByRole('tab', { selected: true }).innerText(), /koristnosti in strategije/);
  await pick(page, 'en');
  await pick(page, 'sl');
  assert.equal(seen.length, 1, `fetched again: ${seen}`);
  // A link with ;lang= pasted into the address bar: the page and the picker follow it.
  await page.getByRole('button', { name: 'Kopiraj povezavo' }).click();
  const link = await page.locator('#share-link').inputValue();
  assert.match(link, /;lang=sl$/);
  await pick(page, 'en');
  // (Copying the link put it in the address bar: away and back, so that it changes.)
  await page.evaluate(() => { window.location.hash = ''; });
  await page.evaluate((hash) => { window.location.hash = hash; }, new URL(link).hash);
  await page.waitForFunction(() => document.documentElement.lang === 'sl');
  assert.equal(await page.locator('#language').inputValue(), 'sl');
  assert.equal(seen.length, 1, `fetched again: ${seen}`);
  await context.close();
  // A visit in German (the browser's language) fetches German before the page is shown.
  const german = await openApp(env.browser, env.server.url, { locale: 'de-DE' });
  const fetched = catalogueRequests(german.page);
  await german.page.reload();
  await german.page.getByRole('grid').waitFor();
  assert.equal(await german.page.evaluate(() => document.documentElement.lang), 'de');
  assert.deepEqual(fetched, ['de/page.ftl']);
  await german.page.getByLabel('Algorithmus', { exact: true }).waitFor();
  assert.deepEqual([...errors, ...german.errors], []);
  await german.context.close();
});

test('a language that cannot be loaded leaves the page as it was and says why; chosen again, it loads', async () => {
  const { context, page } = await openApp(env.browser, env.server.url, { locale: 'en-GB' });
  let serve = 'refuse';
  await page.route(/i18n\/de\/page\.ftl$/, (route) => {
    if (serve === 'refuse') return route.abort('connectionrefused');
    if (serve === 'html') return route.fulfill({ status: 200, contentType: 'text/html', body: '<!DOCTYPE html>\n<p>Not here</p>\n' });
    return route.continue();
  });
  const alert = page.getByRole('alert').filter({ hasText: 'could not be loaded' });
  const stays = async () => {
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
    assert.equal(await page.locator('#language').inputValue(), 'en', 'the picker shows the language shown');
    await page.getByLabel('Algorithm', { exact: true }).waitFor();
  };
  await page.locator('#language').selectOption('de');
  await alert.waitFor();
  assert.match(await alert.innerText(), /^Deutsch could not be loaded: .+\. The page stays in English; check the connection/);
  await stays();
  // A server that answers with a page instead of the file.
  serve = 'html';
  await page.locator('#language').selectOption('de');
  await page.getByRole('alert').filter({ hasText: 'i18n/de/page.ftl is not a catalogue file (line 1)' }).waitFor();
  await stays();
  // Served: German.
  serve = 'file';
  await page.locator('#language').selectOption('de');
  await page.waitForFunction(() => document.documentElement.lang === 'de');
  await page.getByLabel('Algorithmus', { exact: true }).waitFor();
  assert.equal(await alert.count(), 0);
  assert.equal(await page.locator('#language').inputValue(), 'de');
  await context.close();
});

test('a first visit in a language that cannot be loaded opens in English and says so', async () => {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, locale: 'sl-SI' });
  await context.route(/i18n\/sl\//, (route) => route.abort('connectionrefused'));
  const page = await context.newPage();
  await page.goto(env.server.url);
  await page.getByRole('grid').waitFor();
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
  assert.equal(await page.locator('#language').inputValue(), 'en');
  assert.match(await page.getByRole('alert').filter({ hasText: 'could not be loaded' }).innerText(),
    /^Slovenščina could not be loaded: .+\. The page stays in English/);
  await page.getByLabel('Algorithm', { exact: true }).waitFor();
  await context.close();
});

test('on a slow connection the page opens in English, says its language is on its way, and switches when it comes', async () => {
  // No service worker: its install would fetch every catalogue file for
  // offline use, and this counts the page's own fetches.
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 800 }, locale: 'sl-SI',
    serviceWorkers: 'block' });
  const seen = [];
  await context.route(/i18n\/sl\//, async (route) => {
    seen.push(route.request().url());
    await new Promise((resolve) => setTimeout(resolve, 4000));
    await route.continue();
  });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(env.server.url);
  await page.getByRole('grid').waitFor();
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'en', 'opened before the files came');
  assert.equal(await page.getByRole('status').filter({ hasText: 'Loading Slovenščina' }).count(), 1);
  await page.waitForFunction(() => document.documentElement.lang === 'sl', null, { timeout: 15000 });
  assert.equal(await page.locator('#language').inputValue(), 'sl');
  assert.match(await page.getByRole('tab', { selected: true }).innerText(), /koristnosti in strategije/);
  assert.equal(await page.getByRole('status').filter({ hasText: 'Slovenščina' }).count(), 0, 'the status line is empty again');
  assert.equal(seen.length, 1, `fetched once: ${seen}`);
  assert.deepEqual(errors, []);
  await context.close();
});
