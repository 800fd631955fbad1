# RL Lab — the Deep RL view: DQN with experience replay and REINFORCE with a network.
deep-view-label = Deep reinforcement learning

## Tasks and learners
deep-task = Task
deep-task-cartpole = Cart-pole (4 state variables)
deep-task-gridworld = Gridworld (Plan view's layout)
deep-task-catch = Catch (10 × 5 pixels)
deep-method = Learner
deep-method-dqn = DQN (experience replay)
deep-method-reinforce = REINFORCE (network policy)
deep-method-not-offered = REINFORCE is offered for the cart-pole and Catch; the gridworld trains with DQN.
deep-features = Input features φ(s)
deep-features-one-hot = one-hot (an input per cell)
deep-features-coordinates = coordinates (row, column)
deep-random-start = Episodes start in random open cells

## Settings
deep-settings = Settings
deep-seed = Seed
deep-limit = Episode limit
deep-limit-zero = The episode limit must be at least 1.
deep-stop-when-balanced = Stop once balanced (mean length ≥ 475, checked every 10 episodes)
deep-stop-when-solved = Stop once solved (catch rate ≥ 90 %, checked every 10 episodes)
deep-hyper = Hyper-parameters of { $method }
deep-architecture = { $layers ->
    [0] No hidden layer: a linear network.
    [one] One hidden layer of { $units } units.
   *[other] { $layers } hidden layers of { $units } units each.
}
deep-field-hidden-layers = Hidden layers
deep-field-hidden-units = Units per hidden layer
deep-field-learning-rate = Learning rate α (Adam)
deep-field-discount = Discount γ
deep-field-batch-size = Minibatch size B
deep-field-replay-capacity = Replay capacity N
deep-field-learning-starts = Learning starts at |D| =
deep-field-target-sync = Target sync every C gradient steps
deep-field-epsilon-end = Final ε
deep-field-epsilon-steps = ε decays over this many steps
deep-field-episodes-per-update = Episodes per update
deep-field-baseline-rate = Baseline's learning rate
deep-double = Double DQN target
deep-huber = Huber loss (off: squared error)
deep-baseline = Learned baseline V(s)
deep-standardise = Standardise the advantages
deep-epsilon-note = ε falls linearly from { $start } to { $end } over the first { $steps } steps; then it stays at { $end }.
deep-settings-stale = The settings changed: Train starts a new run.
deep-reset-settings = Reset to defaults
deep-setting-out-of-range = { $name }: { $value } is out of range; it must lie in { $range }. The previous value is kept.
deep-setting-refused = These settings are refused: { $reason }
deep-replay-too-big = A replay memory of { $capacity } states with { $inputs } inputs each is too large for the page: at most { $max } with these inputs (or use coordinate features).

## Training
deep-run = Training
deep-train = Train
deep-stop = Stop
deep-reset = Reset
deep-speed = Speed
deep-speed-max = as fast as possible
deep-speed-steps = { $steps } steps per second
deep-progress = Training progress (episodes)
deep-status-idle = Not trained yet: press Train.
deep-status-training = Training… { $episodes ->
    [one] 1 episode
   *[other] { $episodes } episodes
}, { $steps } steps, { $seconds } s
deep-status-checking = Checking the greedy policy after { $episodes } episodes: { $done } of { $total } evaluation episodes played
deep-status-stopped = Stopped after { $episodes } episodes ({ $steps } steps): Train continues.
deep-status-balanced = Balanced: the greedy policy's mean length over { $evaluated } evaluation episodes is { $mean } (goal { $goal }) after { $episodes } episodes ({ $steps } steps) in { $seconds } s.
deep-status-solved = Solved: the greedy policy caught { $rate } % of { $evaluated } balls (goal { $goal } %) after { $episodes } episodes ({ $steps } steps) in { $seconds } s.
deep-status-done = Done: { $episodes } episodes ({ $steps } steps).
deep-status-limit = Not solved within { $episodes } episodes.
deep-status-limit-best-cartpole = Not balanced within { $episodes } episodes. The network kept is the best one checked, from episode { $episode }: mean length { $mean } over { $evaluated } evaluation episodes (goal { $goal }); the later ones did worse.
deep-status-limit-best-catch = Not solved within { $episodes } episodes. The network kept is the best one checked, from episode { $episode }: catch rate { $rate } % over { $evaluated } games (goal { $goal } %); the later ones did worse.
deep-check-cartpole = Last check, after { $episode } episodes: mean length { $mean } over { $evaluated } evaluation episodes (goal 475).
deep-check-catch = Last check, after { $episode } episodes: catch rate { $rate } % over { $evaluated } games (goal 90 %).
deep-imported-network = Network loaded from { $file }.

## The greedy agent
deep-watch-heading = The greedy agent
deep-grid-heading = The network's Q and the greedy agent
deep-watch = Watch the greedy agent
deep-stop-watching = Stop watching
deep-watch-note = Watch plays the greedy policy of the network as it is now; it improves while training runs.
deep-watch-hint = Press “Watch the greedy agent”
deep-watch-hint-idle = Train first, then watch the greedy agent.
deep-watch-status = Episode { $episode }: { $steps } steps, reward { $reward }
deep-action-left = push left
deep-action-right = push right
deep-cart-caption = Greedy agent, episode { $episode }
deep-cart-caption-idle = Greedy agent
deep-cart-banner-fell = The pole fell after { $steps } steps
deep-cart-banner-balanced = Balanced for all { $steps } steps!
deep-cart-label = Cart-pole of the greedy agent: step { $steps }, θ = { $theta }°, x = { $x } m
deep-catch-left = left
deep-catch-stay = stay
deep-catch-right = right
deep-catch-label = Catch screen: the ball in row { $row }, column { $col }, the paddle in column { $paddle }; the network chooses { $action } ({ $values })
deep-catch-q-title = Q(s, a) of this screen
deep-catch-pi-title = π(a|s) of this screen
deep-grid-up = up
deep-grid-right = right
deep-grid-down = down
deep-grid-left = left
deep-grid-label = The network's Q on { $layout }, with the greedy agent

## The learned Q
deep-q-heading = The learned Q at x = ẋ = 0
deep-pi-heading = The learned policy at x = ẋ = 0
deep-phase-greedy-title = Greedy action (← blue, → orange)
deep-phase-max-title = max Q(s, a)
deep-phase-pi-title = π(push right | s)
deep-axis-theta = pole angle θ (°)
deep-axis-theta-dot = dθ/dt (rad/s)
deep-phase-label-idle = The learned Q over the pole's angle and angular velocity: not trained yet
deep-phase-label = Greedy action and max Q over θ and θ̇ at x = ẋ = 0: push right in { $right } % of the cells; max Q from { $lo } to { $hi }
deep-phase-label-pi = π(push right) over θ and θ̇ at x = ẋ = 0: above one half in { $right } % of the cells
deep-truth-heading = The tabular answer: value iteration
deep-truth-label = Value iteration's Q on { $layout }
deep-truth-note = Q* from value iteration on the true model, the same triangles as in the Plan and Learn views.
deep-imported-heading = The Q table from { $file }
deep-imported-label = The Q table from { $file }
deep-disagree = { $cells ->
    [0] The greedy actions agree in every cell.
    [one] The greedy actions differ in 1 cell.
   *[other] The greedy actions differ in { $cells } cells.
}
deep-clear-q = Compare with value iteration again
deep-catch-policy-heading = The greedy move for every screen
deep-catch-policy-caption = The ball in row { $row }: the greedy move for each paddle column (rows) and ball column (columns)
deep-catch-paddle-ball = paddle \ ball
deep-catch-policy-note = ← left, • stay, → right: argmax over a of Q(s, a); the framed cells have the ball above the paddle.
deep-catch-policy-note-pi = ← left, • stay, → right: the most probable move of π(a|s); the framed cells have the ball above the paddle.

## Learning curves
deep-charts-heading = Learning curves
deep-chart-episode = episode
deep-chart-return = Return per episode (moving average of { $window })
deep-chart-loss = Mean loss per episode
deep-chart-value = Mean max Q(s, a) per episode
deep-chart-value-baseline = Mean V(s) of the baseline per episode
deep-chart-epsilon = ε per episode
deep-chart-aria = { $title }: { $episodes } episodes, last value { $last }; { $syncs } target-network syncs marked
deep-syncs-note = The purple marks along the bottom of each chart (“target sync” in the legend) are the episodes in which the target network was synced (θ⁻ ← θ).
deep-chart-sync-legend = target sync
deep-empty-replay = Train to fill the replay memory: its stored states appear here.
deep-empty-td = Train: the TD errors of the last minibatch appear here.
deep-empty-q = Train to see the learned Q here.
deep-empty-pi = Train to see the learned policy here.

## The replay memory
deep-replay-heading = The replay memory D
deep-replay-count = D holds { $len } of N = { $capacity } transitions. The last minibatch replayed { $batch } of them: loss { $loss }, ‖∇‖ = { $norm }, after { $gradient_steps } gradient steps.
deep-replay-count-early = D holds { $len } of N = { $capacity } transitions; learning starts at { $starts }.
deep-replay-scatter-title = Stored states (θ, θ̇)
deep-scatter-left = pushed left
deep-scatter-right = pushed right
deep-scatter-batch = last minibatch
deep-replay-scatter-label = Stored states (θ, θ̇) of { $shown } of { $len } transitions, pushed left as blue circles and pushed right as orange triangles; the { $batch } states of the last minibatch ringed in black
deep-replay-heat-title-grid = Stored states per cell (framed: in the last minibatch)
deep-replay-heat-title-catch = Lit pixels of the stored screens (framed: in the last minibatch)
deep-replay-heat-label = Where the { $len } stored states are, darker for more; the most at row { $row }, column { $col }; the cells of the last minibatch framed in orange
deep-replay-empty = The replay memory is empty: press Train.
deep-td-title = TD errors δ = y − Q of the last minibatch
deep-td-axis = δ
deep-td-label = Histogram of the last minibatch's { $count } TD errors δ = y − Q, from { $lo } to { $hi }
deep-td-empty = No minibatch replayed yet.
deep-replay-none = REINFORCE keeps no replay memory: it learns from each whole episode it has just played, then forgets it.
deep-replay-note = Every step is stored in D (the oldest overwritten once it is full); each gradient step learns from a random minibatch of them, with the target y = r when s′ is terminal and otherwise y = r + γ max Q(s′, a′; θ⁻), so consecutive, correlated steps are not learned one after the other.
deep-replay-note-double = Every step is stored in D (the oldest overwritten once it is full); each gradient step learns from a random minibatch of them, with the Double DQN target y = r when s′ is terminal and otherwise y = r + γ Q(s′, argmax Q(s′, a′; θ); θ⁻) (the online network chooses a′, the target network values it), so consecutive, correlated steps are not learned one after the other.

## The network
deep-network-heading = The network
deep-network-empty = The network: not trained yet
deep-network-label = The layers { $sizes }, each line a weight shaded by |W|: the darkest lines are the largest weights
deep-net-inputs = { $count } inputs
deep-net-hidden = { $count } { $activation }
deep-net-q-outputs = { $count } Q values
deep-net-pi-outputs = { $count } action logits
deep-network-layer = Layer { $layer }: { $inputs } → { $outputs } ({ $activation }), mean |W| = { $mean }, max |W| = { $max }
deep-network-shown = (the { $shown } largest of { $total } weights drawn)
deep-download-network = Download the network (JSON)
deep-load-network = Load a network file
deep-download-q = Download the Q table (JSON)
deep-load-q = Load a Q table to compare
deep-files-note = Files are in RL Lab's documented JSON formats (rl-lab-network, rl-lab-q-table), as the command line reads and writes them.

## Files
deep-import-network-done = Loaded the network { $file } ({ $sizes }): Train continues from it.
deep-import-network-shape = { $file }: the network takes { $got_inputs } inputs and gives { $got_outputs } outputs, but this task needs { $inputs } inputs and { $outputs } outputs.
deep-import-failed = { $file } could not be used: { $reason }
deep-import-not-json = { $file } is not valid JSON: { $detail }
deep-import-not-network = { $file } is not an RL Lab network file (its format is “{ $found }”, expected “rl-lab-network”).
deep-import-version = { $file } is in format version { $version }; this RL Lab reads version 1.
deep-import-layer = { $file }, layer { $layer }: { $detail }
deep-import-q-done = Loaded the Q table { $file }: shown beside the network's Q.
deep-file-unreadable = Could not read { $file }: { $reason }
deep-new-layout = The layout changed in the Plan view (now { $layout }); this run keeps the one it started with.
deep-use-new-layout = Start over on the new layout
deep-phase-note = Each cell asks the network about the state (x = 0, ẋ = 0, θ, θ̇): left the action with the larger Q, right that Q. The watched cart-pole's state is ringed.
deep-phase-note-pi = Each cell asks the policy network about the state (x = 0, ẋ = 0, θ, θ̇): left its most probable push, right the probability of pushing right. The watched cart-pole's state is ringed.
