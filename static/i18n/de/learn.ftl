# Die Ansicht Lernen: TD, Q-Lernen, SARSA und ADP aus Erfahrung.

## Lerner
learner-td-optimal = Passives TD: die optimale Strategie
learner-td-random = Passives TD: die Zufallsstrategie
learner-q-learning = Q-Lernen
learner-sarsa = SARSA
learner-dyna-q = Dyna-Q
learner-adp-active = ADP, aktiv (Erkundungsfunktion)
learner-adp-optimal = ADP, passiv: die optimale Strategie
learner-adp-random = ADP, passiv: die Zufallsstrategie
learner-short-td-optimal = TD (optimale π)
learner-short-td-random = TD (zufällige π)
learner-short-q-learning = Q-Lernen
learner-short-sarsa = SARSA
learner-short-dyna-q = Dyna-Q
learner-short-adp-active = ADP (aktiv)
learner-short-adp-optimal = ADP (optimale π)
learner-short-adp-random = ADP (zufällige π)
reference-optimal = U*
reference-random = U^π der Zufallsstrategie
rate-constant = konstantes α
rate-inverse = α(N) = 1/N
rate-decay = α(N) = C/(D + N)
traces-off = aus (ein Schritt)
traces-accumulating = akkumulierend
traces-replacing = ersetzend
describe-epsilon-decay = ε { $start } → { $end } über { $n ->
        [one] { $n } Episode
       *[other] { $n } Episoden
    }
describe-planning = { $n } Planungsschritte pro Schritt
describe-seed = Startwert { $seed }

## Status
learn-status-counts = { $episodes ->
        [one] { $episodes } Episode
       *[other] { $episodes } Episoden
    }, { $steps ->
        [one] { $steps } Schritt
       *[other] { $steps } Schritte
    }
learn-status-in-episode = {" "}(Episode { $episode }: Schritt { $step })
learn-status-mean-return = , mittlerer Ertrag der letzten { $n ->
        [one] Episode
       *[other] { $n } Episoden
    } = { $mean }
learn-running = Läuft: Episode { $done } von { $target }
learn-animating = Eine Episode wird animiert …
learn-ran = { $episodes } Episoden in { $ms } ms
learn-idle = Bereit
learn-setup-error = { $learner }: { $error }
learn-drive-error = Von Hand steuern: { $error }

## Der letzte Schritt, erklärt
learn-explain-label = Letzter Schritt von { $title }
learn-explain-none = { $title }: noch kein Schritt
learn-explain-heading = { $title }: der letzte Schritt
learn-explain-hint = Schritt drücken (oder den Agenten mit den Pfeiltasten steuern), um einen Übergang und seine Aktualisierung zu sehen.
learn-truth = wahres { $name } = { $value }
why-by-hand = von Hand
why-random-policy = π: zufällig
why-policy = π(s)
why-explored = erkundet, ε = { $epsilon }
why-greedy-epsilon = gierig, ε = { $epsilon }
why-optimistic = optimistisch: N(s,a) < Nₑ
why-greedy = gierig
explain-transition = Episode { $episode }, Schritt { $step }: s = { $s }, a = { $a } ({ $how }), r = { $r }, s′ = { $next }
explain-terminal = {" "}— ein Endzustand, U{ $next } = { $value }
explain-target = Ziel r + γ·{ $next } = { $target }; α = { $alpha } bei N = { $count }
explain-traces-rule = δ = r + γ·{ $next } − { $entry }; jeder Eintrag x ändert sich um α·δ·e(x), e die Eligibility Trace
explain-model-rule = N(s,a) und N(s,a,s′) zählen den Übergang; P̂(s′|s,a) = N(s,a,s′)/N(s,a); U wird nach jeder Episode aus P̂ und r̂ gelöst
explain-planning = dann { $n } Planungsschritte mit dem gelernten Modell
explain-end-terminal = Episode { $episode } endete nach { $steps } Schritten (Endzustand erreicht), Ertrag G = { $return }
explain-end-cap = Episode { $episode } endete nach { $steps } Schritten (Schrittlimit erreicht), Ertrag G = { $return }
learn-model-label = Gelerntes Modell
learn-model-heading = Das gelernte Modell P̂(s′ | { $cell }, a)
learn-model-action = Aktion a

