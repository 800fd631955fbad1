# RL Lab — the Demonstrations view: recording and generating demonstrations,
# behaviour cloning, inverse RL. Cells are (row, col), 0-based, row 0 at the top,
# as in the demonstration file format.
demos-view-label = Learning from demonstrations
demos-loading = Loading the layout…
demos-signed = { $sign }{ $value }
demos-cell = row { $row }, col { $col }
demos-action-up = up
demos-action-right = right
demos-action-down = down
demos-action-left = left

## The demonstrations board
demos-board-title = Demonstrations
demos-board-label = { $name }: the demonstrated paths with their counts
demos-goal-pit = Open the inverse-RL layout (two rooms, a goal and a pit)
demos-summary = { $count ->
        [one] 1 demonstration
       *[other] { $count } demonstrations
    }, { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    }; { $seen } of { $open } open cells demonstrated.
demos-rec-ready-keys = Press an arrow key to demonstrate a path from the start, { $cell } (dashed ring).
demos-rec-ready-click = Click an open cell to start a path there, then click the neighbouring cells it goes through.
demos-rec-recording = Recording demonstration { $n }: { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    } so far, at { $cell }.
demos-hint-keys = Arrow keys: move the agent — Enter ends the path where it is, Backspace takes back a move, Escape drops the path. A click on a grid moves the start.
demos-hint-click = Click neighbouring cells to extend the path (noise-free); Enter ends it, Backspace takes back a move. The arrow keys still record.
demos-cell-wall = { $cell }: wall
demos-cell-terminal = { $cell }: terminal, reward { $reward }
demos-cell-paths = { $cell }: { $visits ->
        [one] visited once
       *[other] visited { $visits } times
    } by the demonstrations, { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    } taken here
demos-pending-line = The Plan view now shows { $name }.
demos-use-new-layout = Start over on the new layout (clears the demonstrations)

## Record
demos-record-title = Record
demos-input-label = Demonstrate with
demos-input-keys = the arrow keys (a click moves the start)
demos-input-click = clicks along a path (noise-free)
demos-noise-toggle = Moves follow the layout's noise (n = { $noise }, { $model })
demos-noise-perpendicular = perpendicular
demos-noise-stay = stay
demos-noise-adjacent = adjacent
demos-start-row = Start row
demos-start-col = Start column
demos-end-path = End the path here
demos-undo-move = Take back a move
demos-discard = Drop the path
demos-remove-last = Remove the last demonstration
demos-clear = Clear all
demos-step-cap = Step cap (moves per demonstration)
demos-seed = Seed (noise of recorded moves and walks)

## Generate
demos-generate-title = Generate
demos-expert-label = Expert
demos-expert-optimal = the optimal policy (value iteration)
demos-expert-lecturer = the lecturer's arrows (Plan view)
demos-expert-random = the uniform random policy
demos-lecturer-hint = To demonstrate your own arrows, choose “Policy evaluation: my arrows” in the Plan view and click cells there to turn their arrows.
demos-epsilon = Noisy expert: ε (a random action with probability ε)
demos-starts = Start cells (row,col; row,col — 0-based, row 0 at the top)
demos-add-start = Add the start cell
demos-all-starts = Every open cell
demos-episodes = Demonstrations per start cell
demos-gen-seed = Seed of this batch
demos-generate = Generate

## File and link
demos-file-title = File and link
demos-save = Save (JSON)
demos-load = Load a demonstrations file
demos-copy-link = Copy link
demos-link-label = Share link
demos-drop-hint = Or drop a demonstrations file on the page. The link opens this layout with these demonstrations.

