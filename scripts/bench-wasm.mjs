// The wasm benchmark: runs the workloads of src/workloads.rs natively, in
// Node and in headless Chromium (both V8), compiled to wasm32 with the
// release profile (opt-level 3, LTO) and with the page's wasm-release profile
// (opt-level "s"), and prints one table with the wasm/native ratios.
// Usage (scripts/bench-wasm.sh builds the inputs):
//   node scripts/bench-wasm.mjs NATIVE_BIN release=A.wasm wasm-release=B.wasm [--filter TEXT] [--rounds N] [--no-chromium]
import { spawn, spawnSync } from "node:child_process";
import { readFileSync, mkdtempSync, rmSync, existsSync } from "node:fs";
import { createServer } from "node:http";
import { tmpdir, loadavg, cpus } from "node:os";
import { join } from "node:path";

const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";
const CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
  "--disable-component-update", "--disable-sync", "--no-first-run"];
const CHROMIUM_TIMEOUT_MS = 600_000;

const args = process.argv.slice(2);
const filterAt = args.indexOf("--filter");
const filter = filterAt >= 0 ? args.splice(filterAt, 2)[1] : "";
const noChromium = args.includes("--no-chromium");
const roundsAt = args.indexOf("--rounds");
// Every figure is the fastest over this many rounds of every workload (the
// rounds spread each column over time, so a burst of load elsewhere on the
// machine does not decide a row).
const ROUNDS = roundsAt >= 0 ? Number(args.splice(roundsAt, 2)[1]) : 3;
const [nativeBin, ...rest] = args.filter((a) => a !== "--no-chromium");
const variants = rest.map((a) => {
  const [profile, path] = a.split("=");
  return { profile, path };
});
const fail = (msg) => { console.error(`bench-wasm: ${msg}`); process.exit(1); };
if (!nativeBin || variants.length === 0) fail("usage: bench-wasm.mjs NATIVE_BIN PROFILE=FILE.wasm…");

const load = () => loadavg().map((x) => x.toFixed(2)).join(" ");
const loadBefore = load();

// 1. The workloads (from the native binary, which has the same list).
const list = spawnSync(nativeBin, ["--list"], { encoding: "utf8" });
if (list.status !== 0) fail(`the native binary failed: ${list.stderr}`);
const workloads = list.stdout.trim().split("\n").map((l) => JSON.parse(l))
  .filter((w) => w.name.includes(filter));

// The imports a module needs: the clock, and stubs for the wasm-bindgen
// placeholders the crate's web dependencies leave in (never called).
function imports(module, now) {
  const out = {};
  for (const imp of WebAssembly.Module.imports(module)) {
    out[imp.module] ??= {};
    if (imp.kind === "function") {
      out[imp.module][imp.name] = () => { throw new Error(`unexpected call to ${imp.module}.${imp.name}`); };
    }
  }
  out.bench = { now_ms: now };
  return out;
}

