# RL Lab — die Ansicht Deep RL: DQN mit Erfahrungswiederholung und REINFORCE mit einem Netz.
deep-view-label = Tiefes bestärkendes Lernen

## Aufgaben und Lernverfahren
deep-task = Aufgabe
deep-task-cartpole = Wagen mit Stab (4 Größen)
deep-task-gridworld = Gitterwelt (Layout aus Planen)
deep-task-catch = Catch (10 × 5 Pixel)
deep-method = Lernverfahren
deep-method-dqn = DQN (Erfahrungswiederholung)
deep-method-reinforce = REINFORCE (Netz als Strategie)
deep-method-not-offered = REINFORCE gibt es für den Wagen mit Stab und Catch; die Gitterwelt lernt mit DQN.
deep-features = Eingabemerkmale φ(s)
deep-features-one-hot = One-hot (ein Eingang je Zelle)
deep-features-coordinates = Koordinaten (Zeile, Spalte)
deep-random-start = Episoden beginnen in zufälligen freien Zellen

## Einstellungen
deep-settings = Einstellungen
deep-seed = Startwert (Seed)
deep-limit = Höchstzahl der Episoden
deep-limit-zero = Die Höchstzahl der Episoden muss mindestens 1 sein.
deep-stop-when-balanced = Anhalten, sobald er balanciert (mittlere Länge ≥ 475, alle 10 Episoden geprüft)
deep-stop-when-solved = Anhalten, sobald gelöst (Fangquote ≥ 90 %, alle 10 Episoden geprüft)
deep-hyper = Hyperparameter: { $method }
deep-architecture = { $layers ->
    [0] Keine verborgene Schicht: ein lineares Netz.
    [one] Eine verborgene Schicht mit { $units } Einheiten.
   *[other] { $layers } verborgene Schichten mit je { $units } Einheiten.
}
deep-field-hidden-layers = Verborgene Schichten
deep-field-hidden-units = Einheiten je verborgener Schicht
deep-field-learning-rate = Lernrate α (Adam)
deep-field-discount = Diskontfaktor γ
deep-field-batch-size = Minibatch-Größe B
deep-field-replay-capacity = Speichergröße N
deep-field-learning-starts = Lernen beginnt bei |D| =
deep-field-target-sync = Zielnetz alle C Gradientenschritte abgleichen
deep-field-epsilon-end = ε am Ende
deep-field-epsilon-steps = ε sinkt über so viele Schritte
deep-field-episodes-per-update = Episoden je Aktualisierung
deep-field-baseline-rate = Lernrate der Baseline
deep-double = Double-DQN-Ziel
deep-huber = Huber-Verlust (sonst quadratischer Fehler)
deep-baseline = Gelernte Baseline V(s)
deep-standardise = Vorteile standardisieren
deep-epsilon-note = ε sinkt linear von { $start } auf { $end } in den ersten { $steps } Schritten und bleibt dann bei { $end }.
deep-settings-stale = Die Einstellungen haben sich geändert: Trainieren beginnt einen neuen Lauf.
deep-reset-settings = Standardwerte
deep-setting-out-of-range = { $name }: { $value } liegt außerhalb des Bereichs; erlaubt ist { $range }. Der bisherige Wert bleibt.
deep-setting-refused = Diese Einstellungen werden abgelehnt: { $reason }
deep-replay-too-big = Ein Speicher für { $capacity } Zustände mit je { $inputs } Eingängen ist zu groß für die Seite: mit diesen Eingängen höchstens { $max } (oder Koordinaten verwenden).

