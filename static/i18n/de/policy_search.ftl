# RL Lab — die Ansicht Strategiesuche: Ball im Becher, Bewegungsprimitive, PoWER und finite Differenzen, Vormachen.
ps-view = Strategiesuche: Ball im Becher

## The learners
ps-method-power = PoWER
ps-method-fd = finite Differenzen
ps-method-reinforce = REINFORCE

## Settings
ps-field-budget = Budget an Durchläufen
ps-field-sigma = Exploration σ eines Gewichts (m)
ps-field-power-best = PoWER: beste Durchläufe σ
ps-field-fd-step = Finite Differenzen: Schrittweite α
ps-field-fd-p = Finite Differenzen: Störungen p je Aktualisierung
ps-field-rf-step = REINFORCE: Schrittweite α
ps-field-rf-batch = REINFORCE: Durchläufe m je Aktualisierung
ps-field-basis = Basisfunktionen K je Achse
ps-field-alpha = Breite der Belohnung α (m⁻²)
ps-field-shaping = Gewicht der Formung β (0 = die Belohnung der Vorlesung)
ps-field-gravity = Schwerebeschleunigung g (m/s²)
ps-field-string = Schnurlänge L (m)
ps-field-ball-radius = Ballradius r_b (m)
ps-field-ball-mass = Ballmasse m (kg)
ps-field-cup = Becheröffnung r_in (m, halbe Breite)
ps-field-cup-depth = Bechertiefe H (m)
ps-field-cup-wall = Wandstärke des Bechers w (m)
ps-field-restitution = Stoßzahl e eines Abpralls (0–1)
ps-field-friction = Kontaktreibung μ (0–1)
ps-field-accel = Beschleunigungsgrenze der Hand a_max (m/s²)
ps-field-time-step = Zeitschritt τ_s (s)
ps-field-duration = Länge eines Durchlaufs T (s)
ps-range-open = ({ $min }{ $unit }, { $max }{ $unit }]
ps-range-closed = [{ $min }{ $unit }, { $max }{ $unit }]
ps-refused = { $label } = { $value }{ $unit } wird abgelehnt: der Wert muss in { $range } liegen. Er bleibt { $kept }{ $unit }.
ps-refused-string-short = { $label } = { $value }{ $unit } wird abgelehnt: die Schnur muss länger sein als die Bechertiefe plus der Balldurchmesser ({ $needed }{ $unit }), damit der Ball frei unter dem Becher hängt. Sie bleibt { $kept }{ $unit }.
ps-refused-ball-big = { $label } = { $value }{ $unit } wird abgelehnt: die Öffnung muss breiter sein als der Ball (Radius { $ball }{ $unit }). Sie bleibt { $kept }{ $unit }.
ps-refused-perturbations = { $label } = { $value }{ $unit } wird abgelehnt: finite Differenzen brauchen mindestens so viele Störungen wie Parameter (n = { $n }) und höchstens 1000. Der Wert bleibt { $kept }{ $unit }.
ps-refused-reason = { $label } = { $value }{ $unit } wird abgelehnt: { $reason }. Der Wert bleibt { $kept }{ $unit }.
ps-p-follows-n = Mit dem neuen K ist p wieder die Zahl der Parameter (p = n = { $n }).
ps-need-a-learner = Mindestens ein Lernverfahren muss teilnehmen.
ps-search-failed = Mit diesen Einstellungen lassen sich die Lernverfahren nicht aufsetzen: { $reason }.
ps-budget-used = Jedes Lernverfahren hat sein Budget von { $budget ->
        [one] { $budget } Durchlauf
       *[other] { $budget } Durchläufen
    } verbraucht: erhöhen Sie das Budget, um weiterzumachen, oder drücken Sie Zurücksetzen.

