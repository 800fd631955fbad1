# The Learn view: TD, Q-learning, SARSA and ADP from experience.

## Learners
learner-td-optimal = Passive TD: the optimal policy
learner-td-random = Passive TD: the random policy
learner-q-learning = Q-learning
learner-sarsa = SARSA
learner-dyna-q = Dyna-Q
learner-adp-active = ADP, active (exploration function)
learner-adp-optimal = ADP, passive: the optimal policy
learner-adp-random = ADP, passive: the random policy
learner-short-td-optimal = TD (optimal π)
learner-short-td-random = TD (random π)
learner-short-q-learning = Q-learning
learner-short-sarsa = SARSA
learner-short-dyna-q = Dyna-Q
learner-short-adp-active = ADP (active)
learner-short-adp-optimal = ADP (optimal π)
learner-short-adp-random = ADP (random π)
reference-optimal = U*
reference-random = U^π of the random policy
rate-constant = constant α
rate-inverse = α(N) = 1/N
rate-decay = α(N) = C/(D + N)
traces-off = off (one-step)
traces-accumulating = accumulating
traces-replacing = replacing
describe-epsilon-decay = ε { $start } → { $end } over { $n ->
        [one] { $n } episode
       *[other] { $n } episodes
    }
describe-planning = { $n } planning updates per step
describe-seed = seed { $seed }

## Status
learn-status-counts = { $episodes ->
        [one] { $episodes } episode
       *[other] { $episodes } episodes
    }, { $steps ->
        [one] { $steps } step
       *[other] { $steps } steps
    }
learn-status-in-episode = {" "}(episode { $episode }: step { $step })
learn-status-mean-return = , mean return of the last { $n ->
        [one] { $n } episode
       *[other] { $n } episodes
    } = { $mean }
learn-running = Running: episode { $done } of { $target }
learn-animating = Animating one episode…
learn-ran = Ran { $episodes } episodes in { $ms } ms
learn-idle = Idle
learn-setup-error = { $learner }: { $error }
learn-drive-error = Driving by hand: { $error }

## The last step, explained
learn-explain-label = Last step of { $title }
learn-explain-none = { $title }: no step yet
learn-explain-heading = { $title }: the last step
learn-explain-hint = Press Step (or drive the agent with the arrow keys) to see one transition and its update.
learn-truth = true { $name } = { $value }
why-by-hand = by hand
why-random-policy = π: random
why-policy = π(s)
why-explored = explored, ε = { $epsilon }
why-greedy-epsilon = greedy, ε = { $epsilon }
why-optimistic = optimistic: N(s,a) < Nₑ
why-greedy = greedy
explain-transition = Episode { $episode }, step { $step }: s = { $s }, a = { $a } ({ $how }), r = { $r }, s′ = { $next }
explain-terminal = {" "}— a terminal, U{ $next } = { $value }
explain-target = target r + γ·{ $next } = { $target }; α = { $alpha } at N = { $count }
explain-traces-rule = δ = r + γ·{ $next } − { $entry }; every entry x moves by α·δ·e(x), e the eligibility trace
explain-model-rule = N(s,a) and N(s,a,s′) count the transition; P̂(s′|s,a) = N(s,a,s′)/N(s,a); U is solved from P̂ and r̂ after each episode
explain-planning = then { $n } planning updates from the learned model
explain-end-terminal = episode { $episode } ended after { $steps } steps (reached a terminal), return G = { $return }
explain-end-cap = episode { $episode } ended after { $steps } steps (hit the step cap), return G = { $return }
learn-model-label = Learned model
learn-model-heading = The learned model P̂(s′ | { $cell }, a)
learn-model-action = Action a