## Training
deep-run = Training des Netzes
deep-train = Trainieren
deep-stop = Anhalten
deep-reset = Zurücksetzen
deep-speed = Geschwindigkeit
deep-speed-max = so schnell wie möglich
deep-speed-steps = { $steps } Schritte pro Sekunde
deep-progress = Trainingsfortschritt (Episoden)
deep-status-idle = Noch nicht trainiert: Trainieren drücken.
deep-status-training = Training … { $episodes ->
    [one] { $episodes } Episode
   *[other] { $episodes } Episoden
}, { $steps } Schritte, { $seconds } s
deep-status-checking = Prüfe die gierige Strategie nach { $episodes } Episoden: { $done } von { $total } Bewertungsepisoden gespielt
deep-status-stopped = Angehalten nach { $episodes } Episoden ({ $steps } Schritte): Trainieren setzt fort.
deep-status-balanced = Balanciert: Die mittlere Länge der gierigen Strategie über { $evaluated } Bewertungsepisoden ist { $mean } (Ziel { $goal }) nach { $episodes } Episoden ({ $steps } Schritte) in { $seconds } s.
deep-status-solved = Gelöst: Die gierige Strategie fing { $rate } % von { $evaluated } Bällen (Ziel { $goal } %) nach { $episodes } Episoden ({ $steps } Schritte) in { $seconds } s.
deep-status-done = Fertig: { $episodes } Episoden ({ $steps } Schritte).
deep-status-limit = Nicht gelöst in { $episodes } Episoden.
deep-status-limit-best-cartpole = In { $episodes } Episoden nicht balanciert. Behalten wird das beste geprüfte Netz, aus Episode { $episode }: mittlere Länge { $mean } über { $evaluated } Bewertungsepisoden (Ziel { $goal }); die späteren waren schlechter.
deep-status-limit-best-catch = In { $episodes } Episoden nicht gelöst. Behalten wird das beste geprüfte Netz, aus Episode { $episode }: Fangquote { $rate } % über { $evaluated } Spiele (Ziel { $goal } %); die späteren waren schlechter.
deep-check-cartpole = Letzte Prüfung nach { $episode } Episoden: mittlere Länge { $mean } in { $evaluated } Bewertungsepisoden (Ziel 475).
deep-check-catch = Letzte Prüfung nach { $episode } Episoden: Fangquote { $rate } % in { $evaluated } Spielen (Ziel 90 %).
deep-imported-network = Netz geladen aus { $file }.

## Der gierige Agent
deep-watch-heading = Der gierige Agent
deep-grid-heading = Das Q des Netzes und der gierige Agent
deep-watch = Gierigen Agenten ansehen
deep-stop-watching = Nicht mehr ansehen
deep-watch-note = Ansehen spielt die gierige Strategie des Netzes, wie es gerade ist; sie wird besser, während das Training läuft.
deep-watch-hint = „Gierigen Agenten ansehen“ drücken
deep-watch-hint-idle = Erst trainieren, dann den gierigen Agenten ansehen.
deep-watch-status = Episode { $episode }: { $steps } Schritte, Belohnung { $reward }
deep-action-left = nach links schieben
deep-action-right = nach rechts schieben
deep-cart-caption = Gieriger Agent, Episode { $episode }
deep-cart-caption-idle = Gieriger Agent
deep-cart-banner-fell = Der Stab fiel nach { $steps } Schritten
deep-cart-banner-balanced = Alle { $steps } Schritte balanciert!
deep-cart-label = Wagen mit Stab des gierigen Agenten: Schritt { $steps }, θ = { $theta }°, x = { $x } m
deep-catch-left = links
deep-catch-stay = bleiben
deep-catch-right = rechts
deep-catch-label = Catch-Bildschirm: der Ball in Zeile { $row }, Spalte { $col }, der Schläger in Spalte { $paddle }; das Netz wählt { $action } ({ $values })
deep-catch-q-title = Q(s, a) dieses Bildschirms
deep-catch-pi-title = π(a|s) dieses Bildschirms
deep-grid-up = hoch
deep-grid-right = rechts
deep-grid-down = runter
deep-grid-left = links
deep-grid-label = Das Q des Netzes auf { $layout }, mit dem gierigen Agenten

