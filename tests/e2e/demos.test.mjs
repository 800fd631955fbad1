// End-to-end: the Demonstrations view — a student demonstrates paths with the
// arrow keys, behaviour cloning fails where it was never shown, inverse RL
// recovers a reward whose policy works everywhere; files, links, budgets.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { openApp, ROOT, OUT, useBrowser } from './lib.mjs';

const CLI = process.env.RL_LAB_CLI || join(ROOT, 'target', 'release', 'rl-lab');
const env = useBrowser();
const GOAL = '2,4';
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/** The irl-goal-pit preset as cells: grid[r][c] is '.', '#', 'S' or a number. */
async function goalPit() {
  const text = await readFile(join(ROOT, 'static', 'layouts', 'irl-goal-pit.txt'), 'utf8');
  return text.split('\n').filter((l) => l.trim() && !l.startsWith(';') && !/^\w+:/.test(l)).map((l) => l.trim().split(/\s+/));
}

/** Follows `policy` ("r,c" -> action) noise-free from `from`; the terminal reached or null. */
function follow(grid, policy, from) {
  let [r, c] = from;
  for (let k = 0; k < grid.length * grid[0].length; k++) {
    if (/^[+-]?\d/.test(grid[r][c])) return `${r},${c}`;
    const a = policy[`${r},${c}`];
    const [dr, dc] = { up: [-1, 0], right: [0, 1], down: [1, 0], left: [0, -1] }[a] || [0, 0];
    if (!a) return null;
    const [nr, nc] = [r + dr, c + dc];
    if (nr >= 0 && nc >= 0 && nr < grid.length && nc < grid[0].length && grid[nr][nc] !== '#') [r, c] = [nr, nc];
  }
  return null;
}

/** Every cell's data attributes of one board: "r,c" -> dataset. */
async function boardCells(page, board) {
  return page.locator(`${board} [role=gridcell]`).evaluateAll((cells) => Object.fromEntries(
    cells.map((c) => [`${c.dataset.row},${c.dataset.col}`, { ...c.dataset, label: c.getAttribute('aria-label') }])));
}

async function openDemos(page) {
  await page.getByRole('tab', { name: 'Demonstrations' }).click();
  await page.getByRole('region', { name: 'Learning from demonstrations' }).waitFor();
}

async function openGoalPit(page) {
  await openDemos(page);
  await page.getByRole('button', { name: /Open the inverse-RL layout/ }).click();
  await page.getByRole('grid', { name: /^Goal and pit \(inverse RL\): the demonstrated paths/ }).waitFor();
}

const view = (page) => page.locator('section.demos');
const data = async (page, name) => view(page).getAttribute(`data-${name}`);

/** Presses `key` and waits until the view has taken the move. */
async function press(page, key) {
  const before = Number(await data(page, 'moves'));
  const demos = Number(await data(page, 'demonstrations'));
  await page.keyboard.press(key);
  await page.waitForFunction(([m, d]) => {
    const el = document.querySelector('section.demos');
    return Number(el.dataset.moves) !== m || Number(el.dataset.demonstrations) !== d;
  }, [before, demos]);
}

/** The direction of a shortest noise-free path from `from` to the goal (breadth-first over open cells). */
function towardsGoal(grid, from) {
  const key = (r, c) => `${r},${c}`;
  const moves = [['ArrowUp', -1, 0], ['ArrowRight', 0, 1], ['ArrowDown', 1, 0], ['ArrowLeft', 0, -1]];
  const first = new Map([[key(...from), null]]);
  const queue = [from];
  while (queue.length) {
    const [r, c] = queue.shift();
    if (key(r, c) === GOAL) {
      let k = key(r, c);
      while (first.get(k)?.from && first.get(k).from !== key(...from)) k = first.get(k).from;
      return first.get(k).key;
    }
    if (/^[+-]?\d/.test(grid[r][c])) continue;
    for (const [name, dr, dc] of moves) {
      const [nr, nc] = [r + dr, c + dc];
      if (nr < 0 || nc < 0 || nr >= grid.length || nc >= grid[0].length || grid[nr][nc] === '#' || first.has(key(nr, nc))) continue;
      first.set(key(nr, nc), { from: key(r, c), key: name });
      queue.push([nr, nc]);
    }
  }
  return null;
}

