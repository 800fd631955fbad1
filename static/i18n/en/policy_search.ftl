# RL Lab — the Policy search view: ball-in-a-cup, motor primitives, PoWER and finite differences, teach-in.
ps-view = Policy search: ball-in-a-cup

## The learners
ps-method-power = PoWER
ps-method-fd = finite differences
ps-method-reinforce = REINFORCE

## Settings
ps-field-budget = Rollout budget
ps-field-sigma = Exploration σ of a weight (m)
ps-field-power-best = PoWER: best rollouts σ
ps-field-fd-step = Finite differences: step size α
ps-field-fd-p = Finite differences: perturbations p per update
ps-field-rf-step = REINFORCE: step size α
ps-field-rf-batch = REINFORCE: rollouts m per update
ps-field-basis = Basis functions K per axis
ps-field-alpha = Reward width α (m⁻²)
ps-field-shaping = Shaping weight β (0 = the notes' reward)
ps-field-gravity = Gravity g (m/s²)
ps-field-string = String length L (m)
ps-field-ball-radius = Ball radius r_b (m)
ps-field-ball-mass = Ball mass m (kg)
ps-field-cup = Cup opening r_in (m, half-width)
ps-field-cup-depth = Cup depth H (m)
ps-field-cup-wall = Cup wall thickness w (m)
ps-field-restitution = Restitution e of a bounce (0–1)
ps-field-friction = Contact friction μ (0–1)
ps-field-accel = Hand acceleration limit a_max (m/s²)
ps-field-time-step = Time step τ_s (s)
ps-field-duration = Rollout length T (s)
ps-range-open = ({ $min }{ $unit }, { $max }{ $unit }]
ps-range-closed = [{ $min }{ $unit }, { $max }{ $unit }]
ps-refused = { $label } = { $value }{ $unit } is refused: it must lie in { $range }. It stays { $kept }{ $unit }.
ps-refused-string-short = { $label } = { $value }{ $unit } is refused: the string must be longer than the cup's depth plus the ball's diameter ({ $needed }{ $unit }), so that the ball hangs clear of the cup. It stays { $kept }{ $unit }.
ps-refused-ball-big = { $label } = { $value }{ $unit } is refused: the opening must be wider than the ball (radius { $ball }{ $unit }). It stays { $kept }{ $unit }.
ps-refused-perturbations = { $label } = { $value }{ $unit } is refused: finite differences need at least as many perturbations as parameters (n = { $n }) and at most 1000. It stays { $kept }{ $unit }.
ps-refused-reason = { $label } = { $value }{ $unit } is refused: { $reason }. It stays { $kept }{ $unit }.
ps-p-follows-n = With the new K, p is the number of parameters again (p = n = { $n }).
ps-need-a-learner = At least one learner must take part.
ps-search-failed = The learners could not be set up with these settings: { $reason }.
ps-budget-used = Every learner has used its budget of { $budget } rollouts: raise the budget to continue, or press Reset.

## Teach-in
ps-teach-click = To teach a swing, hold the mouse button (or a finger) on the stage and drag: the cup follows. Release to finish.
ps-teach-cancelled = The drag was interrupted; the starting policy is as it was.
ps-teach-too-short = The demonstration lasted { $tau } s; it must last at least 0.1 s. The starting policy is as it was.
ps-teach-too-long = The demonstration lasted { $tau } s; it may last at most 10 s. The starting policy is as it was.
ps-teach-failed = The demonstration could not be fitted: { $reason }. The starting policy is as it was.
ps-defaults-failed = The default settings do not fit the current demonstration: { $reason }. The settings are as they were.
ps-taught = Your demonstration ({ $tau } s, { $samples } samples) is fitted with K = { $k } basis functions per axis and is now the starting policy θ₀. Press Train.
ps-start-builtin = Starting policy θ₀: the built-in demonstration ({ $tau } s) fitted with K = { $k } basis functions per axis; a rollout lasts { $duration } s; J(θ₀) = { $j }.
ps-start-taught = Starting policy θ₀: your demonstration ({ $tau } s, { $samples } samples) fitted with K = { $k } basis functions per axis; a rollout lasts { $duration } s; J(θ₀) = { $j }.

## The stage
ps-point = ({ $x }, { $y }) m
ps-string-taut = string taut
ps-string-slack = string slack
ps-ball-inside = the ball is in the cup
ps-ball-missed = the ball missed the cup
ps-ball-flying = the ball has not come down through the rim line yet
ps-outcome-caught = Caught at t_c = { $tc } s.
ps-outcome-missed = Missed: at t_c = { $tc } s the ball passed the rim line { $cm } cm from its middle.
ps-outcome-none = The ball never comes down through the rim line.
ps-stage = Ball-in-a-cup animation of { $what }: t = { $t } s of { $duration } s; cup at { $cup }, ball at { $ball }; { $string }; { $state }. { $outcome }
ps-stage-drag = Teaching: t = { $t } s; cup at { $cup }, ball at { $ball }; { $string }.
ps-shown-builtin = the starting policy (the built-in demonstration, J = { $j })
ps-shown-taught = the starting policy (your demonstration, J = { $j })
ps-shown-none = the starting policy ({ $method } has no rollouts yet, J = { $j })
ps-shown-best = { $method }'s best rollout (rollout { $k }, J = { $j })
ps-shown-latest = { $method }'s latest rollout (rollout { $k }, J = { $j })
ps-shown-rollout = { $method }'s rollout { $k } (J = { $j })

## Status
ps-status-idle = Press Train: the learners improve the starting policy side by side, from the same θ₀ and seed { $seed }.
ps-status-training = Training… { $n } of { $budget } rollouts each (seed { $seed }).
ps-status-stopped = Stopped after { $n } of { $budget } rollouts each (seed { $seed }); Train continues.
ps-status-done = Done: { $n } rollouts each (seed { $seed }).
ps-run-catch = first catch at rollout { $k }
ps-run-no-catch = no catch yet
ps-run-line = { $n } of { $budget } rollouts, { $updates } updates; best return { $best }; { $catch }.
ps-curves-empty = Return per rollout: no training yet.
ps-curves = Return per rollout, { $count ->
        [one] one learner
       *[other] { $count } learners
    }: { $a } { $b } { $c }
ps-update-none = { $method } has made no update yet.
ps-update-power = { $method }'s update { $update } weighted the { $count } best rollouts so far; { $caught } of them caught; returns { $lo } to { $hi }.
ps-update-fd = { $method }'s update { $update } used { $count } rollouts (θᵢ and its perturbations); { $caught } of them caught; returns { $lo } to { $hi }.
ps-update-reinforce = { $method }'s update { $update } used a batch of { $count } rollouts; { $caught } of them caught; returns { $lo } to { $hi }.

## The reward formula
ps-formula = r(t_c = { $t } s) = exp(−{ $alpha }·({ $xc } − { $xb })² − { $alpha }·({ $yc } − { $yb })²) = { $r }
ps-formula-negative = (−{ $v })
ps-formula-none = r = 0: the ball never came down through the rim line.
ps-formula-caught = Caught: the ball came down { $cm } cm from the rim's middle, inside the opening (|x_b − x_c| < r_in = { $rin } cm).
ps-formula-missed = Missed: the ball came down { $cm } cm from the rim's middle, outside the opening (r_in = { $rin } cm).
ps-formula-never = No crossing, no reward: the notes' r(t) is 0 unless the ball crosses the rim downward (the opening is ± { $rin } cm).

## The stage and its controls
ps-teach-hint = Teach a swing: drag the cup on the stage with the mouse or a finger — the ball swings on its string as you move — and release. Your motion, fitted with K basis functions per axis, becomes the starting policy θ₀. At a slower speed you demonstrate in slow motion.
ps-canvas-time = t = { $t } s
ps-canvas-teaching = Teaching: your drag is recorded
ps-canvas-cm = { $cm } cm
ps-canvas-scale = 10 cm
ps-banner-teaching = Swing the ball up and over the cup, then release
ps-banner-caught = Caught!
ps-banner-missed = Missed by { $cm } cm
ps-banner-never = No crossing: r = 0
ps-banner-hint = Drag the cup to teach a swing, or press Play
ps-play = Play
ps-pause = Pause
ps-restart = From the start
ps-seek-crossing = Go to t_c
ps-speed = Speed
ps-speed-real = real time (1×)
ps-speed-slow = slow motion { $v }×
ps-speed-fast = fast { $v }×
ps-show = Rollout shown
ps-show-start = the starting policy θ₀
ps-show-best = the best rollout
ps-show-latest = the latest rollout
ps-show-rollout = rollout number …
ps-show-learner = of the learner
ps-show-index = Rollout number (0 = θ₀)
ps-time = Time t (s)
ps-use-builtin = Use the built-in demonstration
ps-formula-heading = The reward at t_c
ps-formula-general = r(t_c) = exp(−α(x_c − x_b)² − α(y_c − y_b)²) at the moment t_c the ball crosses the rim line downward; r = 0 otherwise. (x_c, y_c) is the middle of the rim, (x_b, y_b) the ball.

## Settings
ps-settings = Settings
ps-settings-learners = Learners' settings
ps-settings-task = The task
ps-settings-hint = A new setting applies to the next runs: Train starts them afresh (the rollout budget only extends the runs). A new demonstration sets the rollout length T to its own length plus 0.4 s.
ps-default-settings = Default settings
ps-files = The run as a file
ps-download-run = Download the run (JSON)
ps-load-run = Load a run
ps-files-hint = The file holds everything that defines the runs: the task with τ_s and T, the demonstration (yours or the built-in one), K, the learners, their settings and the seed. rl-lab ball-in-cup train --learner power --params FILE --format json replays PoWER's run and prints the same returns.
ps-file-failed = { $name }: { $reason }
ps-load-failed = { $name } was not loaded: { $reason }. The view is as it was.
ps-loaded-builtin = Loaded the run { $name }: the built-in demonstration, seed { $seed }, a rollout lasts { $duration } s. Press Train to replay it.
ps-loaded-taught = Loaded the run { $name }: its demonstration ({ $tau } s), seed { $seed }, a rollout lasts { $duration } s. Press Train to replay it.

## The learners
ps-learners = Learners
ps-learners-legend = Side by side, same θ₀ and seed
ps-seed = Seed
ps-pace = Pace
ps-pace-fastest = as fast as possible
ps-pace-rate = { $n } rollouts/s per learner
ps-train = Train
ps-stop = Stop
ps-step-rollout = One rollout
ps-step-update = One update
ps-reset = Reset
ps-stale = These runs used other settings, another starting policy or other learners; Train starts new runs.
ps-progress = Rollouts of { $method }
ps-chart-title = Return J per rollout
ps-chart-x = rollout
ps-chart-y = return J
ps-chart-best = (best so far)
ps-chart-catch = { $method }: first catch, rollout { $k }
ps-chart-hint = Each marker is one rollout's return (PoWER ●, finite differences ▲, REINFORCE ×); the line is the best so far; a dashed vertical line marks a learner's first catch. Finite differences spend 1 + p rollouts on each gradient: θᵢ and its p perturbations; PoWER updates θ after every rollout, from the σ best so far.
ps-update-heading = The rollouts of one update
ps-update-learner = Learner
ps-update-empty = No update yet: press One update or Train.
ps-update-hint = The ball's path of each rollout up to t_c, faint, the best one bold; a green ring where the ball came down into the cup, a red cross where it missed, and the cup at that moment.
ps-primitive-heading = The motor primitive
ps-primitive-basis = The { $k } basis functions φᵢ(t) per axis (τ = { $tau } s)
ps-primitive-path = The hand's path: f = Σᵢ φᵢ wᵢ shapes it
ps-primitive-t = t (s)
ps-primitive-label = The motor primitive: the { $k } basis functions per axis over time, and the hand's path x(t), y(t) of { $what }, of θ₀ and of the demonstration.
ps-primitive-legend = Below: the hand's x(t) in blue and y(t) in orange (m) for the rollout shown (solid) and for θ₀ (dashed); the demonstration's samples as grey dots; t_c as a green dotted line.
ps-primitive-hint = τ² ÿ = α_z(β_z(g − y) − τẏ) + f(x) per axis; the phase x = exp(−α_x t/τ) runs from 1 to 0.01; the weights wᵢ are the policy parameters θ, so learning reshapes the path while the start and the goal stay.

# Errors (moved from errors.ftl: only this view makes them).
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
error-primitive-too-many-steps = the teach-in of a demonstration of { $duration } s at a step of { $step } s has more than { $max } steps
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