## Das gelernte Q
deep-q-heading = Das gelernte Q bei x = ẋ = 0
deep-pi-heading = Die gelernte Strategie bei x = ẋ = 0
deep-phase-greedy-title = Gierige Aktion (← blau, → orange)
deep-phase-max-title = max Q(s, a)
deep-phase-pi-title = π(nach rechts | s)
deep-axis-theta = Winkel des Stabs θ (°)
deep-axis-theta-dot = dθ/dt (rad/s)
deep-phase-label-idle = Das gelernte Q über Winkel und Winkelgeschwindigkeit des Stabs: noch nicht trainiert
deep-phase-label = Gierige Aktion und max Q über θ und θ̇ bei x = ẋ = 0: nach rechts in { $right } % der Zellen; max Q von { $lo } bis { $hi }
deep-phase-label-pi = π(nach rechts) über θ und θ̇ bei x = ẋ = 0: über die Hälfte in { $right } % der Zellen
deep-truth-heading = Die tabellarische Antwort: Wertiteration
deep-truth-label = Das Q der Wertiteration auf { $layout }
deep-truth-note = Q* der Wertiteration auf dem wahren Modell, dieselben Dreiecke wie in den Ansichten Planen und Lernen.
deep-imported-heading = Die Q-Tabelle aus { $file }
deep-imported-label = Die Q-Tabelle aus { $file }
deep-disagree = { $cells ->
    [0] Die gierigen Aktionen stimmen in jeder Zelle überein.
    [one] Die gierigen Aktionen unterscheiden sich in { $cells } Zelle.
   *[other] Die gierigen Aktionen unterscheiden sich in { $cells } Zellen.
}
deep-clear-q = Wieder mit der Wertiteration vergleichen
deep-catch-policy-heading = Der gierige Zug für jeden Bildschirm
deep-catch-policy-caption = Der Ball in Zeile { $row }: der gierige Zug für jede Spalte des Schlägers (Zeilen) und des Balls (Spalten)
deep-catch-paddle-ball = Schläger \ Ball
deep-catch-policy-note = ← links, • bleiben, → rechts: argmax über a von Q(s, a); in den umrandeten Zellen ist der Ball über dem Schläger.
deep-catch-policy-note-pi = ← links, • bleiben, → rechts: der wahrscheinlichste Zug von π(a|s); in den umrandeten Zellen ist der Ball über dem Schläger.

## Lernkurven
deep-charts-heading = Lernkurven
deep-chart-episode = Episode
deep-chart-return = Ertrag je Episode (gleitendes Mittel über { $window })
deep-chart-loss = Mittlerer Verlust je Episode
deep-chart-value = Mittleres max Q(s, a) je Episode
deep-chart-value-baseline = Mittleres V(s) der Baseline je Episode
deep-chart-epsilon = ε je Episode
deep-chart-aria = { $title }: { $episodes } Episoden, letzter Wert { $last }; { $syncs } Abgleiche des Zielnetzes markiert
deep-syncs-note = Die violetten Marken am unteren Rand jedes Diagramms („Zielnetz-Abgleich“ in der Legende) sind die Episoden, in denen das Zielnetz abgeglichen wurde (θ⁻ ← θ).
deep-chart-sync-legend = Zielnetz-Abgleich
deep-empty-replay = Trainieren füllt den Wiederholungsspeicher: seine gespeicherten Zustände erscheinen hier.
deep-empty-td = Trainieren: Hier erscheinen die TD-Fehler des letzten Minibatchs.
deep-empty-q = Trainieren, um hier das gelernte Q zu sehen.
deep-empty-pi = Trainieren, um hier die gelernte Strategie zu sehen.

## Der Wiederholungsspeicher
deep-replay-heading = Der Wiederholungsspeicher D
deep-replay-count = D enthält { $len } von N = { $capacity } Übergängen. Der letzte Minibatch wiederholte { $batch } davon: Verlust { $loss }, ‖∇‖ = { $norm }, nach { $gradient_steps } Gradientenschritten.
deep-replay-count-early = D enthält { $len } von N = { $capacity } Übergängen; das Lernen beginnt bei { $starts }.
deep-replay-scatter-title = Gespeicherte Zustände (θ, θ̇)
deep-scatter-left = nach links geschoben
deep-scatter-right = nach rechts geschoben
deep-scatter-batch = letzter Minibatch
deep-replay-scatter-label = Gespeicherte Zustände (θ, θ̇) von { $shown } der { $len } Übergänge, nach links geschoben als blaue Kreise, nach rechts als orange Dreiecke; die { $batch } Zustände des letzten Minibatchs schwarz umkreist
deep-replay-heat-title-grid = Gespeicherte Zustände je Zelle (umrandet: im letzten Minibatch)
deep-replay-heat-title-catch = Leuchtende Pixel der gespeicherten Bildschirme (umrandet: im letzten Minibatch)
deep-replay-heat-label = Wo die { $len } gespeicherten Zustände liegen, dunkler für mehr; die meisten in Zeile { $row }, Spalte { $col }; die Zellen des letzten Minibatchs orange umrandet
deep-replay-empty = Der Speicher ist leer: Trainieren drücken.
deep-td-title = TD-Fehler δ = y − Q des letzten Minibatchs
deep-td-axis = δ
deep-td-label = Histogramm der { $count } TD-Fehler δ = y − Q des letzten Minibatchs, von { $lo } bis { $hi }
deep-td-empty = Noch kein Minibatch wiederholt.
deep-replay-none = REINFORCE hat keinen Wiederholungsspeicher: Es lernt aus jeder ganzen Episode, die es gerade gespielt hat, und vergisst sie dann.
deep-replay-note = Jeder Schritt wird in D gespeichert (ist er voll, wird der älteste überschrieben); jeder Gradientenschritt lernt aus einem zufälligen Minibatch davon, mit dem Ziel y = r, wenn s′ terminal ist, sonst y = r + γ max Q(s′, a′; θ⁻), sodass aufeinanderfolgende, korrelierte Schritte nicht nacheinander gelernt werden.
deep-replay-note-double = Jeder Schritt wird in D gespeichert (ist er voll, wird der älteste überschrieben); jeder Gradientenschritt lernt aus einem zufälligen Minibatch davon, mit dem Double-DQN-Ziel y = r, wenn s′ terminal ist, sonst y = r + γ Q(s′, argmax Q(s′, a′; θ); θ⁻) (das Online-Netz wählt a′, das Zielnetz bewertet es), sodass aufeinanderfolgende, korrelierte Schritte nicht nacheinander gelernt werden.

