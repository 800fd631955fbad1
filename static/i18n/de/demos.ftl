# RL Lab — die Ansicht „Demonstrationen“: Demonstrationen aufzeichnen und erzeugen,
# Verhaltensklonen, inverses RL. Zellen sind (Zeile, Spalte), ab 0 gezählt, Zeile 0 oben,
# wie im Dateiformat der Demonstrationen.
demos-view-label = Lernen aus Demonstrationen
demos-loading = Das Layout wird geladen …
demos-signed = { $sign }{ $value }
demos-cell = Zeile { $row }, Spalte { $col }
demos-action-up = hoch
demos-action-right = rechts
demos-action-down = runter
demos-action-left = links

## Die Demonstrationen
demos-board-title = Demonstrationen
demos-board-label = { $name }: die demonstrierten Wege mit ihren Häufigkeiten
demos-goal-pit = Das Layout für inverses RL öffnen (zwei Räume, ein Ziel und eine Grube)
demos-summary = { $count ->
        [one] 1 Demonstration
       *[other] { $count } Demonstrationen
    }, { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritte
    }; { $seen } von { $open } offenen Zellen demonstriert.
demos-rec-ready-keys = Eine Pfeiltaste drücken, um einen Weg ab dem Start { $cell } (gestrichelter Rahmen) zu demonstrieren.
demos-rec-ready-click = Eine offene Zelle anklicken, um dort einen Weg zu beginnen, dann die benachbarten Zellen, durch die er führt.
demos-rec-recording = Demonstration { $n } wird aufgezeichnet: bisher { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritte
    }, bei { $cell }.
demos-hint-keys = Pfeiltasten: den Agenten bewegen — Enter beendet den Weg, wo er ist, Rücktaste nimmt einen Zug zurück, Escape verwirft den Weg. Ein Klick in ein Gitter versetzt den Start.
demos-hint-click = Benachbarte Zellen anklicken, um den Weg zu verlängern (ohne Rauschen); Enter beendet ihn, Rücktaste nimmt einen Zug zurück. Die Pfeiltasten zeichnen weiterhin auf.
demos-cell-wall = { $cell }: Wand
demos-cell-terminal = { $cell }: Endzustand, Belohnung { $reward }
demos-cell-paths = { $cell }: { $visits ->
        [one] einmal
       *[other] { $visits }-mal
    } von den Demonstrationen besucht, { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritte
    } hier
demos-pending-line = Die Planungsansicht zeigt jetzt { $name }.
demos-use-new-layout = Auf dem neuen Layout neu beginnen (löscht die Demonstrationen)

## Aufzeichnen
demos-record-title = Aufzeichnen
demos-input-label = Demonstrieren mit
demos-input-keys = den Pfeiltasten (ein Klick versetzt den Start)
demos-input-click = Klicks entlang eines Weges (ohne Rauschen)
demos-noise-toggle = Züge folgen dem Rauschen des Layouts (n = { $noise }, { $model })
demos-noise-perpendicular = senkrecht
demos-noise-stay = stehen bleiben
demos-noise-adjacent = benachbart
demos-start-row = Startzeile
demos-start-col = Startspalte
demos-end-path = Weg hier beenden
demos-undo-move = Zug zurücknehmen
demos-discard = Weg verwerfen
demos-remove-last = Letzte Demonstration entfernen
demos-clear = Alle löschen
demos-step-cap = Schrittgrenze (Züge je Demonstration)
demos-seed = Startwert (Rauschen der aufgezeichneten Züge und der Läufe)

## Erzeugen
demos-generate-title = Erzeugen
demos-expert-label = Experte
demos-expert-optimal = die optimale Strategie (Wertiteration)
demos-expert-lecturer = die Pfeile der Lehrperson (Planungsansicht)
demos-expert-random = die gleichverteilte Zufallsstrategie
demos-lecturer-hint = Um eigene Pfeile zu demonstrieren, in der Planungsansicht „Strategiebewertung: meine Pfeile“ wählen und dort Zellen anklicken, um ihre Pfeile zu drehen.
demos-epsilon = Verrauschter Experte: ε (eine zufällige Aktion mit Wahrscheinlichkeit ε)
demos-starts = Startzellen (Zeile,Spalte; Zeile,Spalte — ab 0, Zeile 0 oben)
demos-add-start = Startzelle hinzufügen
demos-all-starts = Jede offene Zelle
demos-episodes = Demonstrationen je Startzelle
demos-gen-seed = Startwert dieser Serie
demos-generate = Erzeugen

