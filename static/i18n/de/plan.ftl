# Die Ansicht Planen: Wert- und Strategieiteration auf einem bekannten Modell.

## Parameter
plan-parameters = Parameter
plan-layout = Gitter
plan-layout-custom = Eigenes
plan-discount = Diskontfaktor γ
plan-noise = Rauschen
plan-living-reward = Belohnung pro Schritt
plan-noise-model = Rauschmodell
plan-convention = Belohnungskonvention
plan-decimals = Nachkommastellen
noise-model-perpendicular = senkrecht (80/10/10)
noise-model-stay = bleiben (Bewegung misslingt)
noise-model-adjacent = benachbart (jede Nachbarzelle)
convention-state = Zustand: U = R(s) + γ max Σ P U
convention-transition = Übergang: U = max Σ P [r + γ U]

## Schrittweise
plan-stepping = Schrittweise
plan-algorithm = Algorithmus
plan-live = Sofort lösen (live)
step-value-iteration = Wertiteration (synchron)
step-value-iteration-in-place = Wertiteration (in place)
step-evaluate-optimal = Strategiebewertung: die gierige Strategie von U*
step-evaluate-random = Strategiebewertung: gleichverteilte Zufallsstrategie
step-evaluate-custom = Strategiebewertung: meine Pfeile (Zelle anklicken)
step-policy-iteration = Strategieiteration
step-prioritized-sweeping = Priorisierte Durchläufe
plan-step = Schritt
plan-step-state = Zustandsschritt
plan-back = Zurück
plan-run = Starten
plan-pause = Pause
plan-reset = Zurücksetzen
plan-evaluate = Bewerten
plan-improve = Verbessern
plan-speed = Geschwindigkeit (Durchläufe pro Sekunde)
plan-speed-value = { $n ->
        [one] { $n } Durchlauf pro Sekunde
       *[other] { $n } Durchläufe pro Sekunde
    }
plan-history = Verlauf
plan-history-value = Durchlauf { $k } von { $n }
plan-q-values = Q-Werte
plan-show-equation = Gleichung zeigen
plan-coordinates = Koordinaten
coords-aima = (Spalte, Zeile) von unten links, ab 1
coords-zero = (Spalte, Zeile) von unten links, ab 0
coords-rowcol = (Zeile, Spalte) von oben, ab 1
plan-shortcuts = Tastenkürzel (?)

## Die Statuszeile beim schrittweisen Vorgehen
status-line = { $name } — Durchlauf { $k }{ $residual }{ $mid }{ $phase }{ $converged }{ $history }
status-line-pi = { $name } — { $evaluations ->
    [one] 1 Bewertung
   *[other] { $evaluations } Bewertungen
}, { $improvements ->
    [one] 1 Verbesserung
   *[other] { $improvements } Verbesserungen
}{ $residual }{ $mid }{ $phase }{ $converged }{ $history }
status-residual = , max |ΔU| = { $residual }
status-mid-sweep = {" "}(mitten im Durchlauf)
status-next-evaluate = , als Nächstes: bewerten
status-next-improve = , als Nächstes: verbessern
status-converged = {" "}— konvergiert
status-history = {" "}— gezeigt: aufgezeichneter Durchlauf { $k }
live-converged = Wertiteration nach { $sweeps ->
        [one] { $sweeps } Durchlauf
       *[other] { $sweeps } Durchläufen
    } konvergiert (max |ΔU| = { $residual })
live-not-converged = Wertiteration nach { $sweeps } Durchläufen ohne Konvergenz angehalten
live-refining = Verfeinern … Durchlauf { $sweeps } (max |ΔU| = { $residual })

## Was ein Schritt getan hat
event-undone = Letzten Schritt rückgängig gemacht.
event-at-start = Zurück am Anfang (U = 0).
event-cannot-step = Schritt nicht möglich: { $error }
event-state = U{ $cell } aktualisiert: { $old } → { $new }
event-state-sweep-done = U{ $cell } aktualisiert: { $old } → { $new } (Durchlauf fertig)
event-sweep = Durchlauf { $k } fertig, max |ΔU| = { $residual }
event-evaluated = Strategie bewertet: U = U^π (exakte Lösung)
event-improved-optimal = Verbessert: keine Aktion geändert — die Strategie ist optimal.
event-improved = Verbessert: { $n ->
        [one] { $n } Zustand hat seine Aktion geändert (hervorgehoben).
       *[other] { $n } Zustände haben ihre Aktion geändert (hervorgehoben).
    }
event-converged = Konvergiert: nichts mehr zu tun.
event-pi-done = Die Strategieiteration ist fertig: die letzte Verbesserung hat keine Aktion geändert, die Strategie ist also optimal. Zurücksetzen beginnt von vorn.
event-evaluate-first = Zuerst bewerten: die Verbesserung macht π gierig bezüglich U^π, und diese Strategie ist noch nicht bewertet.
event-improve-next = Diese Strategie ist schon bewertet: als Nächstes verbessern.
event-reset = Auf U = 0 zurückgesetzt.

