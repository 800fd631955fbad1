# Pogled Učenje: TD, Q-učenje, SARSA in ADP iz izkušenj.

## Učenci
learner-td-optimal = Pasivni TD: optimalna strategija
learner-td-random = Pasivni TD: naključna strategija
learner-q-learning = Q-učenje
learner-sarsa = SARSA
learner-dyna-q = Dyna-Q
learner-adp-active = ADP, aktivno (raziskovalna funkcija)
learner-adp-optimal = ADP, pasivno: optimalna strategija
learner-adp-random = ADP, pasivno: naključna strategija
learner-short-td-optimal = TD (optimalna π)
learner-short-td-random = TD (naključna π)
learner-short-q-learning = Q-učenje
learner-short-sarsa = SARSA
learner-short-dyna-q = Dyna-Q
learner-short-adp-active = ADP (aktivno)
learner-short-adp-optimal = ADP (optimalna π)
learner-short-adp-random = ADP (naključna π)
reference-optimal = U*
reference-random = U^π naključne strategije
rate-constant = stalna α
rate-inverse = α(N) = 1/N
rate-decay = α(N) = C/(D + N)
traces-off = izklopljene (en korak)
traces-accumulating = seštevajoče
traces-replacing = nadomeščajoče
describe-epsilon-decay = ε { $start } → { $end } v { $n ->
        [one] { $n } epizodi
        [two] { $n } epizodah
       *[other] { $n } epizodah
    }
describe-planning = { $n } posodobitev načrtovanja na korak
describe-seed = seme { $seed }

## Stanje
learn-status-counts = { $episodes ->
        [one] { $episodes } epizoda
        [two] { $episodes } epizodi
        [few] { $episodes } epizode
       *[other] { $episodes } epizod
    }, { $steps ->
        [one] { $steps } korak
        [two] { $steps } koraka
        [few] { $steps } koraki
       *[other] { $steps } korakov
    }
learn-status-in-episode = {" "}(epizoda { $episode }: korak { $step })
learn-status-mean-return = , povprečna znižana nagrada zadnjih { $n } epizod = { $mean }
learn-running = Teče: epizoda { $done } od { $target }
learn-animating = Animacija ene epizode …
learn-ran = { $episodes } epizod v { $ms } ms
learn-idle = Miruje
learn-setup-error = { $learner }: { $error }
learn-drive-error = Ročna vožnja: { $error }

## Zadnji korak, razložen
learn-explain-label = Zadnji korak: { $title }
learn-explain-none = { $title }: še ni koraka
learn-explain-heading = { $title }: zadnji korak
learn-explain-hint = Pritisnite Korak (ali vodite agenta s puščicami), da vidite en prehod in njegovo posodobitev.
learn-truth = prava { $name } = { $value }
why-by-hand = ročno
why-random-policy = π: naključna
why-policy = π(s)
why-explored = raziskovanje, ε = { $epsilon }
why-greedy-epsilon = požrešno, ε = { $epsilon }
why-optimistic = optimistično: N(s,a) < Nₑ
why-greedy = požrešno
explain-transition = Epizoda { $episode }, korak { $step }: s = { $s }, a = { $a } ({ $how }), r = { $r }, s′ = { $next }
explain-terminal = {" "}— končno stanje, U{ $next } = { $value }
explain-target = cilj r + γ·{ $next } = { $target }; α = { $alpha } pri N = { $count }
explain-traces-rule = δ = r + γ·{ $next } − { $entry }; vsak vnos x se premakne za α·δ·e(x), e je sled upravičenosti
explain-model-rule = N(s,a) in N(s,a,s′) štejeta prehod; P̂(s′|s,a) = N(s,a,s′)/N(s,a); U se izračuna iz P̂ in r̂ po vsaki epizodi
explain-planning = nato { $n } posodobitev načrtovanja iz naučenega modela
explain-end-terminal = epizoda { $episode } se je končala po { $steps } korakih (doseženo končno stanje), znižana nagrada G = { $return }
explain-end-cap = epizoda { $episode } se je končala po { $steps } korakih (omejitev korakov), znižana nagrada G = { $return }
learn-model-label = Naučeni model
learn-model-heading = Naučeni model P̂(s′ | { $cell }, a)
learn-model-action = Dejanje a

