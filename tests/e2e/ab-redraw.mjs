// Two builds of the page in turn, for a speed change whose effect is
// smaller than the host's drift (not a test: `node --test` skips it).
//
//   A=/tmp/dist-before B=dist N=30 ROUNDS=4 node tests/e2e/ab-redraw.mjs
//
// Each round loads the n × n big-grid layout at γ = 0.99 (as scale.test.mjs
// does) in build A and in build B, in turn (the order swapped every round),
// drags γ 21 times, one input a frame, and prints the medians of the
// redraws: the time from the input to the grid's redraw, and its canvas and
// overlay parts.
import { resolve } from 'node:path';
import { openApp, dragSlider, settled, bigLayoutFragment, median, serve, launch } from './lib.mjs';

const builds = { A: process.env.A && resolve(process.env.A), B: process.env.B && resolve(process.env.B) };
if (!builds.A || !builds.B) {
  console.error('usage: A=<dist dir> B=<dist dir> [N=30] [ROUNDS=4] node tests/e2e/ab-redraw.mjs');
  process.exit(2);
}
const n = Number(process.env.N || 30);
const rounds = Number(process.env.ROUNDS || 4);
const values = Array.from({ length: 21 }, (_, k) => { const p = (k + 1) % 8; return (0.99 - 0.01 * (p <= 4 ? p : 8 - p)).toFixed(2); });
const browser = await launch();
const servers = { A: await serve(builds.A), B: await serve(builds.B) };
const seen = { A: [], B: [] };
for (let round = 0; round < rounds; round++) {
  for (const side of round % 2 ? ['B', 'A'] : ['A', 'B']) {
    const { context, page, errors } = await openApp(browser, servers[side].url, { hash: bigLayoutFragment(n, 0.99) });
    await settled(page);
    const app = []; const canvas = []; const overlay = [];
    for (const v of values) {
      const t = await dragSlider(page, 'Discount γ', v);
      app.push(t.app); canvas.push(t.parts.canvas); overlay.push(t.parts.overlay);
    }
    const r = { app: median(app), canvas: median(canvas), overlay: median(overlay) };
    seen[side].push(r);
    console.log(`round ${round + 1} ${side} (${builds[side]}): slider input → redraw ${r.app.toFixed(1)} ms, canvas ${r.canvas.toFixed(1)} ms, overlay ${r.overlay.toFixed(1)} ms${errors.length ? `; errors: ${errors.join(' | ')}` : ''}`);
    await context.close();
  }
}
const range = (xs) => `${Math.min(...xs).toFixed(1)}–${Math.max(...xs).toFixed(1)}`;
for (const side of ['A', 'B']) {
  const s = seen[side];
  console.log(`${side} ${builds[side]} on ${n}x${n}, ${rounds} rounds of 21: redraw ${range(s.map((r) => r.app))} ms, canvas ${range(s.map((r) => r.canvas))} ms, overlay ${range(s.map((r) => r.overlay))} ms`);
}
await servers.A.close(); await servers.B.close(); await browser.close();
