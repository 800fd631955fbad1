# Die Ansicht Wagen mit Stab.
cp-label = Wagen mit Stab
cp-caption-play = Sie schieben (← →)
cp-caption-watch = Sie sehen { $slot }: { $name }
cp-banner-fell = Der Stab ist gefallen (θ = { $theta }°) nach { $steps } Schritten
cp-banner-left-track = Der Wagen hat die Schiene verlassen (x = { $x } m) nach { $steps } Schritten
cp-banner-limit = Alle { $steps } Schritte balanciert!
cp-banner-start = Zum Start ← oder → drücken (oder Nach links / Nach rechts schieben)
cp-banner-paused = Pause
cp-step-word = Schritt
cp-anim-label = Animation des Wagens mit Stab ({ $caption }): Schritt { $step }, t = { $t } s, x = { $x } m, θ = { $theta }°{ $push }{ $banner }
cp-anim-pushing-left = , schiebt nach links
cp-anim-pushing-right = , schiebt nach rechts
cp-play-none = Ihre Episoden werden aufgezeichnet (Zustand, Aktion), für den Imitationslerner.
cp-play-recorded = { $episodes ->
        [one] { $episodes } Episode
       *[other] { $episodes } Episoden
    } aufgezeichnet ({ $pairs } Zustand-Aktion-Paare) für den Imitationslerner.
cp-push-left = ← Nach links schieben
cp-push-right = Nach rechts schieben →
cp-pause = Pause
cp-resume = Weiter
cp-new-episode = Neue Episode
cp-speed = Geschwindigkeit
cp-speed-real = Echtzeit (1×)
cp-speed-slow = Zeitlupe { $speed }×
cp-speed-fast = Zeitraffer { $speed }×
cp-best = Bisher am besten: { $steps } Schritte
cp-forget-play = Mein Spiel vergessen
cp-trace-label = x und θ in der aktuellen Episode, { $steps } Schritte
cp-trace-x = Wagenposition x (m)
cp-trace-theta = Stabwinkel θ (°)
cp-trace-time = t (s)

## Lerner
cp-learners = Lerner
cp-learner-a = Lerner A
cp-learner-b = Lerner B (nebeneinander)
cp-learner-none = keiner
cp-learner-boxes = BOXES + Q-Lernen
cp-learner-reinforce = REINFORCE
cp-learner-finite-difference = Strategiesuche mit finiten Differenzen
cp-learner-imitation-play = Imitation: mein Spiel klonen
cp-learner-imitation-demo = Imitation: den eingebauten Regler klonen
cp-seed = Startwert
cp-limit = Episodenlimit
cp-train = Trainieren
cp-stop = Stopp
cp-train-hint = Das Training endet, wenn die gierige Strategie { $steps } Schritte in { $episodes } von { $episodes } Testepisoden mit zufälligem Start erreicht (geprüft alle { $chunk } Episoden), oder beim Episodenlimit. Beide Lerner verwenden denselben Startwert.
cp-curves-part = { $slot } { $learner } über { $episodes } Episoden
cp-curves-none = Lernkurven: noch kein Training
cp-curves-label = Lernkurven (Episodenlänge je Episode): { $parts }
cp-curves-title = Episodenlänge je Trainingsepisode
cp-curves-x = Trainingsepisode
cp-curves-y = Schritte
cp-not-trained = Noch nicht trainiert: Trainieren drücken.
cp-status-training = Training … { $s } s
cp-status-stopped = Angehalten (Trainieren setzt fort)
cp-status-solved = { $steps } Schritte in { $evaluations }/{ $evaluations } Testepisoden nach { $episodes } Episoden in { $s } s erreicht
cp-status-clone-solved = Der Klon erreicht { $steps } Schritte in allen { $evaluations } Testepisoden
cp-status-clone-fails = Der Klon balanciert nicht immer
cp-status-out = Nicht gelöst in { $episodes } Episoden
cp-evaluation = gierige Strategie: { $successes }/{ $episodes } Testepisoden erreichen { $steps } (im Mittel { $mean } Schritte)
cp-progress = Trainingsfortschritt { $slot }
cp-stats-play = Ihre { $episodes } Episoden ({ $pairs } Paare)
cp-stats-episodes = Episoden { $episodes }
cp-stats-best = {" "}· beste { $best } · Mittel der letzten 100: { $mean }
cp-stale = Mit früheren Physikparametern trainiert; Ansehen läuft mit den aktuellen.
cp-watch = { $slot } ansehen
cp-boxes = BOXES
cp-boxes-heading = Die 162 BOXES ({ $slot }): der bevorzugte Schub jeder Box
cp-boxes-label = BOXES von Lerner { $slot }: 3 × 3 × 6 × 3 = 162 Boxen; der Wagen ist in Box { $box }, die bevorzugt { $preferred }
cp-boxes-right = nach rechts schieben
cp-boxes-left = nach links schieben
cp-boxes-none = noch keine Vorliebe
cp-boxes-hint = Zeilen: θ̇ (3 Gruppen) × θ (6 Klassen); Spalten: ẋ (3 Gruppen) × x (3 Klassen). ← blau, → orange (kräftigere Farbe: größerer Q-Unterschied), grau: noch nicht versucht; die gelbe Box enthält den Wagen gerade.
cp-imitation-label = Wo der Klon scheitert
cp-imitation-heading = Imitation: wo der Klon Ihres Spiels scheitert
cp-imitation-left-track = der Wagen hat die Schiene bei x = { $x } m verlassen
cp-imitation-fell-right = der Stab ist nach rechts gefallen (θ = { $theta }°)
cp-imitation-fell-left = der Stab ist nach links gefallen (θ = { $theta }°)
cp-imitation-fails = Der Klon hat { $successes }/{ $episodes } Testepisoden balanciert. In Episode { $episode } { $how } nach { $steps } Schritten, in einem Zustand { $novelty } Standardabweichungen von allem entfernt, was Sie aufgezeichnet haben: er scheitert, wo Ihr Spiel nie war.
cp-imitation-balanced = Der Klon hat alle { $episodes } Testepisoden balanciert: Ihr Spiel hat die Zustände abgedeckt, denen er begegnet.
cp-imitation-weights = Klon: nach rechts schieben genau dann, wenn { $formula }
cp-watch-fail = Scheitern ansehen
cp-imitation-canvas = Ihre aufgezeichneten Zustände (θ, θ̇) und die gescheiterte Episode des Klons
cp-imitation-title = Ihr Spiel (grau) und die gescheiterte Episode des Klons (rot)
cp-imitation-nothing = Imitation: noch nichts aufgezeichnet. Zuerst ein paar Episoden mit ← und → spielen.
cp-imitation-error = Imitation: { $error }