## Datei und Link
demos-file-title = Datei und Link
demos-save = Speichern (JSON)
demos-load = Eine Demonstrationsdatei laden
demos-copy-link = Link kopieren
demos-link-label = Link zum Teilen
demos-drop-hint = Oder eine Demonstrationsdatei auf die Seite ziehen. Der Link öffnet dieses Layout mit diesen Demonstrationen.

## Nebeneinander
demos-compare-title = Verhaltensklonen und inverses RL nebeneinander
demos-irl-group = Inverses RL
demos-walk-group = Die Strategien laufen lassen
demos-method-label = Verfahren des inversen RL
demos-method-maxent = Maximum-Entropy-IRL (Ziebart u. a. 2008)
demos-method-projection = Projektionsverfahren (Abbeel & Ng 2004)
demos-features-label = Merkmale φ(s)
demos-features-one-hot = One-Hot: ein Gewicht je Zelle
demos-features-hand-made = handgemacht: Endzustände, Abstände, Wände, Konstante
demos-irl-step = Schritt
demos-irl-run = Bis zur Konvergenz
demos-irl-stop = Anhalten
demos-irl-reset = Zurücksetzen
demos-walk = Klon und π̂ ab dem Start laufen lassen
demos-stop-walk = Anhalten
demos-speed = Tempo (Schritte pro Sekunde)
demos-walk-hint = Ein Klick auf eine Zelle eines beliebigen Gitters versetzt den Start.
demos-bc-title = Verhaltensklonen: π_BC(s) = argmax_a N(s, a)
demos-bc-label = { $name }: die Aktionen des Klons und die demonstrierten Schritte N(s); schraffierte Zellen: hier keine Demonstration
demos-bc-legend = Zahlen: demonstrierte Schritte N(s). Schraffierte „?“-Zellen: hier keine Demonstration — der Klon hat dort keine Aktion.
demos-plan-title = Inverses RL: π̂ für die erschlossene Belohnung R̂
demos-plan-label = { $name }: die erschlossene Belohnung R̂ (normiert) und die Strategie π̂, die die Wertiteration dafür findet
demos-plan-empty = Inverses RL schrittweise oder bis zur Konvergenz laufen lassen, um eine Belohnung zu erschließen: hier erscheinen die Pfeile von π̂.
demos-truth-title = Die Wahrheit: π* für die Belohnung R des Layouts
demos-truth-label = { $name }: die Belohnung R des Layouts (normiert) und die optimale Strategie π*
demos-identifiable = Eine Belohnung ist nur bis auf Verschiebung und Skalierung bestimmbar (sogar R = 0 macht jede Strategie optimal), darum zeigen beide Karten (R − min) / (max − min): Vergleichen Sie, wo die Belohnung hoch ist, nicht ihre Zahlen.
demos-cell-bc = { $cell }: { $steps ->
        [one] 1 demonstrierter Schritt
       *[other] { $steps } demonstrierte Schritte
    }; der Klon geht { $action }
demos-cell-unseen = { $cell }: hier keine Demonstration
demos-cell-value = { $cell }: { $what } { $value }
demos-cell-value-arrow = { $cell }: { $what } { $value }, die Strategie geht { $action }
demos-what-reward-inferred = R̂ (normiert)
demos-what-reward-true = R (normiert)
demos-what-expert = μ̃
demos-what-learner = μ
demos-what-difference = μ̃ − μ

## Läufe
demos-walk-clone-moving = Der Klon: Schritt { $steps }, bei { $cell } …
demos-walk-clone-terminal = Der Klon hat den Endzustand { $reward } bei { $cell } nach { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritten
    } erreicht.
demos-walk-clone-lost = Der Klon hat sich bei { $cell } nach { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritten
    } verirrt: hier keine Demonstration.
