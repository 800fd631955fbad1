# Errors of the core, as the command line prints them and the app shows them.

## Layout files (line and column are 1-based)
error-at-line = line { $line }, column { $column }: { $error }
error-unknown-token = unknown cell `{ $token }`: expected `.` (open), `#` (wall), `S` (start), a number such as `+1` (terminal reward) or `r` and a number such as `r-1` (reward cell)
error-bad-number = bad number `{ $text }`: expected a finite number such as 1, -0.04 or +100
error-unknown-key = unknown key `{ $key }`: expected one of name, gamma, noise, noise_model, living_reward, reward_convention
error-duplicate-key = `{ $key }` is given twice
error-unknown-value = unknown { $key } `{ $value }`: expected { $expected }
error-header-after-grid = header line `{ $key }:` after the grid started: put header lines before the first grid row
error-ragged = ragged rows: this row has { $found } cells but the first row has { $expected }
error-no-grid = no grid: expected one line of cells per row after the header
error-too-large = too large: at most { $max } rows and { $max } columns
error-json-syntax = not a layout in JSON form: { $detail }
error-json-cell = row { $row }, column { $col }: { $error }
error-json-ragged = ragged rows: row { $row } has { $found } cells but row 1 has { $expected }

## Gridworlds
error-grid-empty = the grid is empty: it needs at least one row and one column
error-grid-too-large = the grid is { $rows } × { $cols }; at most { $max } × { $max } is supported
error-grid-cell-count = expected { $expected } cells for the grid's size, got { $got }
error-grid-no-open = no open cell: the grid needs at least one cell the agent can stand on (open `.`, start `S` or reward cell)
error-grid-two-starts = more than one start cell: (row { $r1 }, column { $c1 }) and (row { $r2 }, column { $c2 })
error-grid-bad-reward = reward { $value } at row { $row }, column { $col } is not a finite number within ±{ $max }
error-grid-discount = discount γ = { $value } is out of range: it must lie in [0, 1]
error-grid-noise = noise = { $value } is out of range: it must lie in [0, 1]
error-grid-living-reward = living reward = { $value } is out of range: it must be a finite number within ±{ $max }
error-grid-adjacent-noise = noise { $noise } is too large for the adjacent model: at row { $row }, column { $col } the { $count } unintended cells would take { $taken } and leave the intended move a negative probability (at most { $max } is allowed on this grid)

## Share links and the saved state
error-link-too-long = the link is too long ({ $length } characters; at most { $max })
error-link-format = the link is not an RL Lab layout link (it should start with #{ $prefix })
error-link-escape = the link is damaged: bad percent-escape at character { $at }
error-link-utf8 = the link is damaged: its text is not valid UTF-8
error-link-layout = the link's layout is invalid: { $error }
error-link-cut = the link is damaged: it was cut short (its end, with the check, is missing); nothing was opened and nothing of yours changed — copy the whole link again
error-link-shorter = the link is damaged: it is { $length } characters long but was made { $made } long (cut short); nothing was opened and nothing of yours changed — copy the whole link again
error-link-changed = the link is damaged: it does not match its check (changed since it was made); nothing was opened and nothing of yours changed — copy the whole link again
error-saved-corrupt = the saved layout is not readable ({ $detail })
error-saved-version = the saved layout was written by another version of RL Lab (format { $found }, this one reads { $reads })
error-saved-layout = the saved layout { $which } is invalid: { $error }
error-saved-current = (current)

## Typed numbers
error-number-empty = an empty field is not a number
error-number-nan = `{ $text }` is not a number
error-number-not-whole-text = `{ $text }` is not a whole number
error-number-not-whole = { $value } is not a whole number
error-number-range = { $value }{ $unit } is out of range: it must lie in { $range }

## Solving
error-solve-not-converged = did not converge: stopped at the cap of { $sweeps } sweeps with max |ΔU| = { $residual }
error-solve-diverging = the utilities grow without bound (after { $sweeps } sweeps): with γ = 1 some policy never reaches a terminal while collecting reward
error-solve-improper = the policy never reaches a terminal from state { $state }, so with γ = 1 its utility is not defined
error-solve-too-large = the exact solve handles at most { $max } states; this model has { $states }
error-solve-policy-shape = the policy has { $got } entries but the model has { $expected } states

error-exercise-outside = That cell is outside the grid.
error-exercise-wall = That cell is a wall: pick an open cell.
error-exercise-terminal = A terminal has no actions: ask for its utility U instead.
error-exercise-sweep-zero = Sweep 0 is U₀ = 0 everywhere: ask about sweep 1 or later, or the fixed point.
error-exercise-sweep-large = Sweep { $sweep } is too far: at most { $max }.
error-exercise-work = { $sweeps } sweeps of this { $cells }-cell grid are too much work for one question.
error-exercise-decimals = { $n } decimals are too many: at most { $max }.
error-exercise-answer = “{ $text }” is not an answer: type a number such as 0.75.
error-exercise-solve = The answer cannot be computed: { $error }
error-exercise-other = This exercise cannot be asked: { $error }
error-puzzle-not-converged = With these parameters the utilities do not converge (γ = 1 with a positive living reward grows without bound), so there is no greedy path to follow: use γ < 1.
error-puzzle-no-start = The layout has no start cell to follow the policy from.
error-puzzle-fixed = This puzzle keeps { $name } = { $value }; the slider says { $given }.

