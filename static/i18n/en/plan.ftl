# The Plan view: value and policy iteration on a known model.

## Parameters
plan-parameters = Parameters
plan-layout = Layout
plan-layout-custom = Custom
plan-discount = Discount γ
plan-noise = Noise
plan-living-reward = Living reward
plan-noise-model = Noise model
plan-convention = Reward convention
plan-decimals = Decimals
noise-model-perpendicular = perpendicular (80/10/10)
noise-model-stay = stay (fail to move)
noise-model-adjacent = adjacent (any neighbour)
convention-state = state: U = R(s) + γ max Σ P U
convention-transition = transition: U = max Σ P [r + γ U]

## Stepping
plan-stepping = Stepping
plan-algorithm = Algorithm
plan-live = Solve instantly (live)
step-value-iteration = Value iteration (synchronous)
step-value-iteration-in-place = Value iteration (in place)
step-evaluate-optimal = Policy evaluation: the greedy policy of U*
step-evaluate-random = Policy evaluation: uniform random policy
step-evaluate-custom = Policy evaluation: my arrows (click a cell)
step-policy-iteration = Policy iteration
step-prioritized-sweeping = Prioritized sweeping
plan-step = Step
plan-step-state = Step state
plan-back = Back
plan-run = Run
plan-pause = Pause
plan-reset = Reset
plan-evaluate = Evaluate
plan-improve = Improve
plan-speed = Speed (sweeps per second)
plan-speed-value = { $n } sweeps per second
plan-history = History
plan-history-value = sweep { $k } of { $n }
plan-q-values = Q-values
plan-show-equation = Show the equation
plan-coordinates = Coordinates
coords-aima = (column, row) from the bottom left, 1-based
coords-zero = (column, row) from the bottom left, 0-based
coords-rowcol = (row, column) from the top, 1-based
plan-shortcuts = Keyboard shortcuts (?)

## The status line while stepping: "Value iteration (synchronous) — sweep 7, max |ΔU| = 0.0132"
status-line = { $name } — sweep { $k }{ $residual }{ $mid }{ $phase }{ $converged }{ $history }
status-line-pi = { $name } — { $evaluations ->
    [one] 1 evaluation
   *[other] { $evaluations } evaluations
}, { $improvements ->
    [one] 1 improvement
   *[other] { $improvements } improvements
}{ $residual }{ $mid }{ $phase }{ $converged }{ $history }
status-residual = , max |ΔU| = { $residual }
status-mid-sweep = {" "}(mid-sweep)
status-next-evaluate = , next: evaluate
status-next-improve = , next: improve
status-converged = {" "}— converged
status-history = {" "}— showing recorded sweep { $k }
live-converged = Value iteration converged after { $sweeps } sweeps (max |ΔU| = { $residual })
live-not-converged = Value iteration stopped after { $sweeps } sweeps without converging
live-refining = Refining… sweep { $sweeps } (max |ΔU| = { $residual })

## What a step did
event-undone = Undid the last step.
event-at-start = Back at the start (U = 0).
event-cannot-step = Cannot step: { $error }
event-state = Backed up U{ $cell }: { $old } → { $new }
event-state-sweep-done = Backed up U{ $cell }: { $old } → { $new } (sweep complete)
event-sweep = Sweep { $k } done, max |ΔU| = { $residual }
event-evaluated = Evaluated the policy: U = U^π (exact solve)
event-improved-optimal = Improved: no action changed — the policy is optimal.
event-improved = Improved: { $n ->
        [one] { $n } state changed action (highlighted).
       *[other] { $n } states changed action (highlighted).
    }
event-converged = Converged: nothing left to do.
event-pi-done = Policy iteration is done: the last improvement changed no action, so the policy is optimal. Reset to start again.
event-evaluate-first = Evaluate first: improvement makes π greedy with respect to U^π, and this policy has not been evaluated yet.
event-improve-next = This policy is already evaluated: improve it next.
event-reset = Reset to U = 0.

## Where the explained numbers come from
context-before-first = before the first sweep: every U is 0
context-current = against the current values (sweep { $k })
context-sweep = its update in sweep { $k }, from the values of sweep { $previous }
context-converged = at convergence

## Notices
notice-sweep-cap = Value iteration did not converge within { $cap } sweeps (max |ΔU| = { $residual } at the last sweep). With γ = 1 an agent that never reaches a terminal collects reward forever; lower γ or make every state reach a terminal.
notice-sweep-cap-discounted = Value iteration did not converge within { $cap } sweeps (max |ΔU| = { $residual } at the last sweep): with γ this close to 1 it converges slowly; lower γ a little to see the answer.
notice-diverging = The utilities grow without bound: with γ = 1 the agent can collect a positive reward forever without reaching a terminal. Lower γ or the living reward.
notice-bad-link = Could not open the link: { $error }. Showing the default layout instead.
notice-bad-exercise-link = Could not open the exercise in the link: { $error }. The link's layout is shown without it.
notice-bad-link-kept = Could not open the link: { $error }. Your own layout is shown, as you left it.
notice-restore-failed = Could not restore your saved layout: { $error }. Showing the default layout instead. It is kept under the key { $key }.
notice-restore-failed-lost = Could not restore your saved layout: { $error }. Showing the default layout instead.
notice-edit-refused = { $what }: { $error }. The layout is unchanged.
notice-loaded = Loaded { $name }.
edit-cannot-paint = Cannot paint that cell
edit-cannot-add = Cannot add a line at the { $edge }
edit-cannot-remove = Cannot remove the { $edge } line
edit-cannot-resize = Cannot resize to { $rows } × { $cols }
edit-cannot-load = Could not load { $name }
edge-top = top
edge-bottom = bottom
edge-left = left
edge-right = right