## Woher die erklärten Zahlen stammen
context-before-first = vor dem ersten Durchlauf: jedes U ist 0
context-current = mit den aktuellen Werten (Durchlauf { $k })
context-sweep = ihre Aktualisierung in Durchlauf { $k }, aus den Werten von Durchlauf { $previous }
context-converged = bei Konvergenz

## Hinweise
notice-sweep-cap = Die Wertiteration ist in { $cap } Durchläufen nicht konvergiert (max |ΔU| = { $residual } im letzten Durchlauf). Bei γ = 1 sammelt ein Agent, der nie einen Endzustand erreicht, ewig Belohnung; γ senken oder jeden Zustand einen Endzustand erreichen lassen.
notice-sweep-cap-discounted = Die Wertiteration ist in { $cap } Durchläufen nicht konvergiert (max |ΔU| = { $residual } im letzten Durchlauf): Bei γ so nahe an 1 konvergiert sie langsam; γ etwas senken, um die Lösung zu sehen.
notice-diverging = Die Nutzenwerte wachsen unbegrenzt: bei γ = 1 kann der Agent ewig positive Belohnung sammeln, ohne einen Endzustand zu erreichen. γ oder die Belohnung pro Schritt senken.
notice-bad-link = Der Link ließ sich nicht öffnen: { $error }. Stattdessen wird das Standardgitter gezeigt.
notice-bad-exercise-link = Die Übung im Link ließ sich nicht öffnen: { $error }. Das Gitter des Links wird ohne sie gezeigt.
notice-bad-link-kept = Der Link ließ sich nicht öffnen: { $error }. Ihr eigenes Gitter wird gezeigt, wie Sie es verlassen haben.
notice-restore-failed = Das gespeicherte Gitter ließ sich nicht wiederherstellen: { $error }. Gezeigt wird das Standardgitter. Es ist unter dem Schlüssel { $key } aufbewahrt.
notice-restore-failed-lost = Das gespeicherte Gitter ließ sich nicht wiederherstellen: { $error }. Gezeigt wird das Standardgitter.
notice-edit-refused = { $what }: { $error }. Das Gitter bleibt unverändert.
notice-loaded = { $name } geladen.
edit-cannot-paint = Diese Zelle lässt sich nicht malen
edit-cannot-add = Am Rand { $edge } lässt sich keine Reihe hinzufügen
edit-cannot-remove = Der Rand { $edge } lässt sich nicht entfernen
edit-cannot-resize = Größe { $rows } × { $cols } ist nicht möglich
edit-cannot-load = { $name } ließ sich nicht laden
edge-top = oben
edge-bottom = unten
edge-left = links
edge-right = rechts

## Der Editor
tool-wall = Wand
tool-open = Frei
tool-start = Start
tool-terminal = Endzustand
tool-reward-cell = Zelle mit Belohnung
tool-eraser = Radierer

## Diagramme
chart-cell-title = U{ $cell } über die Durchläufe
editor-label = Gittereditor
editor-start = Gitter bearbeiten (E)
editor-stop = Bearbeiten beenden (E)
editor-undo = Rückgängig
editor-redo = Wiederholen
editor-tool = Werkzeug (klicken oder über das Gitter ziehen)
editor-terminal-reward = Belohnung des Endzustands
editor-cell-reward = Belohnung der Zelle
editor-rows = Zeilen
editor-columns = Spalten
editor-resize = Größe ändern
editor-add-row = Zeile { $edge } hinzufügen
editor-remove-row = Zeile { $edge } entfernen
editor-add-column = Spalte { $edge } hinzufügen
editor-remove-column = Spalte { $edge } entfernen
editor-layout-text = Gittertext
editor-text-error = Zeile { $line }, Spalte { $column }: { $error }
editor-apply = Übernehmen
editor-download-txt = .txt herunterladen
editor-download-json = .json herunterladen
editor-load-file = Gitterdatei laden
editor-copy-link = Link kopieren
editor-share-link = Link zum Teilen
editor-link-copied = In die Zwischenablage kopiert; die Adresszeile zeigt den Link ebenfalls.
editor-link-select = Der Browser hat das Kopieren nicht erlaubt: Der Link ist markiert, drücken Sie Strg+C (⌘C).
editor-exports = Export für Folien und Handouts
editor-annotated = mit Werten und Pfeilen
editor-export-png = PNG exportieren
editor-export-svg = SVG exportieren
editor-export-csv = CSV exportieren
editor-export-latex = LaTeX exportieren
editor-my-layouts = Meine Gitter
editor-layout-name = Name des Gitters
editor-name = Name
notice-save-no-name = Geben Sie dem Gitter einen Namen, um es unter Meine Gitter zu speichern.
notice-save-full = Meine Gitter ist voll ({ $max } Gitter): löschen Sie eines, um ein weiteres zu speichern.
editor-replace-ask = Unter Meine Gitter gibt es schon ein Gitter namens „{ $name }“. Durch dieses ersetzen?
editor-replace-yes = Ersetzen
editor-replace-no = Das alte behalten
editor-save = Speichern
editor-load = Laden
editor-rename = Umbenennen
editor-delete = Löschen
editor-new-name = neuer Name
editor-new-name-for = Neuer Name für { $name }

