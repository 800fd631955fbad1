# Pogled Načrtovanje: iteracija koristnosti in strategije na znanem modelu.

## Parametri
plan-parameters = Parametri
plan-layout = Mreža
plan-layout-custom = Po meri
plan-discount = Faktor zniževanja γ
plan-noise = Šum
plan-living-reward = Nagrada za korak
plan-noise-model = Model šuma
plan-convention = Dogovor o nagradi
plan-decimals = Decimalna mesta
noise-model-perpendicular = pravokotno (80/10/10)
noise-model-stay = obstane (premik ne uspe)
noise-model-adjacent = sosednje (katera koli sosednja celica)
convention-state = stanje: U = R(s) + γ max Σ P U
convention-transition = prehod: U = max Σ P [r + γ U]

## Korakanje
plan-stepping = Korakanje
plan-algorithm = Algoritem
plan-live = Reši takoj (v živo)
step-value-iteration = Iteracija koristnosti (sinhrono)
step-value-iteration-in-place = Iteracija koristnosti (na mestu)
step-evaluate-optimal = Vrednotenje strategije: požrešna strategija U*
step-evaluate-random = Vrednotenje strategije: enakomerno naključna strategija
step-evaluate-custom = Vrednotenje strategije: moje puščice (kliknite celico)
step-policy-iteration = Iteracija strategije
step-prioritized-sweeping = Prehodi po prioriteti
plan-step = Korak
plan-step-state = Korak stanja
plan-back = Nazaj
plan-run = Zaženi
plan-pause = Premor
plan-reset = Ponastavi
plan-evaluate = Ovrednoti
plan-improve = Izboljšaj
plan-speed = Hitrost (prehodov na sekundo)
plan-speed-value = { $n ->
        [one] { $n } prehod na sekundo
        [two] { $n } prehoda na sekundo
        [few] { $n } prehodi na sekundo
       *[other] { $n } prehodov na sekundo
    }
plan-history = Zgodovina
plan-history-value = prehod { $k } od { $n }
plan-q-values = Q-vrednosti
plan-show-equation = Pokaži enačbo
plan-coordinates = Koordinate
coords-aima = (stolpec, vrstica) od spodaj levo, od 1
coords-zero = (stolpec, vrstica) od spodaj levo, od 0
coords-rowcol = (vrstica, stolpec) od zgoraj, od 1
plan-shortcuts = Bližnjice na tipkovnici (?)

## Vrstica stanja med korakanjem
status-line = { $name } — prehod { $k }{ $residual }{ $mid }{ $phase }{ $converged }{ $history }
status-line-pi = { $name } — vrednotenj: { $evaluations }, izboljšav: { $improvements }{ $residual }{ $mid }{ $phase }{ $converged }{ $history }
status-residual = , max |ΔU| = { $residual }
status-mid-sweep = {" "}(sredi prehoda)
status-next-evaluate = , naslednje: vrednotenje
status-next-improve = , naslednje: izboljšanje
status-converged = {" "}— konvergiralo
status-history = {" "}— prikazan zapisani prehod { $k }
live-converged = Iteracija koristnosti je konvergirala po { $sweeps ->
        [one] { $sweeps } prehodu
        [two] { $sweeps } prehodih
       *[other] { $sweeps } prehodih
    } (max |ΔU| = { $residual })
live-not-converged = Iteracija koristnosti se je ustavila po { $sweeps } prehodih, ne da bi konvergirala
live-refining = Izboljševanje … prehod { $sweeps } (max |ΔU| = { $residual })

## Kaj je naredil korak
event-undone = Zadnji korak je razveljavljen.
event-at-start = Spet na začetku (U = 0).
event-cannot-step = Koraka ni mogoče narediti: { $error }
event-state = Posodobljena U{ $cell }: { $old } → { $new }
event-state-sweep-done = Posodobljena U{ $cell }: { $old } → { $new } (prehod končan)
event-sweep = Prehod { $k } končan, max |ΔU| = { $residual }
event-evaluated = Strategija ovrednotena: U = U^π (natančna rešitev)
event-improved-optimal = Izboljšano: nobeno dejanje se ni spremenilo — strategija je optimalna.
event-improved = Izboljšano: { $n ->
        [one] { $n } stanje je spremenilo dejanje (označeno).
        [two] { $n } stanji sta spremenili dejanje (označeno).
        [few] { $n } stanja so spremenila dejanje (označeno).
       *[other] { $n } stanj je spremenilo dejanje (označeno).
    }
