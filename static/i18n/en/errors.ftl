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

## The cart-pole
error-cartpole-range = { $name } must lie in { $range }, got { $value }
error-cartpole-max-steps = max_steps must lie in [1, { $max }], got { $value }
error-cartpole-start-range = the start range { $start } must be ≥ 0 and below both limits (θ_max { $theta } rad, x_max { $x } m)
error-cartpole-params = bad cart-pole parameter: { $error }
error-cartpole-config = learner setting { $name } = { $value } is out of range
error-imitation-empty = no demonstrations to learn from
error-imitation-not-finite = demonstration { $index } has a state that is not finite
error-imitation-config = behaviour-cloning setting { $name } = { $value } is out of range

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

## Ball-in-a-cup (src/ball_in_cup/: physics, primitive, search, task, setup)
error-cup-range = { $label } ({ $name }) must lie in { $range }, got { $value }
error-cup-ball-big = the ball (radius { $ball } m) must be smaller than the cup's opening (inner half-width { $opening } m)
error-cup-string-short = the string ({ $length } m) must be longer than the cup's depth plus its wall and the ball's diameter ({ $needed } m), so the ball hangs clear of the cup
error-cup-too-many-steps = a rollout of { $duration } s at a step of { $step } s has more than { $max } steps
error-cup-name-gravity = gravity g
error-cup-name-string-length = the string's length L
error-cup-name-ball-radius = the ball's radius r_b
error-cup-name-ball-mass = the ball's mass m
error-cup-name-cup-inner-radius = the cup's opening r_in (half-width)
error-cup-name-cup-depth = the cup's depth H
error-cup-name-cup-wall = the cup's wall thickness w
error-cup-name-restitution = the restitution e
error-cup-name-contact-friction = the contact friction μ
error-cup-name-time-step = the time step τ_s
error-cup-name-duration = the rollout's length T
error-cup-name-max-hand-acceleration = the hand's acceleration limit a_max
error-cup-name-alpha = the reward's width α
error-cup-name-shaping = the shaping weight β
error-primitive-duration = the primitive's duration τ must lie in [0.1, 10] s, got { $value } s
error-primitive-basis-count = the number of basis functions per axis must lie in [2, 50], got { $value }
error-primitive-start = the start must be finite and within 1000 m, got ({ $x }, { $y }) m
error-primitive-theta-length = θ needs { $expected } numbers (2 × { $basis } weights{ $goal }), got { $got }
error-primitive-goal-part = { " " }+ 2 goal coordinates
error-primitive-theta-value = θ[{ $index }] = { $value } is not a finite number within ±1e6
error-primitive-length-mismatch = a demonstration needs as many positions as times, got { $positions } positions and { $times } times
error-primitive-too-few = a demonstration needs at least 2 samples, got { $got }
error-primitive-too-many = a demonstration has at most { $max } samples, got { $got }
error-primitive-not-finite = demonstration sample { $index }: the time and both coordinates must be finite
error-primitive-times = demonstration sample { $index }: times must increase (t = { $time } s after { $previous } s)
error-primitive-demonstration-length = the demonstration is { $value } s long; it must last between 0.1 and 10 s
error-primitive-singular = the least-squares fit of the demonstration is singular
error-search-config = search setting { $label } ({ $name }) = { $value } is out of range
error-search-name-step-size = the step size α
error-search-name-batch = REINFORCE's rollouts m per update
error-search-name-best-rollouts = PoWER's best rollouts σ
error-search-perturbations = finite differences need at least as many perturbations as parameters ({ $n }) and at most 1000, got { $value }
error-search-exploration = the exploration scales must be finite and in (0, 1000] m, got weights { $weights } m, goal { $goal } m
error-search-theta = θ₀ has { $got } numbers, the task needs { $expected }
error-task-params = bad ball-in-a-cup parameter: { $error }
error-task-primitive = bad motor primitive: { $error }
error-setup-json = the parameter file is not valid JSON for ball-in-a-cup: { $error }
error-setup-both = give either "primitive" or "demonstration", not both
error-setup-version = the file is version { $version } of the parameter format; this RL Lab reads version { $supported }
error-run-primitive = it gives a motor primitive ("primitive"), and the view starts from a demonstration; the command line runs it
error-run-theta = it gives a θ to start from ("theta"), and the view starts from the demonstration's fit; the command line runs it
error-run-learn-goal = it learns the goal too ("learn_goal": true), which the view does not; the command line runs it
error-run-budget = its rollout budget { $budget } is not in [1, { $max }]