## Teach-in
ps-teach-click = Um einen Schwung vorzumachen, halten Sie die Maustaste (oder einen Finger) auf der Bühne und ziehen Sie: der Becher folgt. Zum Beenden loslassen.
ps-teach-cancelled = Das Ziehen wurde unterbrochen; die Startstrategie bleibt, wie sie war.
ps-teach-too-short = Die Vorführung dauerte { $tau } s; sie muss mindestens 0,1 s dauern. Die Startstrategie bleibt, wie sie war.
ps-teach-too-long = Die Vorführung dauerte { $tau } s; sie darf höchstens 10 s dauern. Die Startstrategie bleibt, wie sie war.
ps-teach-failed = Die Vorführung ließ sich nicht anpassen: { $reason }. Die Startstrategie bleibt, wie sie war.
ps-defaults-failed = Die Standardeinstellungen passen nicht zur aktuellen Vorführung: { $reason }. Die Einstellungen bleiben, wie sie waren.
ps-taught = Ihre Vorführung ({ $tau } s, { $samples } Abtastwerte) ist mit K = { $k } Basisfunktionen je Achse angepasst und nun die Startstrategie θ₀. Drücken Sie Trainieren.
ps-start-builtin = Startstrategie θ₀: die eingebaute Vorführung ({ $tau } s), angepasst mit K = { $k } Basisfunktionen je Achse; ein Durchlauf dauert { $duration } s; J(θ₀) = { $j }.
ps-start-taught = Startstrategie θ₀: Ihre Vorführung ({ $tau } s, { $samples } Abtastwerte), angepasst mit K = { $k } Basisfunktionen je Achse; ein Durchlauf dauert { $duration } s; J(θ₀) = { $j }.

## The stage
ps-point = ({ $x }; { $y }) m
ps-string-taut = Schnur gespannt
ps-string-slack = Schnur locker
ps-ball-inside = der Ball ist im Becher
ps-ball-missed = der Ball hat den Becher verfehlt
ps-ball-flying = der Ball ist noch nicht durch die Randebene gefallen
ps-outcome-caught = Gefangen bei t_c = { $tc } s.
ps-outcome-missed = Verfehlt: bei t_c = { $tc } s kreuzte der Ball die Randebene { $cm } cm neben ihrer Mitte.
ps-outcome-none = Der Ball fällt nie durch die Randebene.
ps-stage = Animation Ball im Becher, { $what }: t = { $t } s von { $duration } s; Becher bei { $cup }, Ball bei { $ball }; { $string }; { $state }. { $outcome }
ps-stage-drag = Vormachen: t = { $t } s; Becher bei { $cup }, Ball bei { $ball }; { $string }.
ps-shown-builtin = die Startstrategie (die eingebaute Vorführung, J = { $j })
ps-shown-taught = die Startstrategie (Ihre Vorführung, J = { $j })
ps-shown-none = die Startstrategie ({ $method } hat noch keine Durchläufe, J = { $j })
ps-shown-best = der beste Durchlauf von { $method } (Durchlauf { $k }, J = { $j })
ps-shown-latest = der letzte Durchlauf von { $method } (Durchlauf { $k }, J = { $j })
ps-shown-rollout = Durchlauf { $k } von { $method } (J = { $j })

## Status
ps-status-idle = Drücken Sie Trainieren: die Lernverfahren verbessern die Startstrategie nebeneinander, vom selben θ₀ und Startwert { $seed } aus.
ps-status-training = Training … { $n } von { $budget } Durchläufen je Verfahren (Startwert { $seed }).
ps-status-stopped = Angehalten nach { $n } von { $budget } Durchläufen je Verfahren (Startwert { $seed }); Trainieren setzt fort.
ps-status-done = Fertig: { $n ->
        [one] { $n } Durchlauf
       *[other] { $n } Durchläufe
    } je Verfahren (Startwert { $seed }).
ps-run-catch = erster Fang in Durchlauf { $k }
ps-run-no-catch = noch kein Fang
ps-run-line = { $n } von { $budget } Durchläufen, { $updates ->
        [one] { $updates } Aktualisierung
       *[other] { $updates } Aktualisierungen
    }; bester Ertrag { $best }; { $catch }.
ps-curves-empty = Ertrag je Durchlauf: noch kein Training.
ps-curves = Ertrag je Durchlauf, { $count ->
        [one] ein Lernverfahren
       *[other] { $count } Lernverfahren
    }: { $a } { $b } { $c }
