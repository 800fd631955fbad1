// Shared helpers for the end-to-end tests: a static server for dist/ on
// loopback and Debian's Chromium driven by playwright-core.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { mkdir } from 'node:fs/promises';
import test from 'node:test';
import { chromium } from 'playwright-core';

export const ROOT = resolve(fileURLToPath(new URL('../..', import.meta.url)));
export const DIST = process.env.RL_LAB_DIST || join(ROOT, 'dist');
export const OUT = join(ROOT, 'target', 'e2e');

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.wasm': 'application/wasm',
  '.css': 'text/css', '.txt': 'text/plain; charset=utf-8', '.json': 'application/json', '.png': 'image/png',
  '.svg': 'image/svg+xml', '.webmanifest': 'application/manifest+json',
};

/** Serves `dir` on 127.0.0.1 at a free port; resolves to { url, close }. */
export async function serve(dir = DIST) {
  const server = createServer(async (req, res) => {
    try {
      const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      let file = normalize(join(dir, path));
      if (!file.startsWith(dir)) { res.writeHead(403).end(); return; }
      if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': TYPES[extname(file)] || 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}/`, close: () => new Promise((ok) => server.close(ok)) };
}

export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

/** Launches headless Chromium with the flags this machine needs. */
export function launch() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--disable-quic'],
  });
}

/**
 * Waits until the shown tab's view is there: every view but Plan is a module
 * of its own, fetched the first time its tab is opened, and until it has
 * arrived the tab shows a notice that it is loading (its panel says
 * `data-module="loading"`).
 */
export async function viewReady(page) {
  await page.waitForFunction(() => document.querySelector('[role=tabpanel]:not([data-module])') !== null);
  // The view's DOM can be there before its effects (its key listeners) have
  // run: yew finishes a big first render in later tasks. A frame and a task
  // after it, and the view is whole.
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => setTimeout(done, 0))));
}

/** Opens the app in a fresh context; collects console errors and page errors. */
export async function openApp(browser, url, { viewport = { width: 1280, height: 800 }, hash = '', locale, permissions } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1, locale, permissions });
  // The grid's first redraw after a moment t0 (for the speed budgets): a
  // later one (the live solve refining in the next frames) is not the
  // response to the event, so the stamp is caught as it is written.
  await context.addInitScript(() => {
    window.rlLabFirstDraw = (t0) => new Promise((resolve) => {
      const grid = document.querySelector('[role=grid]');
      const stamp = () => Number(grid?.dataset.drawnAt);
      if (!grid) { resolve(NaN); return; }
      // The parts of that redraw, read as its stamp is written: the canvas,
      // the overlay's writes, and the solving in the message before it.
      const done = () => {
        observer.disconnect(); clearTimeout(timer);
        const num = (el, k) => Number(el?.getAttribute(k) ?? NaN);
        window.rlLabLastParts = {
          canvas: num(grid.parentElement?.querySelector('canvas'), 'data-draw-ms'),
          overlay: num(grid, 'data-overlay-ms'),
          solve: num(document.querySelector('p.status[data-solve-ms]'), 'data-solve-ms'),
        };
        resolve(stamp());
      };
      const observer = new MutationObserver(() => { if (stamp() > t0) done(); });
      observer.observe(grid, { attributes: true, attributeFilter: ['data-drawn-at'] });
      const timer = setTimeout(done, 3000);
    });
  });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const t0 = Date.now();
  await page.goto(url + hash);
  await page.getByRole('grid').waitFor({ state: 'visible' });
  const loadMs = Date.now() - t0;
  return { context, page, errors, loadMs };
}

/** The data-utility of the cell at (row, col), 0-based. */
export async function utilityAt(page, row, col) {
  const v = await page.locator(`[role=gridcell][data-row="${row}"][data-col="${col}"]`).getAttribute('data-utility');
  return v === null ? null : Number(v);
}

/**
 * Every cell's data-utility as a map "r,c" -> number, once the live solve
 * has settled: after a change the page shows the warm answer first (from the
 * values shown before it, within the residual of the stopping rule) and, in
 * the next frames, the cold one a fresh load of the same parameters shows;
 * the exact comparisons here are with the cold answer. (Read at once, an
 * undo on a fast machine gave values 10⁻⁸ off the layout's own.)
 */
export async function allUtilities(page) {
  await settled(page);
  return page.$$eval('[role=gridcell][data-utility]', (cells) =>
    Object.fromEntries(cells.map((c) => [`${c.dataset.row},${c.dataset.col}`, Number(c.dataset.utility)])));
}

