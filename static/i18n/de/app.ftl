# RL Lab — der Rahmen der App: Titel, Reiter, Sprache, Präsentationsmodus.
app-title = RL Lab
app-subtitle-cartpole = CartPole-v1 (Barto, Sutton & Anderson 1983)
app-subtitle-edited = { $name } (bearbeitet)
tabs-label = Ansichten
tab-plan = Planen: Wert- und Strategieiteration
tab-learn = Lernen: TD und Q-Lernen
tab-cartpole = Wagen mit Stab
language = Sprache
presenter-button = Präsentationsmodus (F)
number-refused = { $label }: { $reason }; es bleibt { $kept }.
slider-exact = { $label }, genauer Wert
app-crashed = RL Lab ist auf einen internen Fehler gestoßen und hat angehalten: { $message } — laden Sie die Seite neu, um weiterzumachen.
palette = Farben
palette-red-green = Rot–Grün
palette-blue-orange = Blau–Orange (farbenblind-sicher)
presenter-too-big = Dieses { $rows } × { $cols }-Gitter ist zu groß, um es von hinten im Hörsaal zu lesen: Seine Zellen sind hier { $px } px groß, der Präsentationsmodus braucht { $min } px. Wähle ein kleineres Layout oder einen größeren Bildschirm.