## Pogled
learn-label = Učenje iz izkušenj
learn-loading = Nalagam mrežo …
learn-panel-title = Učenec { $n }: { $learner }
learn-learner-n = Učenec { $n }
learn-grid-label = { $title }: naučene vrednosti na { $name }
learn-true-grid-label = { $name }: prave vrednosti
learn-no-traces = Ta učenec nima sledi upravičenosti: pod Sledi upravičenosti izberite sledi z λ > 0, da vidite e(s,a).
learn-true-label = Prave vrednosti
learn-true-title = Prave vrednosti { $reference } (izračunane z modelom)
learn-true-hint = Čemur naj se učenec približa: iteracija koristnosti ali vrednotenje strategije na pravem P.
learn-layout-changed = Mreža se je v pogledu Načrtovanje spremenila (zdaj { $name }); ti učenci se še naprej učijo na tisti, s katero so začeli.
learn-use-new-layout = Začni znova na novi mreži
learn-drive-hint = Puščice: sami vodite učenca 1 — šum mreže še vedno deluje in uči se iz vaših potez.
learn-drive-refused = Puščice vodijo TD, ADP, Q-učenje (brez sledi) in Dyna-Q; SARSA sama izbira naslednje dejanje.
learn-training = Učenje
learn-step = Korak
learn-episode = Epizoda
learn-run = Zaženi
learn-stop = Ustavi
learn-reset = Ponastavi
learn-run-episodes = Epizod na zagon
learn-progress = Napredek učenja
learn-speed = Hitrost (korakov na sekundo)
learn-show-q = Pokaži Q-vrednosti (trikotniki)
learn-show-true = Pokaži prave vrednosti
learn-show-visits = Število obiskov N(s,a) (toplotna karta)
learn-show-traces = Sledi upravičenosti e(s,a) (toplotna karta; nastavite λ)
learn-compare = Drug ob drugem: drugi učenec
learn-second = Drugi učenec

## Nastavitve učenca
learn-settings = Nastavitve učenca
learn-learner = Učenec
learn-rate-schedule = Potek stopnje učenja
learn-alpha = Stopnja učenja α
learn-alpha-c = Konstanta C v C/(D + N)
learn-alpha-d = Zamik D v C/(D + N)
learn-exploration = Raziskovanje
learn-epsilon-greedy = ε-požrešno, ε pada
learn-exploration-function = raziskovalna funkcija f(u, n)
learn-eps-start = ε na začetku
learn-eps-end = ε na koncu
learn-eps-decay = ε pada skozi (epizod)
learn-r-plus = Optimistična nagrada R⁺
learn-n-e = Poskusov na dejanje Nₑ
learn-traces = Sledi upravičenosti
learn-lambda = Upadanje sledi λ
learn-planning = Posodobitev načrtovanja na korak
learn-step-cap = Omejitev korakov na epizodo
learn-seed = Seme
learn-random-start = Naključen začetek (katera koli prosta celica)

## Grafi
chart-learning-curves = Krivulje učenja
chart-returns-title = Znižana nagrada na epizodo (drseče povprečje { $window })
chart-returns-label = Znižana nagrada na epizodo v { $n } epizodah, z drsečim povprečjem
chart-rms-title = RMS-napaka naučene U glede na { $reference }
chart-rms-label = RMS-napaka naučenih vrednosti glede na { $reference } v { $n } epizodah
chart-episode = epizoda
learn-heat-visits = Število obiskov N(s,a)
learn-heat-traces = Sledi upravičenosti e(s,a)
learn-heat-range = 0 … { $max } (logaritemska lestvica)
learn-td-no-q = Pasivni TD se uči koristnosti U(s) strategije, ki ji sledi, ne Q(s, a): trikotnikov Q ni. Puščice so pogled en korak naprej s pravim modelom P, ki ga TD ne pozna.
learn-td-arrows = Puščice so pogled en korak naprej s pravim modelom P, ki ga pasivni TD ne pozna: uči se le U(s).
explain-slip = {" "}— poskusil { $tried }, zdrsnil { $went }
explain-slip-stayed = {" "}— poskusil { $tried }, zdrsnil v zid in ostal
learn-settings-pending = Nove nastavitve začnejo veljati ob naslednji ponastavitvi; do takrat se učenci učijo naprej kot prej ({ $settings }) in obdržijo, kar so se naučili.
learn-settings-apply = Ponastavi z novimi nastavitvami