demos-walk-clone-cap = Der Klon war nach { $steps } Schritten noch unterwegs (die Schrittgrenze).
demos-walk-planned-moving = π̂: Schritt { $steps }, bei { $cell } …
demos-walk-planned-terminal = π̂ hat den Endzustand { $reward } bei { $cell } nach { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritten
    } erreicht.
demos-walk-planned-lost = π̂ hat bei { $cell } nach { $steps } Schritten keine Aktion.
demos-walk-planned-cap = π̂ war nach { $steps } Schritten noch unterwegs (die Schrittgrenze).
demos-walk-no-demos = Zuerst Demonstrationen aufzeichnen oder erzeugen: der Klon hat nichts nachzuahmen.

## Inverses RL
demos-irl-idle = { $method }: „Schritt“ für eine Iteration, oder „Bis zur Konvergenz“.
demos-irl-status-maxent = { $method }, Iteration { $n }: mittlere Log-Likelihood der demonstrierten Aktionen { $loglik }, Zielfunktion ℓ(θ) = { $objective }, ‖∇ℓ‖∞ = { $residual } — { $progress }
demos-irl-status-projection = { $method }, Iteration { $n }: ‖f̃ − μ̄‖₂ = { $objective }, die Strategie dieser Iteration allein { $residual } — { $progress }
demos-irl-progress-running = läuft …
demos-irl-progress-paused = noch nicht konvergiert
demos-irl-progress-converged = konvergiert
demos-irl-progress-cap = an der Iterationsgrenze angehalten
demos-irl-progress-stalled = kein Schritt verbessert es mehr
demos-irl-ran = { $n ->
        [one] 1 Iteration
       *[other] { $n } Iterationen
    } in { $ms } ms ({ $work } ms Rechnen, der Rest Zeichnen zwischen den Frames).
demos-value-compare = Ab dem Start { $cell }, unter der wahren Belohnung: U^π̂ = { $value }, U* = { $optimal } (π̂ verliert { $regret }).
demos-value-undefined = Ab dem Start { $cell }: π̂ erreicht nie einen Endzustand, also ist U^π̂ nicht definiert; U* = { $optimal }.
demos-value-optimal-only = Ab dem Start { $cell }: U* = { $optimal } unter der wahren Belohnung. Eine Belohnung erschließen, um π̂ damit zu vergleichen.
demos-value-not-converged = Vom Start { $cell }: die Wertiteration mit der wahren Belohnung ist in { $sweeps } Durchläufen nicht konvergiert, also gibt es kein U* zum Vergleich (nach dem letzten Durchlauf U = { $value }, noch in Bewegung). Mit γ = 1 lässt eine Lebensbelohnung, die das Bleiben bezahlt, U unbeschränkt wachsen.
demos-value-diverging = Vom Start { $cell }: mit der wahren Belohnung wachsen die Werte unbeschränkt (U = { $value } nach { $sweeps } Durchläufen), also gibt es kein U* zum Vergleich: mit γ = 1 ist eine Lebensbelohnung, die das Bleiben bezahlt, umso mehr wert, je länger der Agent nie endet.
demos-inside-title = Im Inneren des inversen RL: welches Ziel verfolgt der Experte?
demos-inside-empty = Inverses RL einen Schritt weit laufen lassen, um die Besuchshäufigkeiten des Experten und des Lernenden nebeneinander zu sehen.
demos-irl-explain-maxent = Maximum-Entropy-IRL steigt seine Zielfunktion ℓ(θ) = θ · f̃ − log Z(θ) − (λ/2)‖θ‖² hinauf, θ ← θ + η ∇ℓ, mit ∇ℓ = f̃ − E_πθ[f] − λθ = Σ_s (μ̃(s) − μ(s)) φ(s) − λθ: die diskontierten Besuchshäufigkeiten μ̃ des Experten minus die der weich-optimalen Strategie für R_θ = θ · φ. Wo die Differenz positiv ist, steigt die Belohnung. ℓ ist keine Log-Likelihood (bei verrauschten Zügen kann es positiv sein); das Diagramm zeigt die mittlere Log-Likelihood der demonstrierten Aktionen unter der weich-optimalen Strategie, (1/N) Σ log π_θ(a | s), die nie über 0 liegt.
demos-irl-explain-projection = Das Projektionsverfahren (Apprenticeship Learning) fügt in jeder Iteration die optimale Strategie für die Belohnung w · φ mit w = f̃ − μ̄ hinzu und bewegt die Merkmalserwartungen μ̄ der Mischung zu denen des Experten f̃; es hält an, wenn sie innerhalb der Toleranz liegen.
demos-expert-visits = Experte μ̃(s)
demos-learner-visits = Lernender μ(s)
demos-visits-difference = Differenz μ̃(s) − μ(s)
demos-visits-label = { $name }: { $what }
demos-chart-title-maxent = Mittlere Log-Likelihood der demonstrierten Aktionen (1/N) Σ log π_θ(a | s) (höher ist besser)
demos-chart-title-projection = Abstand ‖f̃ − μ̄‖₂ (kleiner ist besser)
demos-chart-x = Iteration
demos-chart-label = { $title }: { $n ->
        [one] 1 Iteration
       *[other] { $n } Iterationen
    }, letzter Wert { $last }