## The view
learn-label = Learning from experience
learn-loading = Loading the layout…
learn-panel-title = Learner { $n }: { $learner }
learn-learner-n = Learner { $n }
learn-grid-label = { $title }: learned values on { $name }
learn-true-grid-label = { $name }: true values
learn-no-traces = This learner keeps no eligibility traces: choose traces with λ > 0 under Eligibility traces to see e(s,a).
learn-true-label = True values
learn-true-title = True values { $reference } (solved with the model)
learn-true-hint = What the learner should approach: value iteration or policy evaluation on the true P.
learn-layout-changed = The layout changed in the Plan view (now { $name }); these learners keep learning on the one they started with.
learn-use-new-layout = Start over on the new layout
learn-drive-hint = Arrow keys: drive learner 1 yourself — the layout's noise still applies, and it learns from your moves.
learn-drive-refused = Arrow keys drive TD, ADP, Q-learning (without traces) and Dyna-Q; SARSA picks its next action itself.
learn-training = Training
learn-step = Step
learn-episode = Episode
learn-run = Run
learn-stop = Stop
learn-reset = Reset
learn-run-episodes = Episodes per Run
learn-progress = Training progress
learn-speed = Speed (steps per second)
learn-show-q = Show Q-values (triangles)
learn-show-true = Show the true values
learn-show-visits = Visit counts N(s,a) (heat map)
learn-show-traces = Eligibility traces e(s,a) (heat map; set λ)
learn-compare = Side by side: a second learner
learn-second = Second learner

## Learner settings
learn-settings = Learner settings
learn-learner = Learner
learn-rate-schedule = Learning rate schedule
learn-alpha = Learning rate α
learn-alpha-c = Constant C of C/(D + N)
learn-alpha-d = Offset D of C/(D + N)
learn-exploration = Exploration
learn-epsilon-greedy = ε-greedy, ε decaying
learn-exploration-function = exploration function f(u, n)
learn-eps-start = ε at the start
learn-eps-end = ε at the end
learn-eps-decay = ε decays over (episodes)
learn-r-plus = Optimistic reward R⁺
learn-n-e = Tries per action Nₑ
learn-traces = Eligibility traces
learn-lambda = Trace decay λ
learn-planning = Planning updates per step
learn-step-cap = Step cap per episode
learn-seed = Seed
learn-random-start = Random start (any open cell)

## Charts
chart-learning-curves = Learning curves
chart-returns-title = Return per episode (moving average of { $window })
chart-returns-label = Return per episode over { $n } episodes, with its moving average
chart-rms-title = RMS error of the learned U against { $reference }
chart-rms-label = RMS error of the learned values against { $reference } over { $n } episodes
chart-episode = episode
learn-heat-visits = Visit counts N(s,a)
learn-heat-traces = Eligibility traces e(s,a)
learn-heat-range = 0 … { $max } (log scale)
learn-td-no-q = Passive TD learns the utilities U(s) of the policy it follows, not Q(s, a): there are no Q-triangles to show. The arrows are a one-step look-ahead with the true model P, which TD does not know.
learn-td-arrows = The arrows are a one-step look-ahead with the true model P, which passive TD does not know: it learns U(s) only.
explain-slip = {" "}— tried { $tried }, slipped { $went }
explain-slip-stayed = {" "}— tried { $tried }, slipped into a wall and stayed
learn-settings-pending = The new settings start with the next reset; until then the learners go on as they were ({ $settings }), keeping what they learned.
learn-settings-apply = Reset with the new settings

