# RL Lab — the app's chrome: title, tabs, language, presenter mode.
app-title = RL Lab
app-subtitle-cartpole = CartPole-v1 (Barto, Sutton & Anderson 1983)
app-subtitle-edited = { $name } (edited)
tabs-label = Views
tab-plan = Plan: value & policy iteration
tab-learn = Learn: TD & Q-learning
tab-cartpole = Cart-pole
language = Language
presenter-button = Presenter mode (F)
number-refused = { $label }: { $reason }; it stays { $kept }.
slider-exact = { $label }, exact value
app-crashed = RL Lab hit an internal error and stopped: { $message } — reload the page to continue.
palette = Colours
palette-red-green = red–green
palette-blue-orange = blue–orange (colour-blind safe)
presenter-too-big = This { $rows } × { $cols } grid is too big to read from the back of the room: its cells are { $px } px here, and presenter mode needs { $min } px. Choose a smaller layout, or a bigger screen.
view-loading = Loading { $view }…
view-load-failed = { $view } could not be loaded: { $error }. Check the connection to the page's server and try again.
view-load-retry = Try again
lang-loading = Loading { $language }…
lang-load-failed = { $language } could not be loaded: { $error }. The page stays in { $current }; check the connection to the page's server and choose the language again.
lang-file-invalid = { $file } is not a catalogue file (line { $line })
lang-file-incomplete = { $file } lacks { $count ->
        [one] one of its messages
       *[other] { $count } of its messages
    } ({ $first } among them): an old or cut-off copy
lang-file-cut = { $file } ends in the middle of a line: the download was cut short
tab-demos = Demonstrations
tab-deep = Deep RL
tab-policy-search = Policy search
app-subtitle-deep = Deep RL: DQN with experience replay (Mnih et al. 2015) and REINFORCE with a network (Williams 1992)
app-subtitle-policy-search = Ball-in-a-cup (Kober & Peters 2009)