## Meldungen
demos-stored-terminal = Demonstration { $n } gespeichert: Sie hat den Endzustand bei { $cell } nach { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritten
    } erreicht.
demos-stored-cap = Demonstration { $n } gespeichert: an der Schrittgrenze nach { $steps } Schritten abgeschnitten, bei { $cell }.
demos-stored-ended = Demonstration { $n } gespeichert: { $steps ->
        [one] 1 Schritt
       *[other] { $steps } Schritte
    }, beendet bei { $cell }.
demos-generated = { $count ->
        [one] 1 Demonstration
       *[other] { $count } Demonstrationen
    } erzeugt ({ $expert }, ε = { $epsilon }, Startwert { $seed }); die nächste Serie bekommt den Startwert { $next }.
demos-loaded = { $count ->
        [one] 1 Demonstration
       *[other] { $count } Demonstrationen
    } aus { $name } geladen.
demos-load-failed = { $name } konnte nicht geladen werden: { $error }. Die Demonstrationen sind unverändert.
demos-read-failed = { $name } konnte nicht gelesen werden: { $error }
demos-save-failed = Der Browser hat den Download verweigert.
demos-removed-last = Demonstration { $n } entfernt.
demos-cleared = { $count ->
        [one] 1 Demonstration
       *[other] { $count } Demonstrationen
    } gelöscht.
demos-link-failed = Kein Link: { $error }
demos-link-bad = Die Demonstrationen des Links konnten nicht gelesen werden: { $error }. Die Ansicht wurde ohne sie geöffnet.
demos-link-loaded = { $count ->
        [one] 1 Demonstration
       *[other] { $count } Demonstrationen
    } aus dem Link geöffnet.
demos-layout-kept = Das Layout hat sich geändert; die { $count } Demonstrationen passen dazu und wurden behalten (inverses RL beginnt neu).
demos-layout-pending = Das Layout hat sich in der Planungsansicht geändert (jetzt { $name }), aber die { $count } Demonstrationen passen nicht dazu ({ $error }). Sie bleiben auf dem Layout, auf dem sie entstanden sind.
demos-no-layout = Es gibt noch kein Layout.
demos-start-not-open = { $cell } ist { $kind }: ein Start muss eine offene Zelle sein.
demos-kind-outside = außerhalb des Gitters
demos-kind-wall = eine Wand
demos-kind-terminal = ein Endzustand
demos-gen-no-starts = Mindestens eine Startzelle angeben.
demos-gen-bad-starts = Startzellen: „{ $text }“ ist keine Zelle; als Zeile,Spalte; Zeile,Spalte schreiben, z. B. 4,0; 2,1 (ab 0, Zeile 0 oben).
demos-gen-no-arrows = Die Pfeile der Lehrperson kommen aus der Planungsansicht: dort „Strategiebewertung: meine Pfeile“ wählen und Zellen anklicken, um sie zu setzen.
demos-gen-arrows-other-layout = Die Pfeile der Planungsansicht gehören zu einem anderen Layout: zuerst auf dem Layout der Planungsansicht neu beginnen.
demos-rec-err-not-recording = Es wird keine Demonstration aufgezeichnet: zuerst eine Pfeiltaste drücken.
demos-rec-err-not-adjacent = { $to } liegt nicht neben dem Agenten bei { $from }: eine benachbarte offene Zelle anklicken.
demos-rec-err-full = Es sind schon { $max } Demonstrationen gespeichert; zuerst einige entfernen.
demos-rec-err-click-while-recording = Zuerst die Demonstration beenden (Enter beendet sie, wo sie ist), dann klicken, um den Start zu versetzen.

