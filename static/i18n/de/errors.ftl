# Fehler des Kerns, wie die Kommandozeile sie ausgibt und die App sie zeigt.

## Gitterdateien (Zeile und Spalte zählen ab 1)
error-at-line = Zeile { $line }, Spalte { $column }: { $error }
error-unknown-token = unbekannte Zelle `{ $token }`: erwartet wird `.` (frei), `#` (Wand), `S` (Start), eine Zahl wie `+1` (Belohnung eines Endzustands) oder `r` und eine Zahl wie `r-1` (Zelle mit Belohnung)
error-bad-number = falsche Zahl `{ $text }`: erwartet wird eine endliche Zahl wie 1, -0.04 oder +100
error-unknown-key = unbekannter Schlüssel `{ $key }`: erwartet wird einer von name, gamma, noise, noise_model, living_reward, reward_convention
error-duplicate-key = `{ $key }` ist zweimal angegeben
error-unknown-value = unbekannter Wert für { $key }: `{ $value }`: erwartet wird { $expected }
error-header-after-grid = Kopfzeile `{ $key }:` nach Beginn des Gitters: Kopfzeilen gehören vor die erste Gitterzeile
error-ragged = ungleiche Zeilen: diese Zeile hat { $found } Zellen, die erste aber { $expected }
error-no-grid = kein Gitter: nach dem Kopf wird eine Zeile mit Zellen je Gitterzeile erwartet
error-too-large = zu groß: höchstens { $max } Zeilen und { $max } Spalten
error-json-syntax = kein Gitter im JSON-Format: { $detail }
error-json-cell = Zeile { $row }, Spalte { $col }: { $error }
error-json-ragged = ungleiche Zeilen: Zeile { $row } hat { $found } Zellen, Zeile 1 aber { $expected }

## Gitterwelten
error-grid-empty = das Gitter ist leer: es braucht mindestens eine Zeile und eine Spalte
error-grid-too-large = das Gitter ist { $rows } × { $cols } groß; unterstützt werden höchstens { $max } × { $max }
error-grid-cell-count = für die Größe des Gitters werden { $expected } Zellen erwartet, es sind { $got }
error-grid-no-open = keine freie Zelle: das Gitter braucht mindestens eine Zelle, auf der der Agent stehen kann (frei `.`, Start `S` oder Zelle mit Belohnung)
error-grid-two-starts = mehr als eine Startzelle: (Zeile { $r1 }, Spalte { $c1 }) und (Zeile { $r2 }, Spalte { $c2 })
error-grid-bad-reward = die Belohnung { $value } in Zeile { $row }, Spalte { $col } ist keine endliche Zahl innerhalb von ±{ $max }
error-grid-discount = Diskontfaktor γ = { $value } liegt außerhalb des Bereichs: er muss in [0, 1] liegen
error-grid-noise = Rauschen = { $value } liegt außerhalb des Bereichs: es muss in [0, 1] liegen
error-grid-living-reward = Belohnung pro Schritt = { $value } liegt außerhalb des Bereichs: sie muss eine endliche Zahl innerhalb von ±{ $max } sein
error-grid-adjacent-noise = das Rauschen { $noise } ist für das Nachbarmodell zu groß: in Zeile { $row }, Spalte { $col } würden die { $count } unbeabsichtigten Zellen { $taken } erhalten und der beabsichtigten Bewegung eine negative Wahrscheinlichkeit lassen (auf diesem Gitter sind höchstens { $max } erlaubt)

