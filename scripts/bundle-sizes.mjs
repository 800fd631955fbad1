// What the page's wasm is made of: the code section's function bodies summed
// by crate (and by module of rl_lab), raw and deflated, plus the data
// section. Reads a wasm that still has its name section:
//   scripts/bundle-sizes.sh            (builds one and runs this)
//   node scripts/bundle-sizes.mjs FILE.wasm [--depth N] [--top N]
// The deflated column compresses each group alone, so the groups do not add
// up to the whole file's gzipped size (shared strings compress together).
import { readFileSync } from 'node:fs';
import { deflateRawSync } from 'node:zlib';

const args = process.argv.slice(2);
const file = args.find((a) => !a.startsWith('--'));
const opt = (name, dflt) => { const i = args.indexOf(name); return i >= 0 ? Number(args[i + 1]) : dflt; };
const depth = opt('--depth', 1);
const top = opt('--top', 30);
if (!file) { console.error('usage: node scripts/bundle-sizes.mjs FILE.wasm [--depth N] [--top N]'); process.exit(2); }
const bytes = readFileSync(file);
if (bytes.readUInt32BE(0) !== 0x0061736d) { console.error(`${file}: not a wasm module`); process.exit(1); }

function leb(b, i) {
  let r = 0, s = 0, x;
  do { x = b[i++]; r += (x & 0x7f) * 2 ** s; s += 7; } while (x & 0x80);
  return [r, i];
}
const sections = [];
for (let i = 8; i < bytes.length;) {
  const id = bytes[i++]; const [size, at] = leb(bytes, i);
  sections.push({ id, at, size }); i = at + size;
}
let imports = 0; const bodies = []; const names = new Map(); let data = 0;
for (const { id, at, size } of sections) {
  const b = bytes.subarray(at, at + size);
  if (id === 2) { // imports: functions come first in the index space
    let [n, j] = leb(b, 0);
    for (let k = 0; k < n; k++) {
      for (let s = 0; s < 2; s++) { const [l, j2] = leb(b, j); j = j2 + l; }
      const kind = b[j++];
      if (kind === 0) { [, j] = leb(b, j); imports++; }
      else if (kind === 1) { j++; const [fl, j2] = leb(b, j); [, j] = leb(b, j2); if (fl & 1) [, j] = leb(b, j); }
      else if (kind === 2) { const [fl, j2] = leb(b, j); [, j] = leb(b, j2); if (fl & 1) [, j] = leb(b, j); }
      else if (kind === 3) j += 2;
    }
  } else if (id === 10) {
    let [n, j] = leb(b, 0);
    for (let k = 0; k < n; k++) { const [l, j2] = leb(b, j); bodies.push(b.subarray(j2, j2 + l)); j = j2 + l; }
  } else if (id === 11) data += size;
  else if (id === 0) {
    const [l, j0] = leb(b, 0);
    if (b.subarray(j0, j0 + l).toString() !== 'name') continue;
    for (let j = j0 + l; j < b.length;) {
      const sub = b[j++]; const [sl, j2] = leb(b, j); j = j2;
      if (sub === 1) {
        let [n, k] = leb(b, j);
        for (let m = 0; m < n; m++) {
          const [idx, k2] = leb(b, k); const [nl, k3] = leb(b, k2);
          names.set(idx, b.subarray(k3, k3 + nl).toString()); k = k3 + nl;
        }
      }
      j += sl;
    }
  }
}
if (names.size === 0) { console.error(`${file}: no name section (build with strip = false)`); process.exit(1); }

// The crate (and, for rl_lab, the module path to `depth`) of a mangled name.
function group(name) {
  if (name.startsWith('_ZN')) {
    const segs = [];
    for (let i = 3; i < name.length && name[i] !== 'E';) {
      const m = /^\d+/.exec(name.slice(i)); if (!m) break;
      const l = Number(m[0]); i += m[0].length; segs.push(name.slice(i, i + l)); i += l;
    }
    const full = segs.join('::').replace(/\$LT\$/g, '<').replace(/\$GT\$/g, '>').replace(/\.\./g, '::')
      .replace(/\$u20\$/g, ' ').replace(/\$C\$/g, ',').replace(/\$RF\$/g, '&').replace(/\$BP\$/g, '*').replace(/^_+/, '');
    const parts = full.replace(/^[<&*\s]+/, '').split(/::| as |</).filter(Boolean);
    if (parts[0] === 'rl_lab') return parts.slice(0, depth + 1).join('::');
    return parts[0] ?? full;
  }
  const v0 = /Cs[0-9A-Za-z]+_(\d+)/.exec(name);
  if (v0) return name.substr(v0.index + v0[0].length, Number(v0[1]));
  return name.split('(')[0].slice(0, 40);
}
const groups = new Map();
bodies.forEach((body, k) => {
  const g = group(names.get(k + imports) ?? '?');
  const e = groups.get(g) ?? { bytes: 0, parts: [] };
  e.bytes += body.length; e.parts.push(body); groups.set(g, e);
});
const code = bodies.reduce((s, b) => s + b.length, 0);
console.log(`${file}: code ${code} bytes in ${bodies.length} functions, data ${data} bytes`);
console.log('| group | bytes | share of code | deflated alone |');
console.log('|---|---:|---:|---:|');
for (const [g, e] of [...groups].sort((a, b) => b[1].bytes - a[1].bytes).slice(0, top)) {
  const deflated = deflateRawSync(Buffer.concat(e.parts), { level: 9 }).length;
  console.log(`| ${g} | ${e.bytes} | ${(100 * e.bytes / code).toFixed(1)} % | ${deflated} |`);
}