/** A student walks from the start to the goal door (2, 4) the shortest way, under the noise, until it is stored. */
async function demonstrate(page, grid, start) {
  await page.locator(`.demos-paths [role=gridcell][data-row="${start[0]}"][data-col="${start[1]}"]`).click();
  assert.equal(await data(page, 'start'), start.join(','));
  const before = Number(await data(page, 'demonstrations'));
  for (let k = 0; k < 100; k++) {
    const at = (await data(page, 'agent')).split(',').map(Number);
    await press(page, towardsGoal(grid, at));
    if (Number(await data(page, 'demonstrations')) > before) return;
  }
  assert.fail(`no demonstration stored from ${start}`);
}

async function waitIdle(page, timeout = 30_000) {
  await page.locator('.demos-irl-controls[data-running="false"]').waitFor({ timeout });
  await page.locator('section.demos[data-busy="false"]').waitFor({ timeout });
}

test('a student demonstrates from the left room: the clone has no arrow in the right room, inverse RL finds the goal from it', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1920, height: 1080 } });
  await openGoalPit(page);
  const grid = await goalPit();
  for (const start of [[4, 0], [0, 0], [0, 3]]) await demonstrate(page, grid, start);
  assert.equal(await data(page, 'demonstrations'), '3');
  assert.match(await page.locator('.demos-summary').innerText(), /^3 demonstrations, \d+ steps; \d+ of 37 open cells demonstrated\.$/);
  // Every path ends at the goal door, drawn with its counts.
  const paths = await boardCells(page, '.demos-paths');
  assert.equal(paths[GOAL].visits, '3');
  // Behaviour cloning: arrows where the demonstrations passed, none in the right room.
  const bc = await boardCells(page, '.demos-bc');
  let right = 0;
  for (const [key, d] of Object.entries(bc)) {
    const [r, c] = key.split(',').map(Number);
    if (c > 4 && grid[r][c] === '.') {
      assert.equal(d.policy, '', `the clone has an arrow at ${key}`);
      assert.equal(d.seen, 'false');
      assert.match(d.label, /no demonstration here$/);
      right++;
    }
  }
  assert.equal(right, 19, 'every open cell of the right room checked');
  assert.equal(bc['4,0'].seen, 'true');
  assert.match(bc['4,0'].label, /demonstrated step.*the clone goes up/);
  // Inverse RL to convergence.
  await page.getByRole('button', { name: 'Run to convergence' }).click();
  await page.locator('.demos-irl-controls[data-progress="converged"]').waitFor({ timeout: 30_000 });
  await waitIdle(page);
  const plan = await boardCells(page, '.demos-plan');
  const reward = Object.fromEntries(Object.entries(plan).filter(([, d]) => d.rewardNormalised !== undefined && grid[d.row][d.col] !== '#')
    .map(([k, d]) => [k, Number(d.rewardNormalised)]));
  assert.equal(reward[GOAL], 1, 'the inferred reward is highest at the goal');
  for (const [k, v] of Object.entries(reward)) if (k !== GOAL) assert.ok(v < 1, `R̂ at ${k} = ${v}`);
  const policy = Object.fromEntries(Object.entries(plan).map(([k, d]) => [k, d.policy]));
  for (let r = 0; r < grid.length; r++) {
    for (let c = 5; c < grid[0].length; c++) {
      if (grid[r][c] !== '.') continue;
      assert.equal(follow(grid, policy, [r, c]), GOAL, `π̂ from ${r},${c} reaches the goal`);
    }
  }
  const irl = page.locator('.demos-irl-controls');
  const value = Number(await irl.getAttribute('data-value'));
  const optimal = Number(await irl.getAttribute('data-optimal'));
  assert.ok(value <= optimal + 1e-9 && optimal - value < 0.05, `U^π̂(start) = ${value}, U* = ${optimal}`);
  assert.match(await page.locator('.demos-value').innerText(), /U\^π̂ = .*U\* = /);
  // The command line reproduces the page: the student's demonstrations, saved and given to
  // `rl-lab irl`, give the π̂, π_BC (with its ties) and R̂ the boards show.
  assert.ok(existsSync(CLI), `the CLI comparison needs ${CLI} (cargo build --release --bin rl-lab)`);
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save (JSON)' }).click()]);
  const saved = join(OUT, 'student-demonstrations.json');
  await download.saveAs(saved);
  assert.equal(JSON.parse(await readFile(saved, 'utf8')).demonstrations.length, 3);
  const cli = JSON.parse(execFileSync(CLI, ['irl', '--preset', 'irl-goal-pit', '--demos', saved, '--format', 'json'], { encoding: 'utf8' }));
  assert.equal(cli.demonstrations, 3);
  assert.equal(cli.progress, 'converged');
  assert.equal(cli.iterations, Number(await irl.getAttribute('data-iterations')), 'as many iterations as the page');
  let compared = 0;
  for (let r = 0; r < grid.length; r++) {
    for (let c = 0; c < grid[0].length; c++) {
      const key = `${r},${c}`;
      if (grid[r][c] === '#') {
        assert.equal(cli.reward[r][c], null, `R̂ at the wall ${key}`);
        continue;
      }
      assert.equal(cli.policy[r][c] ?? '', plan[key].policy, `π̂ at ${key}`);
      assert.equal(cli.bc_policy[r][c] ?? '', bc[key].policy, `π_BC at ${key}`);
      assert.equal(cli.bc_ties[r][c].join(' '), bc[key].ties, `π_BC's ties at ${key}`);
      const page_r = Number(plan[key].reward);
      assert.ok(Math.abs(cli.reward[r][c] - page_r) <= 1e-9 * Math.max(1, Math.abs(page_r)),
        `R̂ at ${key}: CLI ${cli.reward[r][c]}, page ${page_r}`);
      compared++;
    }
  }
  assert.equal(compared, 39, 'every open cell and terminal compared');
  // Move the start into the right room and run both (noise-free, so π̂'s path is sure): the
  // clone is lost at once, π̂ reaches the goal.
  await page.getByLabel(/^Moves follow the layout's noise/).uncheck();
  await page.locator('.demos-bc [role=gridcell][data-row="3"][data-col="7"]').click();
  await page.getByRole('button', { name: 'Run the clone and π̂ from the start' }).click();
  await page.locator('.demos-walk-controls[data-walking="false"][data-planned-end="terminal 2,4"]').waitFor({ timeout: 20_000 });
  assert.equal(await page.locator('.demos-walk-controls').getAttribute('data-clone-end'), 'unseen 3,7');
  assert.match(await page.locator('.demos-clone-status').innerText(), /lost at row 3, col 7 after 0 steps: no demonstration here/);
  assert.match(await page.locator('.demos-planned-status').innerText(), /π̂ reached the terminal \+1 at row 2, col 4/);
  // The visitation maps and the learning curve are there.
  for (const name of ['Expert μ̃(s)', 'Learner μ(s)', 'Difference μ̃(s) − μ(s)']) {
    await page.getByRole('region', { name, exact: true }).getByRole('grid').waitFor();
  }
  const iterations = Number(await irl.getAttribute('data-iterations'));
  await page.locator(`.demos-chart[data-drawn-points="${iterations}"]`).waitFor();
  await page.waitForTimeout(150);
  // On a wide screen the clone, π̂ and the truth sit side by side in one row.
  const boxes = [];
  for (const board of ['.demos-bc', '.demos-plan', '.demos-truth']) boxes.push(await page.locator(`${board} .grid-box`).boundingBox());
  for (let k = 1; k < 3; k++) {
    assert.ok(Math.abs(boxes[k].y - boxes[0].y) < 2, `board ${k + 1} at y = ${boxes[k].y}, the first at ${boxes[0].y}`);
    assert.ok(boxes[k].x >= boxes[k - 1].x + boxes[k - 1].width, `board ${k + 1} starts right of board ${k}`);
  }
  assert.ok(boxes[2].x + boxes[2].width <= 1920, 'the third board fits the screen');
  await page.screenshot({ path: join(OUT, 'demos-1920x1080.png') });
  await page.screenshot({ path: join(OUT, 'demos-1920x1080-full.png'), fullPage: true });
  for (const [w, h] of [[1024, 768], [390, 844]]) {
    await page.setViewportSize({ width: w, height: h });
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(OUT, `demos-${w}x${h}.png`), fullPage: true });
  }
  // In Slovenian and German, too: no message id is left untranslated.
  for (const [code, tab] of [['sl', 'Demonstracije'], ['de', 'Demonstrationen']]) {
    await page.locator('#language').selectOption(code);
    await page.getByRole('tab', { name: tab }).waitFor();
    const text = await view(page).innerText();
    assert.doesNotMatch(text, /demos-[a-z]/, `${code}: an untranslated id`);
  }
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.waitForTimeout(200);
  await page.screenshot({ path: join(OUT, 'demos-sl-de-1920x1080.png') });
  await page.locator('#language').selectOption('en');
  assert.deepEqual(errors, []);
  await context.close();
});

