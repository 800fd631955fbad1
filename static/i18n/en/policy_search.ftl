# RL Lab — the Policy search view: ball-in-a-cup, motor primitives, PoWER and finite differences, teach-in.
tab-policy-search = Policy search
app-subtitle-policy-search = Ball-in-a-cup (Kober & Peters 2009)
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
ps-field-string = String length L (m)
ps-field-cup = Cup opening r_in (m, half-width)
ps-field-accel = Hand acceleration limit a_max (m/s²)
ps-range-open = ({ $min }{ $unit }, { $max }{ $unit }]
ps-range-closed = [{ $min }{ $unit }, { $max }{ $unit }]
ps-refused = { $label } = { $value }{ $unit } is refused: it must lie in { $range }. It stays { $kept }{ $unit }.
ps-refused-string-short = { $label } = { $value }{ $unit } is refused: the string must be longer than the cup's depth plus the ball's diameter ({ $needed }{ $unit }), so that the ball hangs clear of the cup. It stays { $kept }{ $unit }.
ps-refused-ball-big = { $label } = { $value }{ $unit } is refused: the opening must be wider than the ball (radius { $ball }{ $unit }). It stays { $kept }{ $unit }.
ps-refused-perturbations = { $label } = { $value }{ $unit } is refused: finite differences need at least as many perturbations as parameters (n = { $n }) and at most 1000. It stays { $kept }{ $unit }.
ps-refused-other = { $label } = { $value }{ $unit } is refused: the task cannot be built with it. It stays { $kept }{ $unit }.
ps-p-follows-n = With the new K, p is the number of parameters again (p = n = { $n }).
ps-need-a-learner = At least one learner must take part.
ps-search-failed = The learners could not be set up with these settings.
ps-budget-used = Every learner has used its budget of { $budget } rollouts: raise the budget to continue, or press Reset.

## Teach-in
ps-teach-click = To teach a swing, hold the mouse button (or a finger) on the stage and drag: the cup follows. Release to finish.
ps-teach-cancelled = The drag was interrupted; the starting policy is as it was.
ps-teach-too-short = The demonstration lasted { $tau } s; it must last at least 0.1 s. The starting policy is as it was.
ps-teach-too-long = The demonstration lasted { $tau } s; it may last at most 10 s. The starting policy is as it was.
ps-teach-failed = The demonstration could not be fitted; the starting policy is as it was.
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