## Fehler in Dateien, Links und beim inversen RL (Trajektorien und Schritte ab 1 gezählt)
demos-json-null = null
demos-json-bool = ein Wahrheitswert
demos-json-number = eine Zahl
demos-json-string = eine Zeichenkette
demos-json-array = ein Array
demos-json-object = ein Objekt
demos-err-not-json = kein JSON: { $message } (Zeile { $line }, Spalte { $column })
demos-err-too-large = die Datei hat { $bytes } Bytes; höchstens { $max } werden gelesen
demos-err-shape = die Datei muss ein JSON-Objekt {"{"}"demonstrations": [[…], …]{"}"} sein: { $detail }
demos-err-not-array = Trajektorie { $trajectory }: ein Array von Schritten erwartet, { $found } gefunden
demos-err-empty-trajectory = Trajektorie { $trajectory } hat keinen Schritt: eine Demonstration braucht mindestens einen Schritt (Zelle, Aktion)
demos-err-long-trajectory = Trajektorie { $trajectory } hat { $steps } Schritte; höchstens { $max } sind erlaubt
demos-err-too-many-trajectories = { $count } Trajektorien; höchstens { $max } sind erlaubt
demos-err-too-many-steps = insgesamt { $count } Schritte; höchstens { $max } sind erlaubt
demos-err-step = Trajektorie { $trajectory }, Schritt { $step }: { $problem }
demos-err-empty = keine Demonstrationen: mindestens eine Trajektorie ist nötig
demos-step-not-object = ein Objekt {"{"}"row": r, "col": c, "action": "up"{"}"} erwartet, { $found } gefunden
demos-step-missing = `{ $field }` fehlt
demos-step-bad-index = `{ $field }` ist { $value }: eine ganze Zahl ≥ 0 erwartet
demos-step-unknown-action = unbekannte Aktion { $value }: "up", "right", "down" oder "left" erwartet
demos-step-unknown-key = unbekannter Schlüssel `{ $key }`: ein Schritt hat `row`, `col` und `action`
demos-step-end-not-last = ein Schritt ohne Aktion beendet die Trajektorie, er muss also der letzte sein
demos-step-outside = { $cell } liegt außerhalb des { $rows } × { $cols }-Gitters
demos-step-wall = { $cell } ist eine Wand
demos-step-terminal-action = { $cell } ist ein Endzustand: er beendet die Trajektorie und hat keine Aktion (`action` weglassen)
demos-step-unreachable = der Zug { $action } von { $from } kann { $to } nicht erreichen (P = 0 auf diesem Layout)
demos-link-err-too-long = die Demonstrationen brauchen { $chars } Zeichen; ein Link trägt höchstens { $max }: sie stattdessen als Datei speichern
demos-link-err-bad = Trajektorie { $trajectory }, Zeichen { $at }: { $problem }
demos-link-err-not-neighbour = Trajektorie { $trajectory } geht von { $from } nach { $to }, keiner Nachbarzelle
demos-link-problem-start = die Startzelle als ZEILE.SPALTE- erwartet
demos-link-problem-action = eine Aktion U, R, D oder L erwartet
demos-link-problem-no-step = die Trajektorie hat keinen Schritt
demos-link-problem-off-grid = die Trajektorie verlässt das Gitter
demos-link-problem-too-long = die Trajektorie ist zu lang
demos-link-problem-too-many-steps = insgesamt zu viele Schritte
demos-irl-err-no-demos = Inverses RL braucht Demonstrationen: zuerst welche aufzeichnen oder erzeugen.
demos-irl-err-table = der Horizont H = { $horizon } × { $open } offene Zellen × 4 Aktionen ergibt { $entries } Einträge der Strategie, zu viele für MaxEnt: kürzere Demonstrationen verwenden
demos-irl-err-reward-range = die erschlossene Belohnung { $value } bei { $cell } liegt außerhalb des zulässigen Bereichs