## Die Tastenkürzel
help-title = Tastenkürzel
help-close = Schließen
keys-step = Schritt: ein ganzer Durchlauf (Strategieiteration: die nächste Phase)
keys-step-state = Zustandsschritt: ein Zustand, obere Zeile zuerst, von links nach rechts
keys-back = Zurück: letzten Schritt rückgängig machen
keys-run = Starten / Pause im Tempo des Schiebereglers; hält bei Konvergenz von selbst an
keys-reset = Auf U = 0 zurücksetzen
keys-evaluate = Strategieiteration: Bewerten (U ← U^π, exakt)
keys-improve = Strategieiteration: Verbessern (π ← gierig in U)
keys-q = Q-Werte-Ansicht ein oder aus
keys-presenter = Präsentationsmodus ein oder aus
keys-edit = Bearbeiten ein oder aus (Wände, Endzustände, Belohnungen malen)
keys-undo = Letzte Änderung am Gitter rückgängig machen
keys-redo = Rückgängig gemachte Änderung wiederholen
keys-move = Ausgewählte Zelle bewegen (ihre Aktualisierung wird erklärt)
keys-help = Diese Hilfe
keys-close = Diese Hilfe schließen
legend-label = Farbskala der Nutzenwerte

## Die Erklärung
explain-label = Diese Aktualisierung erklären
explain-heading = Die Aktualisierung von U{ $cell }
explain-terminal-heading = U{ $cell }: ein Endzustand
explain-terminal-transition = U{ $cell } = 0 (seine Belohnung { $reward } wird beim Betreten gezahlt)
explain-average = Mittelwert
explain-equation = Bellman-Gleichung
explain-hint = Eine Zelle anklicken (oder die Pfeiltasten nutzen), um ihre Aktualisierung ausgeschrieben zu sehen.
mode-editing = Bearbeiten: klicken oder ziehen zum Malen
plan-view = Gitterwelt
chart-section = Konvergenzdiagramme
chart-convergence-title = max |ΔU| pro Durchlauf
chart-convergence-label = Konvergenz: max |ΔU| über { $n } aufgezeichnete Durchläufe, logarithmisch
chart-sweep = Durchlauf
notice-read-failed = { $name } ließ sich nicht lesen: { $error }
notice-export-failed = Export fehlgeschlagen: { $error }

## Die zugänglichen Namen des Gitters
grid-label = { $name }: Nutzenwerte und beste Aktionen
cell-wall = Zeile { $row }, Spalte { $col }: Wand
values-table-open = Alle Werte als Tabelle (dieses Gitter ist zu groß, um es Zelle für Zelle zu zeigen)
values-table-caption = { $name }: Nutzen, Zeile für Zeile (Zeile 1 oben)
values-table-row-col = Zeile \ Spalte
cell-terminal = Zeile { $row }, Spalte { $col }: Endzustand, Belohnung { $reward }, Nutzen { $u }
cell-open = Zeile { $row }, Spalte { $col }{ $own }: Nutzen { $u }{ $best }
cell-open-hidden = Zeile { $row }, Spalte { $col }{ $own }: Nutzen verborgen{ $best }
cell-own-reward = , Belohnung { $reward }
cell-own-start = , Start
cell-best = , beste Aktion { $actions }
word-or = oder
action-up = hoch
action-right = rechts
action-down = runter
action-left = links

## Vorgegebene Layouts: ihre Titel in der Liste.
preset-aima-4x3 = AIMA 4x3
preset-cliff-walking = Klippenwanderung (Beispiel 6.6)
preset-cs188-book = CS188 BookGrid
preset-cs188-bridge = CS188 BridgeGrid
preset-cs188-cliff = CS188 CliffGrid
preset-cs188-discount = CS188 DiscountGrid
preset-cs188-maze = CS188 MazeGrid
preset-irl-goal-pit = Ziel und Grube (inverses RL)
preset-robot-world-adjacent = Roboterwelt (0,1 in jede unbeabsichtigte Nachbarzelle)
preset-robot-world-deterministic = Roboterwelt (deterministisch)
preset-robot-world-stay = Roboterwelt (80 % Bewegung, 20 % bleibt)
preset-sutton-barto-4x4 = Sutton & Barto 4x4 (Beispiel 4.1)
preset-treasure-hunt = Schatzsuche