// 2. Native and Node, one workload after the other in each round (so that a
// burst of load on the machine hits the columns of a row alike).
const instances = variants.map((v) => {
  const module = new WebAssembly.Module(readFileSync(v.path));
  return { key: `node ${v.profile}`, exports: new WebAssembly.Instance(module, imports(module, () => performance.now())).exports };
});
// The wasm builds must compute the same bits as the native one (the sweep's
// SIMD pairs, the portable trigonometry, the seeded learner), and their
// sweep the same bits as their per-state backup on random layouts.
for (const { key, exports } of instances) {
  const mismatches = exports.sweep_self_check();
  if (mismatches !== 0) fail(`${key}: the sweep differs from the per-state backup in ${mismatches} states`);
}
for (const w of workloads) {
  for (const { key, exports } of instances) {
    const got = BigInt.asUintN(64, exports.fingerprint(w.index)).toString();
    if (got !== w.fingerprint) fail(`${key} computes other bits than native for ${w.name} (${got} vs ${w.fingerprint})`);
  }
}
process.stderr.write(`fingerprints agree (${workloads.length} workloads × ${instances.length} builds)… `);
const results = {}; // column -> index -> fastest ns per iteration
for (const { key, exports } of instances) {
  results[key] = {};
  if (exports.workload_count() !== list.stdout.trim().split("\n").length) fail("native and wasm list different workloads");
}
for (let round = 1; round <= ROUNDS; round++) {
  process.stderr.write(`\nround ${round}/${ROUNDS}: native and node… `);
  for (const w of workloads) {
    const run = spawnSync(nativeBin, [`#${w.index}`], { encoding: "utf8" });
    if (run.status !== 0) fail(`the native run failed: ${run.stderr}`);
    w.ns = Math.min(w.ns ?? Infinity, JSON.parse(run.stdout).min_ns);
    if (w.unit === "cells") {
      // The sweep as compiled for the baseline CPU too (SSE2: two lanes, as simd128).
      const base = spawnSync(nativeBin, ["--baseline-cpu", `#${w.index}`], { encoding: "utf8" });
      if (base.status !== 0) fail(`the native baseline run failed: ${base.stderr}`);
      w.baseNs = Math.min(w.baseNs ?? Infinity, JSON.parse(base.stdout).min_ns);
    }
    for (const { key, exports } of instances) {
      exports.measure_workload(w.index);
      results[key][w.index] = Math.min(results[key][w.index] ?? Infinity, exports.last_min_ns());
    }
  }
}

// 3. Chromium: a page served from this process measures every variant and
// posts its figures back.
const PAGE = `<!DOCTYPE html><meta charset="utf-8"><title>bench-wasm</title><script type="module">
const variants = ${JSON.stringify(variants.map((v) => v.profile))};
const indices = ${JSON.stringify(workloads.map((w) => w.index))};
const fingerprints = ${JSON.stringify(Object.fromEntries(workloads.map((w) => [w.index, w.fingerprint])))};
const out = {};
try {
  for (const profile of variants) {
    const module = await WebAssembly.compileStreaming(fetch("/" + profile + ".wasm"));
    const imp = {};
    for (const i of WebAssembly.Module.imports(module)) {
      imp[i.module] ??= {};
      if (i.kind === "function") imp[i.module][i.name] = () => { throw new Error("unexpected " + i.name); };
    }
    imp.bench = { now_ms: () => performance.now() };
    const { exports } = await WebAssembly.instantiate(module, imp);
    out[profile] = {};
    const mismatches = exports.sweep_self_check();
    if (mismatches !== 0) throw new Error(profile + ": the sweep differs from the per-state backup in " + mismatches + " states");
    for (const i of indices) {
      const got = BigInt.asUintN(64, exports.fingerprint(i)).toString();
      if (got !== fingerprints[i]) throw new Error(profile + " computes other bits than native for workload " + i);
    }
    for (let round = 0; round < ${ROUNDS}; round++) {
      for (const i of indices) {
        exports.measure_workload(i);
        out[profile][i] = Math.min(out[profile][i] ?? Infinity, exports.last_min_ns());
      }
    }
  }
  await fetch("/result", { method: "POST", body: JSON.stringify({ ok: true, out, ua: navigator.userAgent }) });
} catch (e) {
  await fetch("/result", { method: "POST", body: JSON.stringify({ ok: false, error: String(e) }) });
}
</script>`;