## Side by side
demos-compare-title = Behaviour cloning and inverse RL, side by side
demos-irl-group = Inverse RL
demos-walk-group = Run the policies
demos-method-label = Inverse-RL method
demos-method-maxent = maximum-entropy IRL (Ziebart et al. 2008)
demos-method-projection = projection method (Abbeel & Ng 2004)
demos-features-label = Features φ(s)
demos-features-one-hot = one-hot: one weight per cell
demos-features-hand-made = hand-made: terminals, distances, walls, constant
demos-irl-step = Step
demos-irl-run = Run to convergence
demos-irl-stop = Stop
demos-irl-reset = Reset
demos-walk = Run the clone and π̂ from the start
demos-stop-walk = Stop
demos-speed = Speed (steps per second)
demos-walk-hint = Click a cell on any grid to move the start.
demos-bc-title = Behaviour cloning: π_BC(s) = argmax_a N(s, a)
demos-bc-label = { $name }: the clone's actions and the demonstrated steps N(s); hatched cells: no demonstration here
demos-bc-legend = Numbers: demonstrated steps N(s). Hatched “?” cells: no demonstration here — the clone has no action there.
demos-plan-title = Inverse RL: π̂ for the inferred reward R̂
demos-plan-label = { $name }: the inferred reward R̂ (normalised) and the policy π̂ value iteration finds for it
demos-plan-empty = Step or run inverse RL to infer a reward: π̂'s arrows appear here.
demos-truth-title = The truth: π* for the layout's reward R
demos-truth-label = { $name }: the layout's reward R (normalised) and the optimal policy π*
demos-identifiable = A reward is identifiable only up to shifts and scale (even R = 0 makes every policy optimal), so both maps show (R − min) / (max − min): compare where the reward is high, not its numbers.
demos-cell-bc = { $cell }: { $steps ->
        [one] 1 demonstrated step
       *[other] { $steps } demonstrated steps
    }; the clone goes { $action }
demos-cell-unseen = { $cell }: no demonstration here
demos-cell-value = { $cell }: { $what } { $value }
demos-cell-value-arrow = { $cell }: { $what } { $value }, the policy goes { $action }
demos-what-reward-inferred = R̂ (normalised)
demos-what-reward-true = R (normalised)
demos-what-expert = μ̃
demos-what-learner = μ
demos-what-difference = μ̃ − μ

## Walks
demos-walk-clone-moving = The clone: step { $steps }, at { $cell }…
demos-walk-clone-terminal = The clone reached the terminal { $reward } at { $cell } after { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    }.
demos-walk-clone-lost = The clone is lost at { $cell } after { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    }: no demonstration here.
demos-walk-clone-cap = The clone was still going after { $steps } steps (the step cap).
demos-walk-planned-moving = π̂: step { $steps }, at { $cell }…
demos-walk-planned-terminal = π̂ reached the terminal { $reward } at { $cell } after { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    }.
demos-walk-planned-lost = π̂ has no action at { $cell } after { $steps } steps.
demos-walk-planned-cap = π̂ was still going after { $steps } steps (the step cap).
demos-walk-no-demos = Record or generate demonstrations first: the clone has nothing to imitate.

## Inverse RL
demos-irl-idle = { $method }: press Step for one iteration, or Run to convergence.
demos-irl-status-maxent = { $method }, iteration { $n }: mean log-likelihood of the demonstrated actions { $loglik }, objective ℓ(θ) = { $objective }, ‖∇ℓ‖∞ = { $residual } — { $progress }
demos-irl-status-projection = { $method }, iteration { $n }: ‖f̃ − μ̄‖₂ = { $objective }, this iteration's policy alone { $residual } — { $progress }
demos-irl-progress-running = running…
demos-irl-progress-paused = not converged yet
demos-irl-progress-converged = converged
demos-irl-progress-cap = stopped at the iteration cap
demos-irl-progress-stalled = no step improves it any more
demos-irl-ran = { $n ->
        [one] 1 iteration
       *[other] { $n } iterations
    } in { $ms } ms ({ $work } ms of computing, the rest drawing between frames).