## Links zum Teilen und der gespeicherte Zustand
error-link-too-long = der Link ist zu lang ({ $length } Zeichen; höchstens { $max })
error-link-format = das ist kein RL-Lab-Gitterlink (er sollte mit #{ $prefix } beginnen)
error-link-escape = der Link ist beschädigt: falsch kodiertes Zeichen an Stelle { $at }
error-link-utf8 = der Link ist beschädigt: sein Text ist kein gültiges UTF-8
error-link-layout = das Gitter im Link ist ungültig: { $error }
error-saved-corrupt = das gespeicherte Gitter ist nicht lesbar ({ $detail })
error-saved-version = das gespeicherte Gitter stammt von einer anderen Version von RL Lab (Format { $found }, diese liest { $reads })
error-saved-layout = das gespeicherte Gitter { $which } ist ungültig: { $error }
error-saved-current = (aktuell)

## Eingegebene Zahlen
error-number-empty = ein leeres Feld ist keine Zahl
error-number-nan = `{ $text }` ist keine Zahl
error-number-not-whole-text = `{ $text }` ist keine ganze Zahl
error-number-not-whole = { $value } ist keine ganze Zahl
error-number-range = { $value }{ $unit } liegt außerhalb des Bereichs: erlaubt ist { $range }

## Lösen
error-solve-not-converged = nicht konvergiert: beim Limit von { $sweeps } Durchläufen angehalten, max |ΔU| = { $residual }
error-solve-diverging = die Nutzenwerte wachsen unbegrenzt (nach { $sweeps } Durchläufen): bei γ = 1 erreicht eine Strategie nie einen Endzustand und sammelt dabei Belohnung
error-solve-improper = die Strategie erreicht von Zustand { $state } aus nie einen Endzustand, deshalb ist ihr Nutzen bei γ = 1 nicht definiert
error-solve-too-large = das exakte Lösen schafft höchstens { $max } Zustände; dieses Modell hat { $states }
error-solve-policy-shape = die Strategie hat { $got } Einträge, das Modell aber { $expected } Zustände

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

## Der Wagen mit Stab
error-cartpole-range = { $name } muss in { $range } liegen, erhalten: { $value }
error-cartpole-max-steps = max_steps muss in [1, { $max }] liegen, erhalten: { $value }
error-cartpole-start-range = der Startbereich { $start } muss ≥ 0 sein und unter beiden Grenzen liegen (θ_max { $theta } rad, x_max { $x } m)
error-cartpole-params = falscher Wagen-Parameter: { $error }
error-cartpole-config = die Lerner-Einstellung { $name } = { $value } liegt außerhalb des Bereichs
error-imitation-empty = keine Demonstrationen zum Lernen
error-imitation-not-finite = Demonstration { $index } enthält einen Zustand, der nicht endlich ist
error-imitation-config = die Einstellung des Verhaltensklonens { $name } = { $value } liegt außerhalb des Bereichs

error-exercise-outside = Diese Zelle liegt außerhalb des Gitters.
error-exercise-wall = Diese Zelle ist eine Wand: Wählen Sie eine freie Zelle.
error-exercise-terminal = Ein Endzustand hat keine Aktionen: Fragen Sie stattdessen nach seinem Nutzen U.
error-exercise-sweep-zero = Durchlauf 0 ist überall U₀ = 0: Fragen Sie nach Durchlauf 1 oder später oder nach dem Fixpunkt.
error-exercise-sweep-large = Durchlauf { $sweep } ist zu weit: höchstens { $max }.
error-exercise-work = { $sweeps } Durchläufe dieses Gitters mit { $cells } Zellen sind zu viel Arbeit für eine Frage.
error-exercise-decimals = { $n } Nachkommastellen sind zu viele: höchstens { $max }.
error-exercise-answer = „{ $text }“ ist keine Antwort: Geben Sie eine Zahl wie 0,75 ein.
error-exercise-solve = Die Antwort lässt sich nicht berechnen: { $error }
error-exercise-other = Diese Aufgabe lässt sich nicht stellen: { $error }
error-puzzle-not-converged = Mit diesen Parametern konvergieren die Nutzen nicht (γ = 1 mit positiver Lebensbelohnung wächst unbeschränkt), also gibt es keinen gierigen Pfad: Nehmen Sie γ < 1.
error-puzzle-no-start = Das Layout hat keine Startzelle, von der aus der Strategie gefolgt werden kann.
error-puzzle-fixed = Dieses Rätsel hält { $name } = { $value } fest; der Schieberegler zeigt { $given }.

## Ball im Becher (src/ball_in_cup/: physics, primitive, search, task, setup)
error-cup-range = { $label } ({ $name }) muss in { $range } liegen, erhalten: { $value }
error-cup-ball-big = der Ball (Radius { $ball } m) muss kleiner sein als die Becheröffnung (innere halbe Breite { $opening } m)
error-cup-string-short = die Schnur ({ $length } m) muss länger sein als die Bechertiefe samt Wand plus der Balldurchmesser ({ $needed } m), damit der Ball frei unter dem Becher hängt
error-cup-too-many-steps = ein Durchlauf von { $duration } s mit einem Schritt von { $step } s hat mehr als { $max } Schritte
error-cup-name-gravity = die Schwerebeschleunigung g
error-cup-name-string-length = die Schnurlänge L
error-cup-name-ball-radius = der Ballradius r_b
error-cup-name-ball-mass = die Ballmasse m
error-cup-name-cup-inner-radius = die Becheröffnung r_in (halbe Breite)
error-cup-name-cup-depth = die Bechertiefe H
error-cup-name-cup-wall = die Wandstärke des Bechers w
error-cup-name-restitution = die Stoßzahl e
error-cup-name-contact-friction = die Kontaktreibung μ
error-cup-name-time-step = der Zeitschritt τ_s
error-cup-name-duration = die Länge des Durchlaufs T
error-cup-name-max-hand-acceleration = die Beschleunigungsgrenze der Hand a_max
error-cup-name-alpha = die Breite der Belohnung α
error-cup-name-shaping = das Gewicht der Formung β
error-primitive-duration = die Dauer τ des Primitivs muss in [0,1, 10] s liegen, erhalten: { $value } s
error-primitive-basis-count = die Zahl der Basisfunktionen je Achse muss in [2, 50] liegen, erhalten: { $value }
error-primitive-start = der Start muss endlich sein und innerhalb von 1000 m liegen, erhalten: ({ $x }, { $y }) m
error-primitive-theta-length = θ braucht { $expected } Zahlen (2 × { $basis } Gewichte{ $goal }), erhalten: { $got }
error-primitive-goal-part = { " " }+ 2 Zielkoordinaten
error-primitive-theta-value = θ[{ $index }] = { $value } ist keine endliche Zahl innerhalb von ±1e6
error-primitive-length-mismatch = eine Vorführung braucht so viele Positionen wie Zeiten, erhalten: { $positions } Positionen und { $times } Zeiten
error-primitive-too-few = eine Vorführung braucht mindestens 2 Abtastwerte, erhalten: { $got }
error-primitive-too-many = eine Vorführung hat höchstens { $max } Abtastwerte, erhalten: { $got }
error-primitive-not-finite = Abtastwert { $index } der Vorführung: die Zeit und beide Koordinaten müssen endlich sein
error-primitive-times = Abtastwert { $index } der Vorführung: die Zeiten müssen zunehmen (t = { $time } s nach { $previous } s)
error-primitive-demonstration-length = die Vorführung dauert { $value } s; sie muss zwischen 0,1 und 10 s dauern
error-primitive-singular = die Anpassung der Vorführung nach kleinsten Quadraten ist singulär
error-search-config = die Sucheinstellung { $label } ({ $name }) = { $value } liegt außerhalb des Bereichs
error-search-name-step-size = die Schrittweite α
error-search-name-batch = die Durchläufe m je Aktualisierung bei REINFORCE
error-search-name-best-rollouts = die besten Durchläufe σ bei PoWER
error-search-perturbations = finite Differenzen brauchen mindestens so viele Störungen wie Parameter ({ $n }) und höchstens 1000, erhalten: { $value }
error-search-exploration = die Explorationsskalen müssen endlich sein und in (0, 1000] m liegen, erhalten: Gewichte { $weights } m, Ziel { $goal } m
error-search-theta = θ₀ hat { $got } Zahlen, die Aufgabe braucht { $expected }
error-task-params = falscher Parameter von Ball im Becher: { $error }
error-task-primitive = falsches Bewegungsprimitiv: { $error }
error-setup-json = die Parameterdatei ist kein gültiges JSON für Ball im Becher: { $error }
error-setup-both = geben Sie entweder "primitive" oder "demonstration" an, nicht beides
error-setup-version = die Datei hat Version { $version } des Parameterformats; dieses RL Lab liest Version { $supported }
error-run-primitive = sie gibt ein Bewegungsprimitiv an ("primitive"), die Ansicht beginnt aber mit einer Vorführung; die Kommandozeile führt sie aus
error-run-theta = sie gibt ein θ als Start an ("theta"), die Ansicht beginnt aber mit der Anpassung der Vorführung; die Kommandozeile führt sie aus
error-run-learn-goal = sie lernt auch das Ziel ("learn_goal": true), was die Ansicht nicht tut; die Kommandozeile führt sie aus
error-run-budget = ihr Budget von { $budget } Durchläufen liegt nicht in [1, { $max }]