## Die Ansicht
learn-label = Lernen aus Erfahrung
learn-loading = Das Gitter wird geladen …
learn-panel-title = Lerner { $n }: { $learner }
learn-learner-n = Lerner { $n }
learn-grid-label = { $title }: gelernte Werte auf { $name }
learn-true-grid-label = { $name }: wahre Werte
learn-no-traces = Dieser Lerner hat keine Eligibility Traces: unter Eligibility Traces Traces mit λ > 0 wählen, um e(s,a) zu sehen.
learn-true-label = Wahre Werte
learn-true-title = Wahre Werte { $reference } (mit dem Modell gelöst)
learn-true-hint = Dem soll sich der Lerner nähern: Wertiteration oder Strategiebewertung mit dem wahren P.
learn-layout-changed = Das Gitter hat sich in der Ansicht Planen geändert (jetzt { $name }); diese Lerner lernen weiter auf dem, mit dem sie begonnen haben.
learn-use-new-layout = Auf dem neuen Gitter neu beginnen
learn-drive-hint = Pfeiltasten: Lerner 1 selbst steuern — das Rauschen des Gitters wirkt weiter, und er lernt aus Ihren Zügen.
learn-drive-refused = Die Pfeiltasten steuern TD, ADP, Q-Lernen (ohne Traces) und Dyna-Q; SARSA wählt die nächste Aktion selbst.
learn-training = Training
learn-step = Schritt
learn-episode = Episode
learn-run = Starten
learn-stop = Stopp
learn-reset = Zurücksetzen
learn-run-episodes = Episoden pro Start
learn-progress = Trainingsfortschritt
learn-speed = Geschwindigkeit (Schritte pro Sekunde)
learn-show-q = Q-Werte zeigen (Dreiecke)
learn-show-true = Wahre Werte zeigen
learn-show-visits = Besuchszahlen N(s,a) (Heatmap)
learn-show-traces = Eligibility Traces e(s,a) (Heatmap; λ setzen)
learn-compare = Nebeneinander: ein zweiter Lerner
learn-second = Zweiter Lerner

## Einstellungen des Lerners
learn-settings = Einstellungen des Lerners
learn-learner = Lerner
learn-rate-schedule = Verlauf der Lernrate
learn-alpha = Lernrate α
learn-alpha-c = Konstante C in C/(D + N)
learn-alpha-d = Verschiebung D in C/(D + N)
learn-exploration = Erkundung
learn-epsilon-greedy = ε-gierig, ε fallend
learn-exploration-function = Erkundungsfunktion f(u, n)
learn-eps-start = ε am Anfang
learn-eps-end = ε am Ende
learn-eps-decay = ε fällt über (Episoden)
learn-r-plus = Optimistische Belohnung R⁺
learn-n-e = Versuche pro Aktion Nₑ
learn-traces = Eligibility Traces
learn-lambda = Abklingen der Traces λ
learn-planning = Planungsschritte pro Schritt
learn-step-cap = Schrittlimit pro Episode
learn-seed = Startwert
learn-random-start = Zufälliger Start (jede freie Zelle)

