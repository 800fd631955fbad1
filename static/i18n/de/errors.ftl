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
error-link-cut = der Link ist beschädigt: er wurde abgeschnitten (sein Ende mit der Prüfsumme fehlt); nichts wurde geöffnet und nichts von Ihnen geändert — kopieren Sie den ganzen Link noch einmal
error-link-shorter = der Link ist beschädigt: er ist { $length } Zeichen lang, wurde aber mit { $made } erstellt (abgeschnitten); nichts wurde geöffnet und nichts von Ihnen geändert — kopieren Sie den ganzen Link noch einmal
error-link-changed = der Link ist beschädigt: er passt nicht zu seiner Prüfsumme (seit dem Erstellen verändert); nichts wurde geöffnet und nichts von Ihnen geändert — kopieren Sie den ganzen Link noch einmal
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