/** Clicks cell (r, c) of the paths board and waits until the view has taken it. */
async function clickCell(page, r, c) {
  const before = [await data(page, 'moves'), await data(page, 'demonstrations'), await data(page, 'recording')];
  await page.locator(`.demos-paths [role=gridcell][data-row="${r}"][data-col="${c}"]`).click();
  await page.waitForFunction((b) => {
    const el = document.querySelector('section.demos');
    return el.dataset.moves !== b[0] || el.dataset.demonstrations !== b[1] || el.dataset.recording !== b[2];
  }, before);
}

test('clicking a path records it cell by cell: a far cell is refused, the goal or "End the path here" stores it', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openGoalPit(page);
  await page.getByLabel('clicks along a path (noise-free)').check();
  await page.getByText(/^Click an open cell to start a path there/).waitFor();
  // From the start along the bottom of the left room, up and through the door: stored at the goal.
  const first = [[4, 0], [3, 0], [2, 0], [2, 1], [2, 2], [2, 3]];
  await clickCell(page, ...first[0]);
  assert.equal(await data(page, 'recording'), 'true');
  assert.equal(await data(page, 'agent'), '4,0');
  for (const [r, c] of first.slice(1)) {
    await clickCell(page, r, c);
    assert.equal(await data(page, 'agent'), `${r},${c}`);
  }
  assert.equal(await data(page, 'moves'), '5');
  await clickCell(page, 2, 4);
  assert.equal(await data(page, 'recording'), 'false', 'the goal ends the path');
  assert.equal(await data(page, 'demonstrations'), '1');
  assert.equal(await data(page, 'steps'), '6');
  // A second path in the top left: a cell two moves away is refused, Backspace takes a move back,
  // and "End the path here" stores it where it is.
  await clickCell(page, 0, 0);
  await clickCell(page, 0, 1);
  await page.locator('.demos-paths [role=gridcell][data-row="2"][data-col="1"]').click();
  await page.getByRole('alert').filter({ hasText: 'row 2, col 1 is not next to the agent at row 0, col 1: click a neighbouring open cell.' }).waitFor();
  assert.equal(await data(page, 'moves'), '7', 'the far click moved nothing (6 stored steps and 1 of this path)');
  assert.equal(await data(page, 'agent'), '0,1');
  await clickCell(page, 1, 1);
  assert.equal(await data(page, 'agent'), '1,1');
  await press(page, 'Backspace');
  assert.equal(await data(page, 'agent'), '0,1');
  await clickCell(page, 1, 1);
  await page.getByRole('button', { name: 'End the path here' }).click();
  await page.locator('section.demos[data-demonstrations="2"][data-recording="false"]').waitFor();
  assert.equal(await data(page, 'steps'), '8');
  assert.equal(await page.locator('.demos-summary').innerText(), '2 demonstrations, 8 steps; 8 of 37 open cells demonstrated.');
  // The counts on the paths board, the clone's arrows.
  const paths = await boardCells(page, '.demos-paths');
  for (const [key, visits, steps] of [['4,0', 1, 1], ['2,3', 1, 1], ['2,4', 1, 0], ['0,1', 1, 1], ['1,1', 1, 0], ['0,2', 0, 0]]) {
    assert.equal(paths[key].visits, String(visits), `visits at ${key}`);
    assert.equal(paths[key].steps, String(steps), `steps at ${key}`);
  }
  const bc = await boardCells(page, '.demos-bc');
  assert.deepEqual(['4,0', '2,0', '2,3', '0,0', '0,1', '1,1'].map((k) => bc[k].policy), ['up', 'right', 'right', 'right', 'down', '']);
  // The file holds exactly the two clicked paths, the second ending where it was stopped.
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save (JSON)' }).click()]);
  const file = join(OUT, 'clicked-demonstrations.json');
  await download.saveAs(file);
  const step = (row, col, action) => (action ? { row, col, action } : { row, col });
  assert.deepEqual(JSON.parse(await readFile(file, 'utf8')), {
    demonstrations: [
      [step(4, 0, 'up'), step(3, 0, 'up'), step(2, 0, 'right'), step(2, 1, 'right'), step(2, 2, 'right'), step(2, 3, 'right'), step(2, 4)],
      [step(0, 0, 'right'), step(0, 1, 'down'), step(1, 1)],
    ],
  });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the demonstrations file downloads, matches the command line, uploads back; a bad file is refused with its place', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openGoalPit(page);
  await page.getByRole('button', { name: 'Generate', exact: true }).click();
  assert.equal(await data(page, 'demonstrations'), '5');
  const before = await boardCells(page, '.demos-paths');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save (JSON)' }).click()]);
  assert.equal(download.suggestedFilename(), 'demonstrations.json');
  const file = join(OUT, 'demonstrations.json');
  await download.saveAs(file);
  const text = await readFile(file, 'utf8');
  const parsed = JSON.parse(text);
  assert.equal(parsed.demonstrations.length, 5);
  assert.deepEqual(parsed.demonstrations[0][0], { row: 4, col: 0, action: parsed.demonstrations[0][0].action });
  // The command line makes the same file from the same settings.
  if (existsSync(CLI)) {
    const cli = execFileSync(CLI, ['demos', '--preset', 'irl-goal-pit', '--starts', '(1,1)', '--episodes', '5', '--seed', '0'], { encoding: 'utf8' });
    assert.equal(text, cli, 'the browser and `rl-lab demos` agree');
  } else {
    console.log(`# skipped the CLI comparison: no ${CLI}`);
  }
  await page.getByRole('button', { name: 'Clear all' }).click();
  assert.equal(await data(page, 'demonstrations'), '0');
  await page.getByLabel('Load a demonstrations file').setInputFiles(file);
  await page.locator('section.demos[data-demonstrations="5"]').waitFor();
  assert.deepEqual(await boardCells(page, '.demos-paths'), before, 'the same paths again');
  await page.getByRole('status').filter({ hasText: 'Loaded 5 demonstrations from demonstrations.json.' }).waitFor();
  // A file whose second trajectory walks into a wall: a located error, nothing lost.
  const bad = join(OUT, 'bad-demonstrations.json');
  await writeFile(bad, '{"demonstrations": [[{"row": 4, "col": 0, "action": "up"}, {"row": 3, "col": 0}],\n'
    + '[{"row": 2, "col": 3, "action": "down"}, {"row": 3, "col": 3, "action": "right"}, {"row": 3, "col": 4}]]}\n');
  await page.getByLabel('Load a demonstrations file').setInputFiles(bad);
  const alert = page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.innerText(), /Could not load bad-demonstrations\.json: trajectory 2, step 3: row 3, col 4 is a wall\. The demonstrations are as they were\./);
  assert.equal(await data(page, 'demonstrations'), '5');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the share link carries the demonstrations into a fresh browser', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await openGoalPit(page);
  await page.getByLabel('Noisy expert: ε (a random action with probability ε), exact value').fill('0.3');
  await page.getByLabel('Noisy expert: ε (a random action with probability ε), exact value').press('Enter');
  await page.getByLabel('Start cells (row,col; row,col — 0-based, row 0 at the top)').fill('4,0; 0,0; 3,3');
  await page.getByLabel('Start cells (row,col; row,col — 0-based, row 0 at the top)').press('Enter');
  await page.getByRole('button', { name: 'Generate', exact: true }).click();
  await demonstrate(page, await goalPit(), [0, 1]);
  assert.equal(await data(page, 'demonstrations'), '16');
  const want = await boardCells(page, '.demos-paths');
  await page.getByRole('button', { name: 'Copy link' }).click();
  const link = await page.getByLabel('Share link').inputValue();
  assert.match(link, /#v2:.*;tab=demos;demos=4\.0-.*;check=\d+\.[0-9a-f]{8};lang=en$/);
  await context.close();
  const fresh = await env.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const p2 = await fresh.newPage();
  const errs2 = [];
  p2.on('pageerror', (e) => errs2.push(String(e)));
  p2.on('console', (m) => { if (m.type() === 'error') errs2.push(m.text()); });
  await p2.goto(link);
  // The link opens the Demonstrations tab on the same layout with the same demonstrations.
  await p2.locator('section.demos[data-demonstrations="16"]').waitFor();
  assert.equal(await p2.getByRole('tab', { name: 'Demonstrations' }).getAttribute('aria-selected'), 'true');
  assert.deepEqual(await boardCells(p2, '.demos-paths'), want);
  await p2.getByRole('status').filter({ hasText: 'Opened 16 demonstrations from the link.' }).waitFor();
  // A changed link fails its check: a message, no demonstrations.
  const p3 = await fresh.newPage();
  p3.on('console', (m) => { if (m.type() === 'error') errs2.push(m.text()); });
  await p3.goto(link.replace(/;demos=4\.0-/, ';demos=4.0-X'));
  await p3.getByRole('alert').filter({ hasText: /Could not read the link's demonstrations: the link is damaged/ }).waitFor();
  assert.equal(await p3.locator('section.demos').getAttribute('data-demonstrations'), '0');
  assert.deepEqual(errors.concat(errs2), []);
  await fresh.close();
});

test("the lecturer's arrows from the Plan view are demonstrated", async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  // Plan view, AIMA 4 × 3: evaluate my arrows; one click turns the start's arrow from up to right.
  await page.getByLabel('Algorithm').selectOption('evaluate-custom');
  await page.locator('[role=gridcell][data-row="2"][data-col="0"]').click();
  assert.equal(await page.locator('[role=gridcell][data-row="2"][data-col="0"]').getAttribute('data-policy'), 'right');
  await openDemos(page);
  await page.getByLabel('Expert', { exact: true }).selectOption('lecturer');
  await page.getByLabel(/^Moves follow the layout's noise/).uncheck();
  const episodes = page.getByLabel('Demonstrations per start cell');
  await episodes.fill('1');
  await episodes.press('Enter');
  await page.getByRole('button', { name: 'Generate', exact: true }).click();
  await page.locator('section.demos[data-demonstrations="1"]').waitFor();
  const bc = await boardCells(page, '.demos-bc');
  assert.equal(bc['2,0'].policy, 'right', 'the demonstration follows the lecturer\'s arrow');
  assert.equal(bc['2,1'].seen, 'true');
  assert.deepEqual(errors, []);
  await context.close();
});

/** The inverse-RL benchmark's n × n layout (benches/irl.rs) as a link fragment. */
function benchFragment(n) {
  const rows = [];
  for (let r = 0; r < n; r++) {
    const row = [];
    for (let c = 0; c < n; c++) {
      const i = r * n + c;
      if (r === 0 && c === n - 1) row.push('+1');
      else if (r === 1 && c === n - 1) row.push('-1');
      else if (i % 7 === 3 && r > 1) row.push('#');
      else row.push('.');
    }
    rows.push(row.join(' '));
  }
  const text = `name: IRL ${n}x${n}\ngamma: 0.9\nnoise: 0.2\nliving_reward: -0.04\n${rows.join('\n')}\n`;
  return '#v1:' + encodeURIComponent(text).replace(/[!'()*]/g, (ch) => '%' + ch.charCodeAt(0).toString(16).toUpperCase());
}

/** The benchmark's start cells: along the bottom row, then the left column, open ones, every second, ten. */
function benchStarts(n) {
  const open = (r, c) => !((r * n + c) % 7 === 3 && r > 1) && !(c === n - 1 && r < 2);
  const cells = [];
  for (let k = 0; k < n; k++) cells.push([n - 1, k]);
  for (let k = 0; k < n; k++) cells.push([k, 0]);
  return cells.filter(([r, c]) => open(r, c)).filter((_, i) => i % 2 === 0).slice(0, 10).map(([r, c]) => `${r},${c}`).join('; ');
}

/** Generates the benchmark's demonstrations (two from each start cell); resolves to how many. */
async function generateBench(page, n) {
  const list = benchStarts(n);
  const starts = page.getByLabel('Start cells (row,col; row,col — 0-based, row 0 at the top)');
  await starts.fill(list);
  await starts.press('Enter');
  const episodes = page.getByLabel('Demonstrations per start cell');
  await episodes.fill('2');
  await episodes.press('Enter');
  await page.getByRole('button', { name: 'Generate', exact: true }).click();
  const count = 2 * list.split(';').length;
  await page.locator(`section.demos[data-demonstrations="${count}"]`).waitFor();
  return count;
}

/** Clicks Step in the page and resolves to the milliseconds until the view shows iteration `k`. */
async function timedStep(page, k) {
  return page.locator('.demos-irl-controls button.primary').evaluate(async (button, want) => {
    await new Promise((ok) => requestAnimationFrame(() => setTimeout(ok, 0)));
    const c = document.querySelector('.demos-irl-controls');
    const t0 = performance.now();
    button.click();
    while ((c.dataset.iterations !== String(want) || c.dataset.running !== 'false') && performance.now() - t0 < 10000) {
      await new Promise((ok) => setTimeout(ok, 1));
    }
    return performance.now() - t0;
  }, k);
}

test('budgets: one MaxEnt iteration on 30 × 30, inverse RL to convergence on 10 × 10, in the browser', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url, { viewport: { width: 1600, height: 1000 }, hash: benchFragment(30) });
  await openDemos(page);
  const big = await generateBench(page, 30);
  const irl = page.locator('.demos-irl-controls');
  const step = [];
  const planMs = [];
  const wall = [];
  for (let k = 1; k <= 7; k++) {
    wall.push(await timedStep(page, k));
    step.push(Number(await irl.getAttribute('data-iteration-ms')));
    planMs.push(Number(await irl.getAttribute('data-plan-ms')));
  }
  console.log(`# budget: one MaxEnt iteration on 30 × 30 (${big} demonstrations): ${median(step).toFixed(1)} ms `
    + `(median of 7, range ${Math.min(...step).toFixed(1)}–${Math.max(...step).toFixed(1)}); value iteration for R̂ and U^π̂ after it `
    + `${median(planMs).toFixed(1)} ms; click → the seven grids redrawn ${median(wall).toFixed(0)} ms`);
  // The figures are printed, not asserted: speed goals are benchmarks (the README's guide).
  assert.equal(await irl.getAttribute('data-iterations'), '7');
  await page.screenshot({ path: join(OUT, 'demos-30x30.png') });
  await context.close();

  const small = await openApp(env.browser, env.server.url, { viewport: { width: 1600, height: 1000 }, hash: benchFragment(10) });
  await openDemos(small.page);
  const few = await generateBench(small.page, 10);
  const runs = [];
  for (const method of ['maxent', 'projection']) {
    await small.page.getByLabel('Inverse-RL method').selectOption(method);
    await small.page.getByRole('button', { name: 'Run to convergence' }).click();
    const done = small.page.locator('.demos-irl-controls[data-running="false"][data-run-ms]:not([data-run-ms=""])');
    await done.waitFor({ timeout: 30_000 });
    const c = small.page.locator('.demos-irl-controls');
    const r = {
      method,
      progress: await c.getAttribute('data-progress'),
      iterations: Number(await c.getAttribute('data-run-iterations')),
      ms: Number(await c.getAttribute('data-run-ms')),
      work: Number(await c.getAttribute('data-run-work-ms')),
    };
    runs.push(r);
    console.log(`# budget: inverse RL to convergence on 10 × 10 (${method}, ${few} demonstrations): ${r.ms.toFixed(0)} ms in the page `
      + `(${r.work.toFixed(0)} ms of iterations, ${r.iterations} iterations, ${r.progress})`);
    await small.page.getByRole('button', { name: 'Reset' }).click();
  }
  assert.equal(runs[0].progress, 'converged');
  assert.ok(runs[0].iterations > 0 && runs[0].work > 0, `MaxEnt ran: ${JSON.stringify(runs[0])}`);
  assert.deepEqual(errors.concat(small.errors), []);
  await small.context.close();
});