/**
 * Sets a range input's value and fires `input` as dragging does (one event a
 * frame: it waits for a frame boundary first); resolves after the app
 * re-rendered, with the milliseconds from the event to the grid's redraw
 * (its `data-drawn-at` stamp) and to the next task.
 */
export async function dragSlider(page, label, value) {
  return page.getByLabel(label, { exact: true }).evaluate(async (el, v) => {
    await new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));
    const t0 = performance.now();
    const drawn = window.rlLabFirstDraw(t0);
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    await new Promise((ok) => setTimeout(ok, 0));
    const task = performance.now() - t0;
    // The scheduler may finish the render after that task on a busy machine: the first stamp after t0.
    return { app: (await drawn) - t0, task, parts: window.rlLabLastParts };
  }, value);
}

/**
 * Starts the static server and the browser before a test file's tests and
 * stops them after; resolves nothing itself: read `env.server` and
 * `env.browser` inside the tests.
 */
export function useBrowser() {
  const env = { server: null, browser: null };
  test.before(async () => {
    await mkdir(OUT, { recursive: true });
    env.server = await serve();
    env.browser = await launch();
  });
  test.after(async () => {
    await env.browser?.close();
    await env.server?.close();
  });
  return env;
}

/** An n × n layout as a share-link fragment. */
export function bigLayoutFragment(n = 30, gamma = 0.9) {
  const rows = [];
  for (let r = 0; r < n; r++) {
    const row = [];
    for (let c = 0; c < n; c++) {
      if (r === 0 && c === n - 1) row.push('+1');
      else if (r === 1 && c === n - 1) row.push('-1');
      else if (r === n - 1 && c === 0) row.push('S');
      else if ((r * n + c) % 7 === 3 && r > 1) row.push('#');
      else row.push('.');
    }
    rows.push(row.join(' '));
  }
  const text = `name: Big ${n}x${n}\ngamma: ${gamma}\nnoise: 0.2\nliving_reward: -0.04\n${rows.join('\n')}\n`;
  return '#v1:' + encodeURIComponent(text).replace(/[!'()*]/g, (ch) => '%' + ch.charCodeAt(0).toString(16).toUpperCase());
}


/** The median of a list of numbers. */
export const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/**
 * Clicks the element (a button) as a person does, one click a frame, and
 * resolves with the milliseconds to the grid's redraw and to the next task.
 */
export async function clickAndTime(locator) {
  return locator.evaluate(async (el) => {
    await new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));
    const t0 = performance.now();
    const drawn = window.rlLabFirstDraw(t0);
    el.click();
    await new Promise((ok) => setTimeout(ok, 0));
    const task = performance.now() - t0;
    return { app: (await drawn) - t0, task, parts: window.rlLabLastParts };
  });
}

/**
 * A paint stroke with the pointer over `cells` ([row, col] pairs) of the
 * grid, one cell a frame; resolves with the milliseconds from each pointer
 * event to the grid's redraw (`times`) and the parts of each redraw (`parts`:
 * canvas, overlay and solve milliseconds).
 */
export async function strokeAndTime(page, cells) {
  return page.getByRole('grid').evaluate(async (grid, cells) => {
    const rows = Number(getComputedStyle(grid.parentElement).getPropertyValue('--rows'));
    const cols = Number(getComputedStyle(grid.parentElement).getPropertyValue('--cols'));
    const times = [];
    const parts = [];
    for (let k = 0; k < cells.length; k++) {
      await new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));
      const rect = grid.getBoundingClientRect();
      const [r, c] = cells[k];
      const at = { clientX: rect.left + (c + 0.5) * rect.width / cols, clientY: rect.top + (r + 0.5) * rect.height / rows };
      const t0 = performance.now();
      const drawn = window.rlLabFirstDraw(t0);
      grid.dispatchEvent(new PointerEvent(k === 0 ? 'pointerdown' : 'pointermove',
        { bubbles: true, cancelable: true, button: 0, buttons: 1, pointerType: 'mouse', ...at }));
      times.push((await drawn) - t0);
      parts.push(window.rlLabLastParts);
    }
    window.dispatchEvent(new PointerEvent('pointerup', { bubbles: true, button: 0, buttons: 0 }));
    return { times, parts };
  }, cells);
}

/** Waits until the live solve is no longer refining (no status says it is). */
export async function settled(page) {
  await page.waitForFunction(() => !document.querySelector('p.status[data-refining="true"]'), null, { timeout: 60_000 });
}

/**
 * The requests the page makes from now on that `name` names (it returns a
 * name for a URL, or nothing for one to leave out), in order.
 */
export function recordRequests(page, name) {
  const seen = [];
  page.on('request', (r) => {
    const n = name(r.url());
    if (n) seen.push(n);
  });
  return seen;
}