## Das Netz
deep-network-heading = Das neuronale Netz
deep-network-empty = Das Netz: noch nicht trainiert
deep-network-label = Die Schichten { $sizes }, jede Linie ein Gewicht, schattiert nach |W|: die dunkelsten Linien sind die größten Gewichte
deep-net-inputs = { $count } Eingänge
deep-net-hidden = { $count } { $activation }
deep-net-q-outputs = { $count } Q-Werte
deep-net-pi-outputs = { $count } Aktions-Logits
deep-network-layer = Schicht { $layer }: { $inputs } → { $outputs } ({ $activation }), mittleres |W| = { $mean }, größtes |W| = { $max }
deep-network-shown = (die { $shown } größten von { $total } Gewichten gezeichnet)
deep-download-network = Netz herunterladen (JSON)
deep-load-network = Netzdatei laden
deep-download-q = Q-Tabelle herunterladen (JSON)
deep-load-q = Q-Tabelle zum Vergleich laden
deep-files-note = Die Dateien sind in den dokumentierten JSON-Formaten von RL Lab (rl-lab-network, rl-lab-q-table), wie die Kommandozeile sie liest und schreibt.

## Dateien
deep-import-network-done = Netz { $file } geladen ({ $sizes }): Trainieren setzt damit fort.
deep-import-network-shape = { $file }: Das Netz hat { $got_inputs } Eingänge und { $got_outputs } Ausgänge, diese Aufgabe braucht aber { $inputs } Eingänge und { $outputs } Ausgänge.
deep-import-failed = { $file } kann nicht verwendet werden: { $reason }
deep-import-not-json = { $file } ist kein gültiges JSON: { $detail }
deep-import-not-network = { $file } ist keine Netzdatei von RL Lab (ihr Format ist „{ $found }“, erwartet „rl-lab-network“).
deep-import-version = { $file } hat die Formatversion { $version }; dieses RL Lab liest Version 1.
deep-import-layer = { $file }, Schicht { $layer }: { $detail }
deep-import-q-done = Q-Tabelle { $file } geladen: neben dem Q des Netzes gezeigt.
deep-file-unreadable = { $file } konnte nicht gelesen werden: { $reason }
deep-new-layout = Das Layout in der Ansicht Planen hat sich geändert (jetzt { $layout }); dieser Lauf behält sein ursprüngliches.
deep-use-new-layout = Auf dem neuen Layout neu beginnen
deep-phase-note = Jede Zelle fragt das Netz nach dem Zustand (x = 0, ẋ = 0, θ, θ̇): links die Aktion mit dem größeren Q, rechts dieses Q. Der Zustand des angesehenen Wagens ist umkreist.
deep-phase-note-pi = Jede Zelle fragt das Strategienetz nach dem Zustand (x = 0, ẋ = 0, θ, θ̇): links der wahrscheinlichste Schub, rechts die Wahrscheinlichkeit, nach rechts zu schieben. Der Zustand des angesehenen Wagens ist umkreist.