event-converged = Konvergirano: ni več dela.
event-pi-done = Iteracija strategije je končana: zadnja izboljšava ni spremenila nobene akcije, zato je strategija optimalna. Za nov začetek pritisnite Ponastavi.
event-evaluate-first = Najprej ovrednotite: izboljšava naredi π požrešno glede na U^π, ta strategija pa še ni ovrednotena.
event-improve-next = Ta strategija je že ovrednotena: naslednji korak je izboljšava.
event-reset = Ponastavljeno na U = 0.

## Od kod so razložena števila
context-before-first = pred prvim prehodom: vsaka U je 0
context-current = glede na trenutne vrednosti (prehod { $k })
context-sweep = njena posodobitev v prehodu { $k }, iz vrednosti prehoda { $previous }
context-converged = ob konvergenci

## Obvestila
notice-sweep-cap = Iteracija koristnosti ni konvergirala v { $cap } prehodih (max |ΔU| = { $residual } v zadnjem prehodu). Pri γ = 1 agent, ki nikoli ne doseže končnega stanja, zbira nagrado v neskončnost; znižajte γ ali poskrbite, da vsako stanje doseže končno stanje.
notice-sweep-cap-discounted = Iteracija koristnosti ni konvergirala v { $cap } prehodih (max |ΔU| = { $residual } v zadnjem prehodu): pri γ tako blizu 1 konvergira počasi; malo znižajte γ, da vidite rešitev.
notice-diverging = Koristnosti rastejo brez meje: pri γ = 1 lahko agent večno zbira pozitivno nagrado, ne da bi dosegel končno stanje. Znižajte γ ali nagrado za korak.
notice-bad-link = Povezave ni bilo mogoče odpreti: { $error }. Namesto nje je prikazana privzeta mreža.
notice-bad-exercise-link = Vaje v povezavi ni bilo mogoče odpreti: { $error }. Prikazana je mreža iz povezave, brez vaje.
notice-bad-link-kept = Povezave ni bilo mogoče odpreti: { $error }. Prikazana je vaša mreža, kot ste jo pustili.
notice-restore-failed = Shranjene mreže ni bilo mogoče obnoviti: { $error }. Prikazana je privzeta mreža. Shranjena je pod ključem { $key }.
notice-restore-failed-lost = Shranjene mreže ni bilo mogoče obnoviti: { $error }. Prikazana je privzeta mreža.
notice-edit-refused = { $what }: { $error }. Mreža je ostala nespremenjena.
notice-loaded = Naloženo: { $name }.
edit-cannot-paint = Te celice ni mogoče pobarvati
edit-cannot-add = Vrstice ni mogoče dodati na robu { $edge }
edit-cannot-remove = Roba { $edge } ni mogoče odstraniti
edit-cannot-resize = Velikosti ni mogoče spremeniti na { $rows } × { $cols }
edit-cannot-load = Datoteke { $name } ni bilo mogoče naložiti
edge-top = zgoraj
edge-bottom = spodaj
edge-left = levo
edge-right = desno

## Urejevalnik
tool-wall = Zid
tool-open = Prosta
tool-start = Začetek
tool-terminal = Končno stanje
tool-reward-cell = Celica z nagrado
tool-eraser = Radirka

## Grafi
chart-cell-title = U{ $cell } skozi prehode
editor-label = Urejevalnik mreže
editor-start = Uredi mrežo (E)
editor-stop = Končaj urejanje (E)
editor-undo = Razveljavi
editor-redo = Ponovi
editor-tool = Orodje (kliknite ali vlecite po mreži)
editor-terminal-reward = Nagrada končnega stanja
editor-cell-reward = Nagrada celice
editor-rows = Vrstice
editor-columns = Stolpci
editor-resize = Spremeni velikost
editor-add-row = Dodaj vrstico { $edge }
editor-remove-row = Odstrani vrstico { $edge }
editor-add-column = Dodaj stolpec { $edge }
editor-remove-column = Odstrani stolpec { $edge }
editor-layout-text = Besedilo mreže
editor-text-error = Vrstica { $line }, stolpec { $column }: { $error }
editor-apply = Uporabi
editor-download-txt = Prenesi .txt
editor-download-json = Prenesi .json
editor-load-file = Naloži datoteko z mrežo
editor-copy-link = Kopiraj povezavo
editor-share-link = Povezava za deljenje
editor-link-copied = Kopirano v odložišče; povezava je tudi v naslovni vrstici.
editor-link-select = Brskalnik ni dovolil kopiranja: povezava je izbrana, pritisnite Ctrl+C (⌘C).
editor-exports = Izvoz za prosojnice in gradiva
editor-annotated = z vrednostmi in puščicami
editor-export-png = Izvozi PNG
editor-export-svg = Izvozi SVG
editor-export-csv = Izvozi CSV
editor-export-latex = Izvozi LaTeX
editor-my-layouts = Moje mreže
editor-layout-name = Ime mreže
editor-name = ime
notice-save-no-name = Za shranjevanje v Moje mreže mreži dajte ime.
notice-save-full = Moje mreže so polne ({ $max } mrež): izbrišite eno, da shranite drugo.
editor-replace-ask = V Mojih mrežah že obstaja mreža z imenom »{ $name }«. Jo zamenjam s to?
editor-replace-yes = Zamenjaj jo
editor-replace-no = Obdrži staro
editor-save = Shrani
editor-load = Naloži
editor-rename = Preimenuj
editor-delete = Izbriši
editor-new-name = novo ime
editor-new-name-for = Novo ime za { $name }