## Physik
cp-params = Physikparameter
cp-physics = Physik
cp-field-gravity = Schwerebeschleunigung g (m/s²)
cp-field-cart-mass = Wagenmasse M (kg)
cp-field-pole-mass = Stabmasse m (kg)
cp-field-half-length = Halbe Stablänge ℓ (m)
cp-field-force = Schubkraft |F| (N)
cp-field-tau = Zeitschritt τ (s)
cp-field-theta-threshold = Winkelgrenze θ_max (°)
cp-field-x-threshold = Schienengrenze x_max (m)
cp-field-max-steps = Schrittlimit
cp-field-start-range = Startbereich ± (jede Variable)
cp-integrator = Integrator
cp-integrator-euler = Euler (Gymnasium)
cp-integrator-semi-implicit = semi-impliziter Euler
cp-reward = Belohnung
cp-reward-step = +1 pro Schritt (Gymnasium)
cp-reward-failure = −1 beim Scheitern (BOXES): eine verzögerte Belohnung, nichts, bis der Stab fällt
cp-reset-defaults = Auf Standard zurücksetzen
cp-rejected = { $label } = { $value } abgelehnt: { $error }. Der bisherige Wert { $kept } bleibt.
cp-max-steps-page = { $label }: auf dieser Seite höchstens { $max } Schritte (längere Episoden würden sie einfrieren); { $kept } bleibt.
cp-limit-range = Das Episodenlimit muss in [1, 1000000] liegen, erhalten: { $value }.

## Tastenkürzel (die Hilfe, geöffnet mit ?)
keys-cp-left = Den Wagen nach links schieben (du bist dran)
keys-cp-right = Den Wagen nach rechts schieben (du bist dran)
keys-cp-pause = Die Animation anhalten oder fortsetzen
keys-cp-new = Eine neue Episode von einem zufälligen Start
keys-cp-train = Die gewählten Lerner trainieren, oder Stopp
cp-shortcuts = Tastenkürzel (?)

# Errors (moved from errors.ftl: only this view makes them).
## Der Wagen mit Stab
error-cartpole-range = { $name } muss in { $range } liegen, erhalten: { $value }
error-cartpole-max-steps = max_steps muss in [1, { $max }] liegen, erhalten: { $value }
error-cartpole-start-range = der Startbereich { $start } muss ≥ 0 sein und unter beiden Grenzen liegen (θ_max { $theta } rad, x_max { $x } m)
error-cartpole-params = falscher Wagen-Parameter: { $error }
error-cartpole-config = die Lerner-Einstellung { $name } = { $value } liegt außerhalb des Bereichs
error-imitation-empty = keine Demonstrationen zum Lernen
error-imitation-not-finite = Demonstration { $index } enthält einen Zustand, der nicht endlich ist
error-imitation-config = die Einstellung des Verhaltensklonens { $name } = { $value } liegt außerhalb des Bereichs
