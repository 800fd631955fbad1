# The Cart-pole view.
cp-label = Cart-pole
cp-caption-play = You are pushing (← →)
cp-caption-watch = Watching { $slot }: { $name }
cp-banner-fell = The pole fell (θ = { $theta }°) after { $steps } steps
cp-banner-left-track = The cart left the track (x = { $x } m) after { $steps } steps
cp-banner-limit = Balanced for all { $steps } steps!
cp-banner-start = Press ← or → (or Push left / Push right) to start
cp-banner-paused = Paused
cp-step-word = step
cp-anim-label = Cart-pole animation ({ $caption }): step { $step }, t = { $t } s, x = { $x } m, θ = { $theta }°{ $push }{ $banner }
cp-anim-pushing-left = , pushing left
cp-anim-pushing-right = , pushing right
cp-play-none = Your episodes are recorded (state, action) for the imitation learner.
cp-play-recorded = Recorded { $episodes ->
        [one] { $episodes } episode
       *[other] { $episodes } episodes
    } ({ $pairs } state–action pairs) for the imitation learner.
cp-push-left = ← Push left
cp-push-right = Push right →
cp-pause = Pause
cp-resume = Resume
cp-new-episode = New episode
cp-speed = Speed
cp-speed-real = real time (1×)
cp-speed-slow = slow motion { $speed }×
cp-speed-fast = fast forward { $speed }×
cp-best = Best so far: { $steps } steps
cp-forget-play = Forget my play
cp-trace-label = x and θ over the current episode, { $steps } steps
cp-trace-x = cart position x (m)
cp-trace-theta = pole angle θ (°)
cp-trace-time = t (s)

## Learners
cp-learners = Learners
cp-learner-a = Learner A
cp-learner-b = Learner B (side by side)
cp-learner-none = none
cp-learner-boxes = BOXES + Q-learning
cp-learner-reinforce = REINFORCE
cp-learner-finite-difference = Finite-difference policy search
cp-learner-imitation-play = Imitation: clone my play
cp-learner-imitation-demo = Imitation: clone the built-in controller
cp-seed = Seed
cp-limit = Episode limit
cp-train = Train
cp-stop = Stop
cp-train-hint = Training stops when the greedy policy reaches { $steps } steps on { $episodes } of { $episodes } evaluation episodes from random starts (checked every { $chunk } episodes), or at the episode limit. Both learners use the same seed.
cp-curves-part = { $slot } { $learner } over { $episodes } episodes
cp-curves-none = Learning curves: no training yet
cp-curves-label = Learning curves (episode length per episode): { $parts }
cp-curves-title = Episode length per training episode
cp-curves-x = training episode
cp-curves-y = steps
cp-not-trained = Not trained yet: press Train.
cp-status-training = Training… { $s } s
cp-status-stopped = Stopped (Train continues)
cp-status-solved = Reached { $steps } steps on { $evaluations }/{ $evaluations } evaluation episodes after { $episodes } episodes in { $s } s
cp-status-clone-solved = The clone reaches { $steps } steps on all { $evaluations } evaluation episodes
cp-status-clone-fails = The clone does not always balance
cp-status-out = Not solved within { $episodes } episodes
cp-evaluation = greedy policy: { $successes }/{ $episodes } evaluation episodes reach { $steps } (mean { $mean } steps)
cp-progress = Training progress { $slot }
cp-stats-play = Your { $episodes } episodes ({ $pairs } pairs)
cp-stats-episodes = Episodes { $episodes }
cp-stats-best = {" "}· best { $best } · average of the last 100: { $mean }
cp-stale = Trained on earlier physics parameters; Watch runs it on the current ones.
cp-watch = Watch { $slot }
cp-boxes = BOXES
cp-boxes-heading = The 162 BOXES ({ $slot }): each box's preferred push
cp-boxes-label = BOXES of learner { $slot }: 3 × 3 × 6 × 3 = 162 boxes; the cart-pole is in box { $box }, which prefers to { $preferred }
cp-boxes-right = push right
cp-boxes-left = push left
cp-boxes-none = no preference yet
cp-boxes-hint = Rows: θ̇ (3 groups) × θ (6 bins); columns: ẋ (3 groups) × x (3 bins). ← blue, → orange (stronger colour: larger Q difference), grey: not tried yet; the yellow box holds the cart-pole now.
cp-imitation-label = Where the clone fails
cp-imitation-heading = Imitation: where the clone of your play fails
cp-imitation-left-track = the cart left the track at x = { $x } m
cp-imitation-fell-right = the pole fell to the right (θ = { $theta }°)
cp-imitation-fell-left = the pole fell to the left (θ = { $theta }°)
cp-imitation-fails = The clone balanced { $successes }/{ $episodes } evaluation episodes. In episode { $episode } { $how } after { $steps } steps, in a state { $novelty } standard deviations from anything you recorded: it fails where your play never went.
cp-imitation-balanced = The clone balanced all { $episodes } evaluation episodes: your play covered the states it meets.
cp-imitation-weights = Clone: push right iff { $formula }
cp-watch-fail = Watch it fail
cp-imitation-canvas = Your recorded states (θ, θ̇) and the clone's failing episode
cp-imitation-title = Your play (grey) and the clone's failing episode (red)
cp-imitation-nothing = Imitation: nothing recorded yet. Play a few episodes with ← and → first.
cp-imitation-error = Imitation: { $error }

## Physics
cp-params = Physics parameters
cp-physics = Physics
cp-field-gravity = Gravity g (m/s²)
cp-field-cart-mass = Cart mass M (kg)
cp-field-pole-mass = Pole mass m (kg)
cp-field-half-length = Pole half-length ℓ (m)
cp-field-force = Push force |F| (N)
cp-field-tau = Time step τ (s)
cp-field-theta-threshold = Angle limit θ_max (°)
cp-field-x-threshold = Track limit x_max (m)
cp-field-max-steps = Step limit
cp-field-start-range = Start range ± (each variable)
cp-integrator = Integrator
cp-integrator-euler = Euler (Gymnasium)
cp-integrator-semi-implicit = semi-implicit Euler
cp-reward = Reward
cp-reward-step = +1 per step (Gymnasium)
cp-reward-failure = −1 on failure (BOXES): a delayed reward, nothing until the pole falls
cp-reset-defaults = Reset to defaults
cp-rejected = { $label } = { $value } rejected: { $error }. The previous value { $kept } is kept.
cp-max-steps-page = { $label }: at most { $max } steps on this page (longer episodes would freeze it); { $kept } is kept.
cp-limit-range = Episode limit must lie in [1, 1000000], got { $value }.

## Keyboard shortcuts (the overlay opened with ?)
keys-cp-left = Push the cart left (your turn)
keys-cp-right = Push the cart right (your turn)
keys-cp-pause = Pause or resume the animation
keys-cp-new = A new episode from a random start
keys-cp-train = Train the chosen learners, or Stop
cp-shortcuts = Keyboard shortcuts (?)

# Errors (moved from errors.ftl: only this view makes them).
## The cart-pole
error-cartpole-range = { $name } must lie in { $range }, got { $value }
error-cartpole-max-steps = max_steps must lie in [1, { $max }], got { $value }
error-cartpole-start-range = the start range { $start } must be ≥ 0 and below both limits (θ_max { $theta } rad, x_max { $x } m)
error-cartpole-params = bad cart-pole parameter: { $error }
error-cartpole-config = learner setting { $name } = { $value } is out of range
error-imitation-empty = no demonstrations to learn from
error-imitation-not-finite = demonstration { $index } has a state that is not finite
error-imitation-config = behaviour-cloning setting { $name } = { $value } is out of range
