// Screenshots of the Deep RL tab mid-training (and after), in English and
// Slovenian, at a phone's and a laptop's size:
//   RL_LAB_DIST=… node tests/e2e/deep-shots.mjs [out-dir]
import { serve, launch, openApp } from './lib.mjs';
const [dir = 'target/e2e'] = process.argv.slice(2);
const server = await serve();
const browser = await launch();
for (const lang of ['en', 'sl']) {
  for (const [w, h] of [[390, 844], [1280, 800]]) {
    const { context, page, errors } = await openApp(browser, server.url, { viewport: { width: w, height: h }, locale: lang === 'en' ? 'en-GB' : 'sl-SI' });
    await page.locator('#language').selectOption(lang);
    await page.locator('#tab-deep').click();
    await page.locator('section.deep').waitFor();
    await page.locator('section.deep button.primary').click();
    await page.waitForFunction(() => +document.querySelector('section.deep').dataset.replay > 3000, null, { timeout: 60_000 });
    await page.screenshot({ path: `${dir}/deep-${lang}-${w}.png` });
    await page.screenshot({ path: `${dir}/deep-${lang}-${w}-full.png`, fullPage: true });
    await page.waitForFunction(() => document.querySelector('section.deep').dataset.status !== 'training', null, { timeout: 120_000 });
    await page.screenshot({ path: `${dir}/deep-${lang}-${w}-done-full.png`, fullPage: true });
    // The long page in pieces a person can look at.
    const height = await page.evaluate(() => document.documentElement.scrollHeight);
    for (let y = 0, i = 0; y < height; y += h, i++) {
      await page.screenshot({ path: `${dir}/deep-${lang}-${w}-done-${i}.png`, fullPage: true,
        clip: { x: 0, y, width: w, height: Math.min(h, height - y) } });
    }
    console.log(lang, w, 'errors:', errors);
    await context.close();
  }
}
await browser.close();
await server.close();
