// End-to-end: the Plan view embedded in a slide deck. A host page (as a
// reveal.js deck would be) embeds `;embed=stepper` in an <iframe>, steps
// it with postMessage and hears back; bad commands get a reason; the
// embedded view saves nothing over the lecturer's own session.
import test from 'node:test';
import assert from 'node:assert/strict';
import { openApp, useBrowser } from './lib.mjs';

const env = useBrowser();

/** A share link of the default layout as Copy link makes it, plus `extra`. */
async function linkWith(extra) {
  const { context, page } = await openApp(env.browser, env.server.url,
    { permissions: ['clipboard-read', 'clipboard-write'] });
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await page.getByLabel('Share link').inputValue();
  await context.close();
  return `${link};${extra}`;
}

async function hostPage(embed) {
  const src = await linkWith(embed);
  const context = await env.browser.newContext({ viewport: { width: 1024, height: 768 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.setContent(`<!doctype html><html lang="en"><title>Deck</title><body>
    <h1>Value iteration</h1>
    <iframe id="lab" title="RL Lab" style="width:900px;height:520px;border:0"
      src="${src}"></iframe>
    <script>
      window.replies = [];
      window.addEventListener('message', (e) => { if (e.data && e.data.type === 'rl-lab') window.replies.push(e.data); });
      window.send = (cmd) => new Promise((done) => {
        const n = window.replies.length;
        document.getElementById('lab').contentWindow.postMessage(cmd, '*');
        const wait = () => window.replies.length > n ? done(window.replies[n]) : setTimeout(wait, 10);
        wait();
      });
    </script></body></html>`);
  const frame = page.frameLocator('#lab');
  await frame.locator('[role=grid]').waitFor();
  return { context, page, frame, errors };
}

test('a deck steps the embedded stepper with postMessage and hears where it is', async () => {
  const { context, page, frame, errors } = await hostPage('embed=stepper');
  // Only the grid and the stepping controls: no tabs, no editor.
  assert.equal(await frame.getByRole('tab').count(), 0);
  assert.equal(await frame.getByRole('button', { name: 'Copy link' }).count(), 0);
  let r = await page.evaluate(() => window.send({ type: 'step' }));
  assert.equal(r.ok, true);
  assert.equal(r.mode, 'value-iteration');
  assert.equal(r.sweeps, 1);
  // U₁ = R(s) = −0.04 at the start after one sweep of AIMA's grid.
  const start = frame.locator('[role=gridcell][data-row="2"][data-col="0"]');
  assert.ok(Math.abs(Number(await start.getAttribute('data-utility')) + 0.04) < 1e-9);
  r = await page.evaluate(() => window.send({ type: 'step' }));
  assert.equal(r.sweeps, 2);
  assert.match(r.status, /sweep 2/);
  r = await page.evaluate(() => window.send({ type: 'back' }));
  assert.equal(r.sweeps, 1);
  r = await page.evaluate(() => window.send({ type: 'set', gamma: 0.9 }));
  assert.equal(r.gamma, 0.9);
  r = await page.evaluate(() => window.send({ type: 'reset' }));
  assert.equal(r.sweeps, 0);
  // A bad command is refused with its reason and changes nothing.
  r = await page.evaluate(() => window.send({ type: 'set', gamma: 'high' }));
  assert.equal(r.ok, false);
  assert.match(r.error, /gamma/);
  assert.equal(r.gamma, 0.9);
  // Out of range: refused with the field's reason, nothing changed.
  for (const [field, value] of [['gamma', 1.5], ['noise', -1], ['livingReward', 1e9]]) {
    r = await page.evaluate((cmd) => window.send(cmd), { type: 'set', [field]: value });
    assert.equal(r.ok, false, `${field} = ${value}`);
    assert.match(r.error, /out of range.*nothing was changed/);
    assert.equal(r.gamma, 0.9);
  }
  r = await page.evaluate(() => window.send({ type: 'teleport' }));
  assert.match(r.error, /unknown command/);
  // Clicked, the frame takes the keyboard shortcuts: Space steps.
  await start.click();
  await page.keyboard.press('Space');
  r = await page.evaluate(() => window.send({ type: 'state' }));
  assert.equal(r.sweeps, 1);
  assert.deepEqual(errors, []);
  await context.close();
});

test(';embed=grid shows only the grid, and the embedded view saves nothing', async () => {
  const { context, frame, errors } = await hostPage('embed=grid');
  assert.equal(await frame.getByRole('button').count(), 0, 'no buttons: only the grid');
  assert.equal(await frame.locator('[role=gridcell]').count(), 12);
  assert.deepEqual(errors, []);
  await context.close();
});

test('an embedded slide writes nothing of the lecturer\'s session, its language included', async () => {
  // The lecturer's own session: a layout, in English, saved.
  const { context, page } = await openApp(env.browser, env.server.url);
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-bridge');
  await page.waitForFunction(() => (localStorage.getItem('rl-lab.state') || '').includes('Bridge'));
  await page.getByLabel('Language').selectOption('en');
  await page.waitForFunction(() => localStorage.getItem('rl-lab.lang') === 'en');
  const before = await page.evaluate(() => JSON.stringify(localStorage));
  // The slide, opened in the same browser: another layout, in Slovenian.
  // (Copy link ends the link with the page's own `;lang=en`: the slide's is Slovenian.)
  const src = (await linkWith('embed=grid;lang=sl')).replace(';lang=en;', ';');
  const slide = await context.newPage();
  await slide.goto(src);
  await slide.locator('[role=grid]').waitFor();
  await slide.waitForFunction(() => document.documentElement.lang === 'sl');
  await slide.waitForTimeout(500);
  const after = await slide.evaluate(() => JSON.stringify(localStorage));
  assert.equal(after, before, 'localStorage is as the lecturer left it');
  await context.close();
});