## Bližnjice
help-title = Bližnjice na tipkovnici
help-close = Zapri
keys-step = Korak: en cel prehod (iteracija strategije: naslednja faza)
keys-step-state = Korak stanja: posodobitev enega stanja, od zgornje vrstice, z leve na desno
keys-back = Nazaj: razveljavi zadnji korak
keys-run = Zaženi / Premor s hitrostjo drsnika; ob konvergenci se ustavi sam
keys-reset = Ponastavi na U = 0
keys-evaluate = Iteracija strategije: Ovrednoti (U ← U^π, natančno)
keys-improve = Iteracija strategije: Izboljšaj (π ← požrešno glede na U)
keys-q = Vklopi ali izklopi pogled Q-vrednosti
keys-presenter = Vklopi ali izklopi način za predavatelja
keys-edit = Vklopi ali izklopi urejanje (zidovi, končna stanja, nagrade)
keys-undo = Razveljavi zadnjo spremembo mreže
keys-redo = Ponovi razveljavljeno spremembo
keys-move = Premakni izbrano celico (njena posodobitev je razložena)
keys-help = Ta pomoč
keys-close = Zapri to pomoč
legend-label = Barvna lestvica koristnosti

## Razlaga posodobitve
explain-label = Razloži to posodobitev
explain-heading = Posodobitev U{ $cell }
explain-terminal-heading = U{ $cell }: končno stanje
explain-terminal-transition = U{ $cell } = 0 (njena nagrada { $reward } se izplača ob vstopu)
explain-average = povprečje
explain-equation = Bellmanova enačba
explain-hint = Kliknite celico (ali uporabite puščice), da vidite njeno posodobitev izpisano.
mode-editing = Urejanje: kliknite ali vlecite za barvanje
plan-view = Mreža
chart-section = Grafi konvergence
chart-convergence-title = max |ΔU| na prehod
chart-convergence-label = Konvergenca: max |ΔU| v { $n } zapisanih prehodih, logaritemska lestvica
chart-sweep = prehod
notice-read-failed = Datoteke { $name } ni bilo mogoče prebrati: { $error }
notice-export-failed = Izvoz ni uspel: { $error }

## Dostopna imena mreže
grid-label = { $name }: koristnosti in najboljša dejanja
cell-wall = vrstica { $row }, stolpec { $col }: zid
values-table-open = Vse vrednosti v tabeli (mreža je prevelika za celico po celico)
values-table-caption = { $name }: koristnosti po vrsticah (vrstica 1 zgoraj)
values-table-row-col = vrstica \ stolpec
cell-terminal = vrstica { $row }, stolpec { $col }: končno stanje, nagrada { $reward }, koristnost { $u }
cell-open = vrstica { $row }, stolpec { $col }{ $own }: koristnost { $u }{ $best }
cell-open-hidden = vrstica { $row }, stolpec { $col }{ $own }: koristnost skrita{ $best }
cell-own-reward = , nagrada { $reward }
cell-own-start = , začetek
cell-best = , najboljše dejanje { $actions }
word-or = ali
action-up = gor
action-right = desno
action-down = dol
action-left = levo

## Vnaprej pripravljene mreže: naslovi v seznamu.
preset-aima-4x3 = AIMA 4x3
preset-cliff-walking = Hoja ob prepadu (primer 6.6)
preset-cs188-book = CS188 BookGrid
preset-cs188-bridge = CS188 BridgeGrid
preset-cs188-cliff = CS188 CliffGrid
preset-cs188-discount = CS188 DiscountGrid
preset-cs188-maze = CS188 MazeGrid
preset-irl-goal-pit = Cilj in jama (inverzno spodbujevano učenje)
preset-robot-world-adjacent = Robotski svet (0,1 v vsako nenamerno sosednjo celico)
preset-robot-world-deterministic = Robotski svet (deterministični)
preset-robot-world-stay = Robotski svet (80 % premik, 20 % ostane)
preset-sutton-barto-4x4 = Sutton & Barto 4x4 (primer 4.1)
preset-treasure-hunt = Lov na zaklad