## Diagramme
chart-learning-curves = Lernkurven
chart-returns-title = Ertrag pro Episode (gleitender Mittelwert über { $window })
chart-returns-label = Ertrag pro Episode über { $n } Episoden, mit gleitendem Mittelwert
chart-rms-title = RMS-Fehler des gelernten U gegenüber { $reference }
chart-rms-label = RMS-Fehler der gelernten Werte gegenüber { $reference } über { $n } Episoden
chart-episode = Episode
learn-heat-visits = Besuchszahlen N(s,a)
learn-heat-traces = Eligibility Traces e(s,a)
learn-heat-range = 0 … { $max } (logarithmische Skala)
learn-td-no-q = Passives TD lernt die Nutzen U(s) der Strategie, der es folgt, nicht Q(s, a): es gibt keine Q-Dreiecke. Die Pfeile sind eine Vorausschau um einen Schritt mit dem wahren Modell P, das TD nicht kennt.
learn-td-arrows = Die Pfeile sind eine Vorausschau um einen Schritt mit dem wahren Modell P, das passives TD nicht kennt: es lernt nur U(s).
explain-slip = {" "}— versuchte { $tried }, rutschte { $went }
explain-slip-stayed = {" "}— versuchte { $tried }, rutschte gegen eine Wand und blieb
learn-settings-pending = Die neuen Einstellungen gelten ab dem nächsten Zurücksetzen; bis dahin lernen die Lernenden weiter wie bisher ({ $settings }) und behalten, was sie gelernt haben.
learn-settings-apply = Mit den neuen Einstellungen zurücksetzen

## Q-Tabellen-Dateien (die Tabs Lernen und Deep RL)
learn-q-files = Q-Tabellen-Dateien
learn-download-q = Q-Tabelle herunterladen (JSON)
learn-load-q-compare = Q-Tabelle zum Vergleich laden
learn-load-q-continue = Von einer Q-Tabelle aus weiterlernen
learn-q-files-note = Das Q von Lerner 1 im JSON-Format rl-lab-q-table von RL Lab, wie rl-lab learn … --save-q es schreibt. Weiterlernen ersetzt das Q von Lerner 1; seine Besuchszähler N(s, a) und Episoden stehen nicht in der Datei und bleiben, wie sie sind.
learn-q-loaded = Q-Tabelle { $file } geladen: neben Lerner 1 gezeigt.
learn-q-continued = Lerner 1 lernt von der Q-Tabelle { $file } aus weiter.
learn-q-refused = Von { $file } aus kann nicht weitergelernt werden: { $error }
learn-file-unreadable = { $file } konnte nicht gelesen werden: { $reason }
learn-loaded-title = Q-Tabelle aus { $file }
learn-loaded-grid-label = Die Q-Tabelle aus { $file } auf { $name }: größtes Q und gierige Aktion je Zelle
learn-loaded-compare = Verglichen mit Lerner 1: dieselbe gierige Aktion in { $agree } von { $open } Zellen; der größte Unterschied in Q ist { $diff }.
learn-clear-loaded = Geladene Q-Tabelle ausblenden
q-table-not-json = { $file } ist kein gültiges JSON: { $detail }
q-table-not-q-table = { $file } ist keine Q-Tabelle von RL Lab (ihr Format ist „{ $found }“, erwartet „rl-lab-q-table“).
q-table-version = { $file } hat die Formatversion { $version }; dieses RL Lab liest Version 1.
q-table-no-version = { $file } hat keine Formatversion; eine Q-Tabelle von RL Lab hat "version": 1.
q-table-bad-version = { $file } gibt als Formatversion { $found } an; eine Q-Tabelle von RL Lab hat "version": 1.
q-table-actions = { $file }: Die Aktionen müssen als up, right, down, left aufgeführt sein (sie sind { $found }).
q-table-shape-rows = { $file } gibt { $rows } × { $cols } an, sein q hat aber { $got } Zeilen.
q-table-shape-entries = { $file } gibt { $rows } × { $cols } an, Zeile { $row } seines q hat aber { $got } Einträge.
q-table-value = { $file }: Q in Zeile { $row }, Spalte { $col }, Aktion { $action } ist keine endliche Zahl.
q-table-size = { $file } ist eine { $rows } × { $cols }-Tabelle, das Layout ist aber { $layout_rows } × { $layout_cols }.
q-table-cell-missing = { $file }, Zeile { $row }, Spalte { $col }: Eine offene Zelle hat keine Q-Werte.
q-table-cell-blocked = { $file }, Zeile { $row }, Spalte { $col }: Eine Wand oder ein Endzustand hat Q-Werte (dort muss null stehen).
learn-drive-pad = Lernenden 1 steuern
learn-drive-up = Nach oben steuern
learn-drive-left = Nach links steuern
learn-drive-down = Nach unten steuern
learn-drive-right = Nach rechts steuern