demos-value-compare = From the start { $cell }, under the true reward: U^π̂ = { $value }, U* = { $optimal } (π̂ loses { $regret }).
demos-value-undefined = From the start { $cell }: π̂ never reaches a terminal, so U^π̂ is undefined; U* = { $optimal }.
demos-value-optimal-only = From the start { $cell }: U* = { $optimal } under the true reward. Infer a reward to compare π̂ with it.
demos-value-not-converged = From the start { $cell }: value iteration under the true reward did not converge in { $sweeps } sweeps, so there is no U* to compare with (after the last sweep U = { $value }, still changing). With γ = 1, a living reward that pays for staying makes U grow without bound.
demos-value-diverging = From the start { $cell }: under the true reward the values grow without bound (U = { $value } after { $sweeps } sweeps), so there is no U* to compare with: with γ = 1, a living reward that pays for staying is worth more the longer the agent never ends.
demos-inside-title = Inside inverse RL: what goal is the expert optimising?
demos-inside-empty = Step inverse RL to see the expert's and the learner's state-visitation frequencies side by side.
demos-irl-explain-maxent = Maximum-entropy IRL climbs its objective ℓ(θ) = θ · f̃ − log Z(θ) − (λ/2)‖θ‖², θ ← θ + η ∇ℓ, with ∇ℓ = f̃ − E_πθ[f] − λθ = Σ_s (μ̃(s) − μ(s)) φ(s) − λθ: the expert's discounted state-visitation frequencies μ̃ minus those of the soft-optimal policy for R_θ = θ · φ. Where the difference is positive the reward rises. ℓ is not a log-likelihood (with noisy moves it can be positive); the chart shows the mean log-likelihood of the demonstrated actions under the soft-optimal policy, (1/N) Σ log π_θ(a | s), which is never above 0.
demos-irl-explain-projection = The projection method (apprenticeship learning) adds, each iteration, the optimal policy for the reward w · φ with w = f̃ − μ̄, and moves the mixture's feature expectations μ̄ towards the expert's f̃; it stops when they are within the tolerance.
demos-expert-visits = Expert μ̃(s)
demos-learner-visits = Learner μ(s)
demos-visits-difference = Difference μ̃(s) − μ(s)
demos-visits-label = { $name }: { $what }
demos-chart-title-maxent = Mean log-likelihood of the demonstrated actions (1/N) Σ log π_θ(a | s) (higher is better)
demos-chart-title-projection = Distance ‖f̃ − μ̄‖₂ (lower is better)
demos-chart-x = iteration
demos-chart-label = { $title }: { $n ->
        [one] 1 iteration
       *[other] { $n } iterations
    }, last value { $last }

## Notices
demos-stored-terminal = Demonstration { $n } stored: it reached the terminal at { $cell } after { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    }.
demos-stored-cap = Demonstration { $n } stored: cut off at the step cap after { $steps } steps, at { $cell }.
demos-stored-ended = Demonstration { $n } stored: { $steps ->
        [one] 1 step
       *[other] { $steps } steps
    }, ended at { $cell }.
demos-generated = Generated { $count ->
        [one] 1 demonstration
       *[other] { $count } demonstrations
    } ({ $expert }, ε = { $epsilon }, seed { $seed }); the next batch gets seed { $next }.
demos-loaded = Loaded { $count ->
        [one] 1 demonstration
       *[other] { $count } demonstrations
    } from { $name }.
demos-load-failed = Could not load { $name }: { $error }. The demonstrations are as they were.
demos-read-failed = Could not read { $name }: { $error }
demos-save-failed = The browser refused the download.
demos-removed-last = Removed demonstration { $n }.
demos-cleared = Cleared { $count ->
        [one] 1 demonstration
       *[other] { $count } demonstrations
    }.
demos-link-failed = No link: { $error }
demos-link-bad = Could not read the link's demonstrations: { $error }. The view opened without them.
demos-link-loaded = Opened { $count ->
        [one] 1 demonstration
       *[other] { $count } demonstrations
    } from the link.
