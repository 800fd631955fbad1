// End-to-end: the Plan view's exercise mode as a student uses it — a
// question about a cell with the asked number hidden, a wrong number
// diagnosed (the discount left out), the worked update, predict the arrow,
// the score kept across a reload, an exercise link opened by the class, and
// a CS188 parameter puzzle checked with the sliders.
import test from 'node:test';
import assert from 'node:assert/strict';
import { openApp, useBrowser } from './lib.mjs';

const env = useBrowser();
const cell = (page, r, c) => page.locator(`[role=gridcell][data-row="${r}"][data-col="${c}"]`);

async function setGamma(page, value) {
  const exact = page.getByLabel('Discount γ, exact value');
  await exact.fill(value);
  await exact.press('Enter');
}

test('U₂ without γ is diagnosed as the discount left out; the worked update and the right number', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await setGamma(page, '0.9');
  await page.getByRole('button', { name: 'Exercise', exact: true }).click();
  await page.getByText('Click a cell on the grid to be asked about it.').waitFor();
  // (3,3): next to the +1 exit, in AIMA's (column, row) from the bottom left.
  await cell(page, 0, 2).click();
  const prompt = page.locator('#exercise-prompt');
  await prompt.filter({ hasText: 'What is U₂(3,3), the utility of (3,3) after sweep 2?' }).waitFor();
  assert.match(await prompt.textContent(), /The grid shows U₁/);
  // The grid shows every U₁ the update reads — the asked cell's own U₁ too
  // (the noise that bumps into the wall leaves the agent there) — and no
  // arrows; the answer U₂ is nowhere on it.
  assert.ok(Math.abs(Number(await cell(page, 0, 2).getAttribute('data-utility')) + 0.04) < 1e-12);
  assert.doesNotMatch(await cell(page, 0, 2).getAttribute('aria-label'), /hidden/);
  assert.equal(await cell(page, 2, 0).getAttribute('data-policy'), '');
  assert.equal(await page.getByText('Click a cell to see its Bellman update').count(), 0, 'no explain panel');
  // By hand: −0.04 + 0.9·(0.8·1 + 0.1·(−0.04) + 0.1·(−0.04)) = 0.6728; without γ: 0.752.
  const answer = page.getByLabel('Your answer');
  await answer.fill('0.75');
  await page.getByRole('button', { name: 'Check', exact: true }).click();
  const verdict = page.locator('.exercise-verdict');
  await verdict.waitFor();
  assert.equal(await verdict.getAttribute('data-correct'), 'false');
  assert.match(await verdict.getAttribute('data-diagnosis'), /no_discount/);
  assert.match(await verdict.textContent(), /without the discount .*γ = 0\.9/);
  await page.getByRole('button', { name: 'Show the worked update' }).click();
  const worked = await page.locator('#exercise-worked pre').textContent();
  assert.match(worked, /U₂\(3,3\)/);
  assert.match(worked, /0\.6728/);
  await answer.fill('0.67');
  await answer.press('Enter');
  await page.locator('.exercise-verdict[data-correct="true"]').waitFor();
  // Only the first answer to a question counts.
  assert.match(await page.locator('.exercise-score').textContent(), /Score: 0 of 1/);
  // Closing the exercise shows the solved values again.
  await page.getByRole('button', { name: 'Close the exercise' }).click();
  assert.notEqual(await cell(page, 0, 2).getAttribute('data-utility'), '');
  assert.deepEqual(errors, []);
  await context.close();
});

test('predict the arrow by clicking a direction; the score survives a reload', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByRole('button', { name: 'Exercise', exact: true }).click();
  await page.getByLabel('Question').selectOption('arrow');
  await page.getByLabel('Sweep k').selectOption('30');
  await cell(page, 2, 0).click();
  await page.locator('#exercise-prompt').filter({ hasText: 'Which way does the greedy arrow π(1,1) point after sweep 30?' }).waitFor();
  // AIMA Figure 17.2: up from the start.
  await page.getByRole('group').getByRole('button', { name: 'up' }).click();
  await page.locator('.exercise-verdict[data-correct="true"]').waitFor();
  // A terminal has no arrow to predict.
  await cell(page, 0, 3).click();
  await page.getByRole('alert').filter({ hasText: 'A terminal has no actions' }).waitFor();
  await page.reload();
  await page.getByRole('button', { name: 'Exercise', exact: true }).click();
  await page.locator('.exercise-score[data-answered="1"][data-correct="1"]').waitFor();
  await page.getByRole('button', { name: 'Reset the score' }).click();
  await page.locator('.exercise-score[data-answered="0"]').waitFor();
  assert.deepEqual(errors, []);
  await context.close();
});

test('an exercise link opens the same question, answer hidden, in a fresh browser', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url,
    { permissions: ['clipboard-read', 'clipboard-write'] });
  await page.getByRole('button', { name: 'Exercise', exact: true }).click();
  await page.getByLabel('Question').selectOption('q');
  await page.getByLabel('Action a').selectOption('right');
  await cell(page, 2, 1).click();
  await page.getByRole('button', { name: 'Copy a link to this exercise' }).click();
  const link = await page.getByLabel('Link to the exercise').inputValue();
  assert.match(link, /exercise=q-right~2_1~vi~k2~d2/);
  await context.close();
  const fresh = await env.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const other = await fresh.newPage();
  const otherErrors = [];
  other.on('pageerror', (e) => otherErrors.push(String(e)));
  await other.goto(link);
  await other.locator('#exercise-prompt').filter({ hasText: 'What is Q₂((2,1), right)' }).waitFor();
  // Q₂ reads U₁, the asked cell's own included: shown (U₁ = R = −0.04).
  assert.ok(Math.abs(Number(await cell(other, 2, 1).getAttribute('data-utility')) + 0.04) < 1e-12);
  assert.equal(await other.getByLabel('Action a').inputValue(), 'right');
  assert.deepEqual(errors, []);
  assert.deepEqual(otherErrors, []);
  await fresh.close();
});

test('a DiscountGrid puzzle is checked with the sliders: the distant safe exit at the defaults', async () => {
  const { context, page, errors } = await openApp(env.browser, env.server.url);
  await page.getByLabel('Layout', { exact: true }).selectOption('cs188-discount');
  await page.getByRole('button', { name: 'Exercise', exact: true }).click();
  const goal = page.getByLabel('Goal', { exact: true });
  await goal.selectOption('distant-safe');
  await page.getByRole('button', { name: 'Check these parameters' }).click();
  await page.locator('[data-achieved="true"]').filter({ hasText: 'Yes: the greedy path meets the goal' }).waitFor();
  await goal.selectOption('close-risky');
  await page.getByRole('button', { name: 'Check these parameters' }).click();
  await page.locator('[data-achieved="false"]').filter({ hasText: 'No: the greedy path does not meet the goal' }).waitFor();
  await page.getByRole('button', { name: 'It is not possible' }).click();
  await page.getByText('It is possible: try other parameters.').waitFor();
  assert.deepEqual(errors, []);
  await context.close();
});
