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
view-loading = { $view } wird geladen …
view-load-failed = { $view } konnte nicht geladen werden: { $error }. Prüfe die Verbindung zum Server der Seite und versuche es erneut.
view-load-retry = Erneut versuchen
lang-loading = { $language } wird geladen …
lang-load-failed = { $language } konnte nicht geladen werden: { $error }. Die Seite bleibt auf { $current }; prüfe die Verbindung zum Server der Seite und wähle die Sprache erneut.
lang-file-invalid = { $file } ist keine Katalogdatei (Zeile { $line })
lang-file-incomplete = In { $file } { $count ->
        [one] fehlt { $count } Meldung
       *[other] fehlen { $count } Meldungen
    } (darunter { $first }): eine alte oder abgebrochene Kopie
lang-file-cut = { $file } endet mitten in einer Zeile: der Download wurde abgebrochen
tab-demos = Demonstrationen
tab-deep = Tiefes bestärkendes Lernen
tab-policy-search = Strategiesuche
app-subtitle-deep = Deep RL: DQN mit Erfahrungswiederholung (Mnih u. a. 2015) und REINFORCE mit einem Netz (Williams 1992)
app-subtitle-policy-search = Ball im Becher (Kober & Peters 2009)