## Datoteke tabel Q (zavihka Učenje in Globoko RL)
learn-q-files = Datoteke tabel Q
learn-download-q = Prenesi tabelo Q (JSON)
learn-load-q-compare = Naloži tabelo Q za primerjavo
learn-load-q-continue = Nadaljuj iz tabele Q
learn-q-files-note = Q učenca 1 v obliki JSON rl-lab-q-table RL Laba, kot jo zapiše rl-lab learn … --save-q. Nadaljevanje zamenja Q učenca 1; števci obiskov N(s, a) in epizode niso v datoteki in ostanejo, kot so.
learn-q-loaded = Tabela Q { $file } naložena: prikazana je ob učencu 1.
learn-q-continued = Učenec 1 nadaljuje iz tabele Q { $file }.
learn-q-refused = Iz { $file } ni mogoče nadaljevati: { $error }
learn-file-unreadable = { $file } ni bilo mogoče prebrati: { $reason }
learn-loaded-title = Tabela Q iz { $file }
learn-loaded-grid-label = Tabela Q iz { $file } na { $name }: največji Q in požrešna akcija v vsaki celici
learn-loaded-compare = V primerjavi z učencem 1: enaka požrešna akcija v { $agree } od { $open } celic; največja razlika v Q je { $diff }.
learn-clear-loaded = Skrij naloženo tabelo Q
q-table-not-json = { $file } ni veljaven JSON: { $detail }
q-table-not-q-table = { $file } ni tabela Q RL Laba (njena oblika je »{ $found }«, pričakovana »rl-lab-q-table«).
q-table-version = { $file } je v različici oblike { $version }; ta RL Lab bere različico 1.
q-table-no-version = { $file } nima različice oblike; tabela Q RL Laba ima "version": 1.
q-table-bad-version = { $file } navaja različico oblike { $found }; tabela Q RL Laba ima "version": 1.
q-table-actions = { $file }: akcije morajo biti naštete kot up, right, down, left (so { $found }).
q-table-shape-rows = { $file } pravi { $rows } × { $cols }, njen q pa ima { $got } vrstic.
q-table-shape-entries = { $file } pravi { $rows } × { $cols }, vrstica { $row } njenega q pa ima { $got } vnosov.
q-table-value = { $file }: Q v vrstici { $row }, stolpcu { $col }, akcija { $action }, ni končno število.
q-table-size = { $file } je tabela { $rows } × { $cols }, postavitev pa je { $layout_rows } × { $layout_cols }.
q-table-cell-missing = { $file }, vrstica { $row }, stolpec { $col }: odprta celica nima vrednosti Q.
q-table-cell-blocked = { $file }, vrstica { $row }, stolpec { $col }: zid ali končno stanje ima vrednosti Q (biti mora null).
learn-drive-pad = Vodi učenca 1
learn-drive-up = Vodi gor
learn-drive-left = Vodi levo
learn-drive-down = Vodi dol
learn-drive-right = Vodi desno

## Bližnjice na tipkovnici (pomoč, odprta s ?)
keys-learn-step = Korak: en prehod vsakega učenca, z razlago
keys-learn-episode = Epizoda: ena cela epizoda, animirana
keys-learn-run = Zaženi nastavljeno število epizod ali Ustavi
keys-learn-reset = Ponastavi učence (začni znova)
keys-learn-drive = Vodi učenca 1 ročno (šum še vedno deluje)
learn-shortcuts = Bližnjice na tipkovnici (?)

# Errors (moved from errors.ftl: only this view makes them).
## Učenje na mreži
error-learn-alpha = stopnja učenja α = { $value } je zunaj obsega: biti mora v (0, 1]
error-learn-decay = konstanta stopnje učenja c = { $value } je zunaj obsega: c/(c + N) potrebuje končen c > 0
error-learn-decay-offset = stopnja učenja { $c }/({ $d } + N) je zunaj obsega: prva posodobitev bi imela α = { $c }/({ $d } + 1) > 1; D mora biti vsaj C − 1
error-learn-rate-syntax = stopnje učenja `{ $text }` ni mogoče prebrati: pričakovano je število v (0, 1], npr. 0.1, `1/N` ali `C/(D+N)`, npr. `60/(59+N)`
error-learn-epsilon = ε { $which } = { $value } je zunaj obsega: biti mora v [0, 1]
error-learn-epsilon-syntax = ε `{ $text }` ni mogoče prebrati: pričakovano je število v [0, 1], npr. 0.1, ali ZAČETEK..KONEC, npr. 1..0.05
error-learn-optimistic = raziskovalna nagrada R⁺ = { $value } ni končno število znotraj ±1e6
error-learn-lambda = λ = { $value } je zunaj obsega: biti mora v [0, 1]
error-learn-step-cap = omejitev korakov mora biti vsaj 1
error-learn-initial = začetna vrednost { $value } ni končno število znotraj ±1e6
error-learn-planning = Dyna-Q: korakov načrtovanja = { $value }: dovoljenih je največ { $max } na resnični korak
error-learn-traces = sledi upravičenosti niso na voljo z { $learner }; za sledi uporabite td, q-learning ali sarsa
error-learn-policy-shape = strategija ima { $got } vnosov, mreža pa { $expected } celic
error-learn-policy-missing = strategija ne da dejanja za prosto celico v vrstici { $row }, stolpcu { $col }
error-learn-state = stanje { $state } je zunaj obsega: mreža ima { $states } celic
error-learn-not-open = celica v vrstici { $row }, stolpcu { $col } ni prosta, zato agent tam ne more delovati
error-learn-impossible = iz vrstice { $row }, stolpca { $col } premik { $action } ne more doseči vrstice { $row2 }, stolpca { $col2 } (P = 0)
error-learn-reward = nagrada { $value } ni končno število
error-learn-not-by-hand = { $learner } sam izbira naslednje dejanje; ročno lahko vodite TD, ADP, Q-učenje (brez sledi) ali Dyna-Q
error-learn-q-not-learned = { $learner } se ne uči Q (TD se uči U, ADP model); iz tabele Q lahko nadaljujejo le Q-učenje, SARSA in Dyna-Q
learn-status-no-optimum = ; ni U* za primerjavo: iteracija vrednosti na tej mreži ne konvergira (γ = 1 z nagrado za neskončno bivanje?)
