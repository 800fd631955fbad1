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