## Tastenkürzel (die Hilfe, geöffnet mit ?)
keys-learn-step = Schritt: ein Übergang jedes Lerners, erklärt
keys-learn-episode = Episode: eine ganze Episode, animiert
keys-learn-run = Die eingestellte Zahl an Episoden starten, oder Stopp
keys-learn-reset = Die Lerner zurücksetzen (von vorn beginnen)
keys-learn-drive = Lerner 1 von Hand steuern (das Rauschen wirkt weiter)
learn-shortcuts = Tastenkürzel (?)

# Errors (moved from errors.ftl: only this view makes them).
## Lernen auf dem Gitter
error-learn-alpha = Lernrate α = { $value } liegt außerhalb des Bereichs: sie muss in (0, 1] liegen
error-learn-decay = Lernratenkonstante c = { $value } liegt außerhalb des Bereichs: c/(c + N) braucht ein endliches c > 0
error-learn-decay-offset = die Lernrate { $c }/({ $d } + N) liegt außerhalb des Bereichs: die erste Aktualisierung hätte α = { $c }/({ $d } + 1) > 1; D muss mindestens C − 1 sein
error-learn-rate-syntax = die Lernrate `{ $text }` ist nicht lesbar: erwartet wird eine Zahl in (0, 1] wie 0.1, `1/N` oder `C/(D+N)` wie `60/(59+N)`
error-learn-epsilon = ε { $which } = { $value } liegt außerhalb des Bereichs: es muss in [0, 1] liegen
error-learn-epsilon-syntax = ε `{ $text }` ist nicht lesbar: erwartet wird eine Zahl in [0, 1] wie 0.1 oder START..ENDE wie 1..0.05
error-learn-optimistic = die Erkundungsbelohnung R⁺ = { $value } ist keine endliche Zahl innerhalb von ±1e6
error-learn-lambda = λ = { $value } liegt außerhalb des Bereichs: es muss in [0, 1] liegen
error-learn-step-cap = das Schrittlimit muss mindestens 1 sein
error-learn-initial = der Anfangswert { $value } ist keine endliche Zahl innerhalb von ±1e6
error-learn-planning = Dyna-Q-Planungsschritte = { $value }: erlaubt sind höchstens { $max } je echtem Schritt
error-learn-traces = Eligibility Traces gibt es nicht mit { $learner }; für Traces td, q-learning oder sarsa verwenden
error-learn-policy-shape = die Strategie hat { $got } Einträge, das Gitter aber { $expected } Zellen
error-learn-policy-missing = die Strategie gibt für die freie Zelle in Zeile { $row }, Spalte { $col } keine Aktion an
error-learn-state = Zustand { $state } liegt außerhalb des Bereichs: das Gitter hat { $states } Zellen
error-learn-not-open = die Zelle in Zeile { $row }, Spalte { $col } ist nicht frei, der Agent kann dort nicht handeln
error-learn-impossible = von Zeile { $row }, Spalte { $col } erreicht die Bewegung { $action } Zeile { $row2 }, Spalte { $col2 } nicht (P = 0)
error-learn-reward = die Belohnung { $value } ist keine endliche Zahl
error-learn-not-by-hand = { $learner } wählt seine nächste Aktion selbst; von Hand steuern lassen sich TD, ADP, Q-Lernen (ohne Traces) oder Dyna-Q
error-learn-q-not-learned = { $learner } lernt kein Q (TD lernt U, ADP ein Modell); nur Q-Lernen, SARSA und Dyna-Q können von einer Q-Tabelle aus weiterlernen
learn-status-no-optimum = ; kein U* zum Vergleich: die Wertiteration konvergiert auf diesem Gitter nicht (γ = 1 mit einer Belohnung fürs Nie-Enden?)