ps-update-none = { $method } hat noch nicht aktualisiert.
ps-update-power = Aktualisierung { $update } von { $method } gewichtete die { $count } bisher besten Durchläufe; davon gefangen: { $caught }; Erträge { $lo } bis { $hi }.
ps-update-fd = Aktualisierung { $update } von { $method } nutzte { $count } Durchläufe (θᵢ und seine Störungen); davon gefangen: { $caught }; Erträge { $lo } bis { $hi }.
ps-update-reinforce = Aktualisierung { $update } von { $method } nutzte einen Stapel von { $count } Durchläufen; davon gefangen: { $caught }; Erträge { $lo } bis { $hi }.

## The reward formula
ps-formula = r(t_c = { $t } s) = exp(−{ $alpha }·({ $xc } − { $xb })² − { $alpha }·({ $yc } − { $yb })²) = { $r }
ps-formula-negative = (−{ $v })
ps-formula-none = r = 0: der Ball ist nie durch die Randebene gefallen.
ps-formula-caught = Gefangen: der Ball fiel { $cm } cm neben der Randmitte, innerhalb der Öffnung (|x_b − x_c| < r_in = { $rin } cm).
ps-formula-missed = Verfehlt: der Ball fiel { $cm } cm neben der Randmitte, außerhalb der Öffnung (r_in = { $rin } cm).
ps-formula-never = Keine Kreuzung, keine Belohnung: r(t) der Vorlesung ist 0, außer wenn der Ball den Rand nach unten kreuzt (die Öffnung ist ± { $rin } cm).

## The stage and its controls
ps-teach-hint = Einen Schwung vormachen: ziehen Sie den Becher mit der Maus oder dem Finger über die Bühne — der Ball schwingt dabei an seiner Schnur — und lassen Sie los. Ihre Bewegung, angepasst mit K Basisfunktionen je Achse, wird die Startstrategie θ₀. Bei geringerer Geschwindigkeit machen Sie es in Zeitlupe vor.
ps-canvas-time = t = { $t } s
ps-canvas-teaching = Vormachen: Ihr Ziehen wird aufgezeichnet
ps-canvas-cm = { $cm } cm
ps-canvas-scale = 10 cm
ps-banner-teaching = Schwingen Sie den Ball hoch und über den Becher, dann loslassen
ps-banner-caught = Gefangen!
ps-banner-missed = Um { $cm } cm verfehlt
ps-banner-never = Keine Kreuzung: r = 0
ps-banner-hint = Ziehen Sie den Becher, um einen Schwung vorzumachen, oder drücken Sie Abspielen
ps-play = Abspielen
ps-pause = Pause
ps-restart = Von vorn
ps-seek-crossing = Zu t_c
ps-speed = Geschwindigkeit
ps-speed-real = Echtzeit (1×)
ps-speed-slow = Zeitlupe { $v }×
ps-speed-fast = schnell { $v }×
ps-show = Gezeigter Durchlauf
ps-show-start = die Startstrategie θ₀
ps-show-best = der beste Durchlauf
ps-show-latest = der letzte Durchlauf
ps-show-rollout = Durchlauf Nummer …
ps-show-learner = des Lernverfahrens
ps-show-index = Nummer des Durchlaufs (0 = θ₀)
ps-time = Zeit t (s)
ps-use-builtin = Eingebaute Vorführung verwenden
ps-formula-heading = Die Belohnung bei t_c
ps-formula-general = r(t_c) = exp(−α(x_c − x_b)² − α(y_c − y_b)²) im Moment t_c, in dem der Ball die Randebene nach unten kreuzt; sonst r = 0. (x_c, y_c) ist die Mitte des Randes, (x_b, y_b) der Ball.