demos-layout-kept = The layout changed; the { $count } demonstrations fit it and were kept (inverse RL starts over).
demos-layout-pending = The layout changed in the Plan view (now { $name }), but the { $count } demonstrations do not fit it ({ $error }). They stay on the layout they were made on.
demos-no-layout = There is no layout yet.
demos-start-not-open = { $cell } is { $kind }: a start must be an open cell.
demos-kind-outside = outside the grid
demos-kind-wall = a wall
demos-kind-terminal = a terminal
demos-gen-no-starts = Give at least one start cell.
demos-gen-bad-starts = Start cells: “{ $text }” is not a cell; write them as row,col; row,col, e.g. 4,0; 2,1 (0-based, row 0 at the top).
demos-gen-no-arrows = The lecturer's arrows come from the Plan view: choose “Policy evaluation: my arrows” there and click cells to set them.
demos-gen-arrows-other-layout = The Plan view's arrows are for another layout: start over on the Plan view's layout first.
demos-rec-err-not-recording = No demonstration is being recorded: press an arrow key first.
demos-rec-err-not-adjacent = { $to } is not next to the agent at { $from }: click a neighbouring open cell.
demos-rec-err-full = { $max } demonstrations are stored already; remove some first.
demos-rec-err-click-while-recording = Finish the demonstration first (Enter ends it where it is), then click to move the start.

## Errors of files, links and inverse RL (trajectories and steps counted from 1)
demos-json-null = null
demos-json-bool = a true/false value
demos-json-number = a number
demos-json-string = a string
demos-json-array = an array
demos-json-object = an object
demos-err-not-json = not JSON: { $message } (line { $line }, column { $column })
demos-err-too-large = the file is { $bytes } bytes; at most { $max } are read
demos-err-shape = the file must be a JSON object {"{"}"demonstrations": [[…], …]{"}"}: { $detail }
demos-err-not-array = trajectory { $trajectory }: expected an array of steps, found { $found }
demos-err-empty-trajectory = trajectory { $trajectory } has no step: a demonstration needs at least one (cell, action) step
demos-err-long-trajectory = trajectory { $trajectory } has { $steps } steps; at most { $max } are allowed
demos-err-too-many-trajectories = { $count } trajectories; at most { $max } are allowed
demos-err-too-many-steps = { $count } steps in all; at most { $max } are allowed
demos-err-step = trajectory { $trajectory }, step { $step }: { $problem }
demos-err-empty = no demonstrations: at least one trajectory is needed
demos-step-not-object = expected an object {"{"}"row": r, "col": c, "action": "up"{"}"}, found { $found }
demos-step-missing = `{ $field }` is missing
demos-step-bad-index = `{ $field }` is { $value }: expected a whole number ≥ 0
demos-step-unknown-action = unknown action { $value }: expected "up", "right", "down" or "left"
demos-step-unknown-key = unknown key `{ $key }`: a step has `row`, `col` and `action`
demos-step-end-not-last = a step without an action ends the trajectory, so it must be the last
demos-step-outside = { $cell } is outside the { $rows } × { $cols } grid
demos-step-wall = { $cell } is a wall
demos-step-terminal-action = { $cell } is a terminal: it ends the trajectory and takes no action (leave `action` out)
demos-step-unreachable = moving { $action } from { $from } cannot reach { $to } (P = 0 on this layout)
demos-link-err-too-long = the demonstrations need { $chars } characters; a link carries at most { $max }: save them as a file instead
demos-link-err-bad = trajectory { $trajectory }, character { $at }: { $problem }
demos-link-err-not-neighbour = trajectory { $trajectory } moves from { $from } to { $to }, which is not a neighbouring cell
demos-link-problem-start = expected the start cell as ROW.COL-
demos-link-problem-action = expected an action U, R, D or L
demos-link-problem-no-step = the trajectory has no step
demos-link-problem-off-grid = the trajectory leaves the grid
demos-link-problem-too-long = the trajectory is too long
demos-link-problem-too-many-steps = too many steps in all
demos-irl-err-no-demos = Inverse RL needs demonstrations: record or generate some first.
demos-irl-err-table = the horizon H = { $horizon } × { $open } open cells × 4 actions is { $entries } policy entries, too many for MaxEnt: use shorter demonstrations
demos-irl-err-reward-range = the inferred reward { $value } at { $cell } is out of range