async function chromium() {
  if (noChromium) return "skipped (--no-chromium)";
  if (!existsSync(CHROMIUM)) return `skipped (${CHROMIUM} not found)`;
  process.stderr.write("\nchromium… ");
  let finish;
  const done = new Promise((resolve) => { finish = resolve; });
  const server = createServer((req, res) => {
    const wasm = variants.find((v) => req.url === `/${v.profile}.wasm`);
    if (req.url === "/") {
      res.writeHead(200, { "content-type": "text/html" }).end(PAGE);
    } else if (wasm) {
      res.writeHead(200, { "content-type": "application/wasm" }).end(readFileSync(wasm.path));
    } else if (req.url === "/result" && req.method === "POST") {
      let body = "";
      req.on("data", (c) => { body += c; });
      req.on("end", () => { res.end("ok"); finish(JSON.parse(body)); });
    } else {
      res.writeHead(404).end();
    }
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  const profileDir = mkdtempSync(join(tmpdir(), "bench-wasm-chromium-"));
  const browser = spawn(CHROMIUM, [...CHROMIUM_FLAGS, `--user-data-dir=${profileDir}`,
    `http://127.0.0.1:${server.address().port}/`], { stdio: "ignore" });
  const timer = setTimeout(() => finish({ ok: false, error: "timed out" }), CHROMIUM_TIMEOUT_MS);
  browser.on("exit", (code) => finish({ ok: false, error: `chromium exited with ${code}` }));
  const result = await done;
  clearTimeout(timer);
  browser.removeAllListeners("exit");
  browser.kill();
  server.close();
  await new Promise((r) => setTimeout(r, 200));
  rmSync(profileDir, { recursive: true, force: true });
  if (!result.ok) return `failed: ${result.error}`;
  for (const [profile, figures] of Object.entries(result.out)) results[`chromium ${profile}`] = figures;
  return result.ua.match(/Chrome\/[\d.]+/)?.[0] ?? result.ua;
}
const chromiumStatus = await chromium();
process.stderr.write("done\n\n");

// 4. The table: time per iteration (sweeps) or throughput (the rest), and
// wasm time / native time.
const columns = Object.keys(results);
const fmt = (w, ns) => {
  if (!Number.isFinite(ns)) return "—";
  if (w.unit === "cells") return `${(ns / 1e6).toPrecision(3)} ms`;
  const perSecond = (w.elements / ns) * 1e9;
  if (perSecond < 1e6) return `${(perSecond / 1e3).toPrecision(3)} k/s`;
  return `${(perSecond / 1e6).toPrecision(3)} M/s`;
};
// The sweeps' × is against native code of the same vector width (the
// baseline build's SSE2, two lanes like simd128); against the AVX2 path
// natives take when the CPU has it, in a line below the table.
const reference = (w) => w.baseNs ?? w.ns;
const header = ["workload", "native", "native, baseline CPU", ...columns.flatMap((c) => [c, "×"])];
const rows = workloads.map((w) => [
  w.name + (w.unit === "cells" ? "" : ` (${w.unit})`),
  fmt(w, w.ns),
  w.baseNs === undefined ? "same" : fmt(w, w.baseNs),
  ...columns.flatMap((c) => [fmt(w, results[c][w.index]), (results[c][w.index] / reference(w)).toFixed(2)]),
]);
const sweeps = workloads.filter((w) => w.baseNs !== undefined);
const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
const line = (cells) => "| " + cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join(" | ") + " |";
console.log(`CPU: ${cpus()[0].model} × ${cpus().length}; Node ${process.version}; Chromium: ${chromiumStatus}`);
console.log(`The fastest batch (≥ 25 ms, after 250 ms of warm-up) of 11 per round, over ${ROUNDS} rounds: the figure least`);
console.log("disturbed by other load on the machine. Sweeps in ms per sweep, the rest in millions (M/s) or thousands (k/s) per second;");
console.log("× = wasm time / native time (for the sweeps: native on the baseline CPU, SSE2 on x86-64, the vector width of simd128;");
console.log("\"native\" sweeps use AVX2 where the CPU has it). release = opt-level 3 + LTO; wasm-release = the page's opt-level \"s\".");
console.log(line(header));
console.log("|" + widths.map((w, i) => (i === 0 ? "-".repeat(w + 2) : "-".repeat(w + 1) + ":")).join("|") + "|");
for (const r of rows) console.log(line(r));
for (const c of columns) {
  const ratios = sweeps.map((w) => results[c][w.index] / w.ns).filter(Number.isFinite);
  if (ratios.length > 0) {
    console.log(`${c}: sweeps ${Math.min(...ratios).toFixed(2)}–${Math.max(...ratios).toFixed(2)} × the native sweep with the CPU's widest vectors`);
  }
}
console.log(`load average before: ${loadBefore}; after: ${load()}`);