## Q table files (the Learn and Deep RL tabs)
learn-q-files = Q table files
learn-download-q = Download the Q table (JSON)
learn-load-q-compare = Load a Q table to compare
learn-load-q-continue = Continue from a Q table
learn-q-files-note = Learner 1's Q in RL Lab's rl-lab-q-table JSON, as rl-lab learn … --save-q writes it. Continuing replaces learner 1's Q; its visit counts N(s, a) and episodes are not in the file and stay as they are.
learn-q-loaded = Loaded the Q table { $file }: shown beside learner 1.
learn-q-continued = Learner 1 continues from the Q table { $file }.
learn-q-refused = { $file } cannot be continued from: { $error }
learn-file-unreadable = Could not read { $file }: { $reason }
learn-loaded-title = Q table from { $file }
learn-loaded-grid-label = The Q table from { $file } on { $name }: max Q and the greedy action per cell
learn-loaded-compare = Against learner 1: the same greedy action in { $agree } of { $open } cells; the largest difference in Q is { $diff }.
learn-clear-loaded = Hide the loaded Q table
q-table-not-json = { $file } is not valid JSON: { $detail }
q-table-not-q-table = { $file } is not an RL Lab Q table (its format is “{ $found }”, expected “rl-lab-q-table”).
q-table-version = { $file } is in format version { $version }; this RL Lab reads version 1.
q-table-no-version = { $file } has no version; an RL Lab Q table has "version": 1.
q-table-bad-version = { $file } gives its version as { $found }; an RL Lab Q table has "version": 1.
q-table-actions = { $file }: the actions must be listed as up, right, down, left (they are { $found }).
q-table-shape-rows = { $file } says { $rows } × { $cols }, but its q has { $got } rows.
q-table-shape-entries = { $file } says { $rows } × { $cols }, but row { $row } of its q has { $got } entries.
q-table-value = { $file }: Q at row { $row }, column { $col }, action { $action } is not a finite number.
q-table-size = { $file } is a { $rows } × { $cols } table, but the layout is { $layout_rows } × { $layout_cols }.
q-table-cell-missing = { $file }, row { $row }, column { $col }: an open cell has no Q values.
q-table-cell-blocked = { $file }, row { $row }, column { $col }: a wall or terminal has Q values (it must be null).
learn-drive-pad = Drive learner 1
learn-drive-up = Drive up
learn-drive-left = Drive left
learn-drive-down = Drive down
learn-drive-right = Drive right

## Keyboard shortcuts (the overlay opened with ?)
keys-learn-step = Step: one transition of every learner, explained
keys-learn-episode = Episode: one whole episode, animated
keys-learn-run = Run the set number of episodes, or Stop
keys-learn-reset = Reset the learners (start over)
keys-learn-drive = Drive learner 1 by hand (the noise still applies)
learn-shortcuts = Keyboard shortcuts (?)

# Errors (moved from errors.ftl: only this view makes them).
## Learning on the grid
error-learn-alpha = learning rate α = { $value } is out of range: it must lie in (0, 1]
error-learn-decay = learning-rate constant c = { $value } is out of range: c/(c + N) needs a finite c > 0
error-learn-decay-offset = learning rate { $c }/({ $d } + N) is out of range: the first update would have α = { $c }/({ $d } + 1) > 1; D must be at least C − 1
error-learn-rate-syntax = cannot read learning rate `{ $text }`: expected a number in (0, 1] such as 0.1, `1/N`, or `C/(D+N)` such as `60/(59+N)`
error-learn-epsilon = ε { $which } = { $value } is out of range: it must lie in [0, 1]
error-learn-epsilon-syntax = cannot read ε `{ $text }`: expected a number in [0, 1] such as 0.1, or START..END such as 1..0.05
error-learn-optimistic = exploration reward R⁺ = { $value } is not a finite number within ±1e6
error-learn-lambda = λ = { $value } is out of range: it must lie in [0, 1]
error-learn-step-cap = the step cap must be at least 1
error-learn-initial = initial value { $value } is not a finite number within ±1e6
error-learn-planning = Dyna-Q planning steps = { $value }: at most { $max } per real step are allowed
error-learn-traces = eligibility traces are not available with { $learner }; use td, q-learning or sarsa for traces
error-learn-policy-shape = the policy has { $got } entries but the grid has { $expected } cells
error-learn-policy-missing = the policy gives no action for the open cell at row { $row }, column { $col }
error-learn-state = state { $state } is out of range: the grid has { $states } cells
error-learn-not-open = the cell at row { $row }, column { $col } is not an open cell, so the agent cannot act there
error-learn-impossible = from row { $row }, column { $col }, moving { $action } cannot reach row { $row2 }, column { $col2 } (P = 0)
error-learn-reward = reward { $value } is not a finite number
error-learn-not-by-hand = { $learner } chooses its next action itself; drive TD, ADP, Q-learning (without traces) or Dyna-Q by hand instead
error-learn-q-not-learned = { $learner } does not learn Q (TD learns U, ADP a model); only Q-learning, SARSA and Dyna-Q can continue from a Q table
learn-status-no-optimum = ; no U* to compare with: value iteration does not converge on this layout (γ = 1 with a reward for never ending?)