## Settings
ps-settings = Einstellungen
ps-settings-learners = Einstellungen der Lernverfahren
ps-settings-task = Die Aufgabe
ps-settings-hint = Eine neue Einstellung gilt für die nächsten Läufe: Trainieren beginnt sie neu (das Budget verlängert die Läufe nur). Eine neue Vorführung setzt die Länge T eines Durchlaufs auf ihre eigene Länge plus 0,4 s.
ps-default-settings = Standardeinstellungen
ps-files = Der Lauf als Datei
ps-download-run = Lauf herunterladen (JSON)
ps-load-run = Lauf laden
ps-files-hint = Die Datei enthält alles, was die Läufe bestimmt: die Aufgabe mit τ_s und T, die Vorführung (Ihre oder die eingebaute), K, die Lernverfahren, ihre Einstellungen und den Startwert. rl-lab ball-in-cup train --learner power --params DATEI --format json wiederholt den Lauf von PoWER und gibt dieselben Erträge aus.
ps-file-failed = { $name }: { $reason }
ps-load-failed = { $name } wurde nicht geladen: { $reason }. Die Ansicht bleibt, wie sie war.
ps-loaded-builtin = Lauf { $name } geladen: die eingebaute Vorführung, Startwert { $seed }, ein Durchlauf dauert { $duration } s. Drücken Sie Trainieren, um ihn zu wiederholen.
ps-loaded-taught = Lauf { $name } geladen: seine Vorführung ({ $tau } s), Startwert { $seed }, ein Durchlauf dauert { $duration } s. Drücken Sie Trainieren, um ihn zu wiederholen.

## The learners
ps-learners = Lernverfahren
ps-learners-legend = Nebeneinander, gleiches θ₀ und gleicher Startwert
ps-seed = Startwert
ps-pace = Tempo
ps-pace-fastest = so schnell wie möglich
ps-pace-rate = { $n } Durchläufe/s je Verfahren
ps-train = Trainieren
ps-stop = Anhalten
ps-step-rollout = Ein Durchlauf
ps-step-update = Eine Aktualisierung
ps-reset = Zurücksetzen
ps-stale = Diese Läufe hatten andere Einstellungen, eine andere Startstrategie oder andere Lernverfahren; Trainieren beginnt neue.
ps-progress = Durchläufe von { $method }
ps-chart-title = Ertrag J je Durchlauf
ps-chart-x = Durchlauf
ps-chart-y = Ertrag J
ps-chart-best = (bisher bester)
ps-chart-catch = { $method }: erster Fang, Durchlauf { $k }
ps-chart-hint = Jede Markierung ist der Ertrag eines Durchlaufs (PoWER ●, finite Differenzen ▲, REINFORCE ×); die Linie ist der bisher beste; eine gestrichelte senkrechte Linie markiert den ersten Fang eines Verfahrens. Finite Differenzen brauchen für jeden Gradienten 1 + p Durchläufe: θᵢ und seine p Störungen; PoWER aktualisiert θ nach jedem Durchlauf aus den σ bisher besten.
ps-update-heading = Die Durchläufe einer Aktualisierung
ps-update-learner = Lernverfahren
ps-update-empty = Noch keine Aktualisierung: drücken Sie Eine Aktualisierung oder Trainieren.
ps-update-hint = Der Weg des Balls in jedem Durchlauf bis t_c, blass, der beste kräftig; ein grüner Ring, wo der Ball in den Becher fiel, ein rotes Kreuz, wo er verfehlte, und der Becher in diesem Moment.
ps-primitive-heading = Das Bewegungsprimitiv
ps-primitive-basis = Die { $k } Basisfunktionen φᵢ(t) je Achse (τ = { $tau } s)
ps-primitive-path = Der Weg der Hand: f = Σᵢ φᵢ wᵢ formt ihn
ps-primitive-t = t (s)
ps-primitive-label = Das Bewegungsprimitiv: die { $k } Basisfunktionen je Achse über der Zeit und der Weg der Hand x(t), y(t) für { $what }, für θ₀ und für die Vorführung.
ps-primitive-legend = Unten: x(t) der Hand blau und y(t) orange (m) für den gezeigten Durchlauf (durchgezogen) und für θ₀ (gestrichelt); die Abtastwerte der Vorführung als graue Punkte; t_c als grüne gepunktete Linie.
ps-primitive-hint = τ² ÿ = α_z(β_z(g − y) − τẏ) + f(x) je Achse; die Phase x = exp(−α_x t/τ) läuft von 1 bis 0,01; die Gewichte wᵢ sind die Strategieparameter θ, so formt das Lernen den Weg um, während Start und Ziel bleiben.

# Errors (moved from errors.ftl: only this view makes them).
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
error-primitive-too-many-steps = die Anpassung einer Vorführung von { $duration } s mit einem Schritt von { $step } s hat mehr als { $max } Schritte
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
