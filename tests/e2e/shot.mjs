// Takes a screenshot of the built app: node tests/e2e/shot.mjs [out.png] [width] [height] [hash]
import { serve, launch, openApp } from './lib.mjs';
const [out = 'target/e2e/shot.png', w = '1280', h = '800', hash = ''] = process.argv.slice(2);
const server = await serve();
const browser = await launch();
const { page, errors } = await openApp(browser, server.url, { viewport: { width: +w, height: +h }, hash });
await page.waitForTimeout(200);
await page.screenshot({ path: out });
console.log('saved', out, 'errors:', errors);
await browser.close();
await server.close();