## The editor
tool-wall = Wall
tool-open = Open
tool-start = Start
tool-terminal = Terminal
tool-reward-cell = Reward cell
tool-eraser = Eraser

## Charts
chart-cell-title = U{ $cell } over the sweeps
editor-label = Layout editor
editor-start = Edit layout (E)
editor-stop = Stop editing (E)
editor-undo = Undo
editor-redo = Redo
editor-tool = Tool (click or drag on the grid)
editor-terminal-reward = Terminal reward
editor-cell-reward = Reward of the cell
editor-rows = Rows
editor-columns = Columns
editor-resize = Resize
editor-add-row = Add row at { $edge }
editor-remove-row = Remove row at { $edge }
editor-add-column = Add column at { $edge }
editor-remove-column = Remove column at { $edge }
editor-layout-text = Layout text
editor-text-error = Line { $line }, column { $column }: { $error }
editor-apply = Apply
editor-download-txt = Download .txt
editor-download-json = Download .json
editor-load-file = Load a layout file
editor-copy-link = Copy link
editor-share-link = Share link
editor-link-copied = Copied to the clipboard; the address bar shows the link too.
editor-link-select = The browser did not allow copying: the link is selected, press Ctrl+C (⌘C).
editor-exports = Export for slides and handouts
editor-annotated = with values and arrows
editor-export-png = Export PNG
editor-export-svg = Export SVG
editor-export-csv = Export CSV
editor-export-latex = Export LaTeX
editor-my-layouts = My layouts
editor-layout-name = Layout name
editor-name = name
notice-save-no-name = Give the layout a name to save it in My layouts.
notice-save-full = My layouts is full ({ $max } layouts): delete one to save another.
editor-replace-ask = My layouts already has a layout named “{ $name }”. Replace it with this one?
editor-replace-yes = Replace it
editor-replace-no = Keep the old one
editor-save = Save
editor-load = Load
editor-rename = Rename
editor-delete = Delete
editor-new-name = new name
editor-new-name-for = New name for { $name }

## The shortcut overlay
help-title = Keyboard shortcuts
help-close = Close
keys-step = Step: one whole sweep (policy iteration: the next phase)
keys-step-state = Step state: one state's backup, top row first, left to right
keys-back = Back: undo the last step
keys-run = Run / Pause at the speed slider's rate; stops by itself on convergence
keys-reset = Reset to U = 0
keys-evaluate = Policy iteration: Evaluate (U ← U^π, exact)
keys-improve = Policy iteration: Improve (π ← greedy in U)
keys-q = Q-values view on or off
keys-presenter = Presenter mode on or off
keys-edit = Edit mode on or off (paint walls, terminals, rewards)
keys-undo = Undo the last edit of the layout
keys-redo = Redo an undone edit
keys-move = Move the selected cell (its update is explained)
keys-help = This help
keys-close = Close this help
legend-label = Colour scale of the utilities

## The explain panel
explain-label = Explain this update
explain-heading = The update of U{ $cell }
explain-terminal-heading = U{ $cell }: a terminal
explain-terminal-transition = U{ $cell } = 0 (its reward { $reward } is paid on entering it)
explain-average = average
explain-equation = Bellman equation
explain-hint = Click a cell (or use the arrow keys) to see its update written out.
mode-editing = Editing: click or drag to paint
plan-view = Gridworld
chart-section = Convergence charts
chart-convergence-title = max |ΔU| per sweep
chart-convergence-label = Convergence: max |ΔU| over { $n } recorded sweeps, log scale
chart-sweep = sweep
notice-read-failed = Could not read { $name }: { $error }
notice-export-failed = Export failed: { $error }

## The grid's accessible names
grid-label = { $name }: utilities and best actions
cell-wall = row { $row }, column { $col }: wall
values-table-open = All values as a table (this grid is too big to expose cell by cell)
values-table-caption = { $name }: utilities, row by row (row 1 at the top)
values-table-row-col = row \ column
cell-terminal = row { $row }, column { $col }: terminal, reward { $reward }, utility { $u }
cell-open = row { $row }, column { $col }{ $own }: utility { $u }{ $best }
cell-open-hidden = row { $row }, column { $col }{ $own }: utility hidden{ $best }
cell-own-reward = , reward { $reward }
cell-own-start = , start
cell-best = , best action { $actions }
word-or = or
action-up = up
action-right = right
action-down = down
action-left = left

## Preset layouts: their titles in the layout list (English: the files' own names).
preset-aima-4x3 = AIMA 4x3
preset-cliff-walking = Cliff walking (Example 6.6)
preset-cs188-book = CS188 BookGrid
preset-cs188-bridge = CS188 BridgeGrid
preset-cs188-cliff = CS188 CliffGrid
preset-cs188-discount = CS188 DiscountGrid
preset-cs188-maze = CS188 MazeGrid
preset-irl-goal-pit = Goal and pit (inverse RL)
preset-robot-world-adjacent = Robot world (0.1 to each unintended adjacent cell)
preset-robot-world-deterministic = Robot world (deterministic)
preset-robot-world-stay = Robot world (80 % move, 20 % stay)
preset-sutton-barto-4x4 = Sutton & Barto 4x4 (Example 4.1)
preset-treasure-hunt = Treasure hunt
