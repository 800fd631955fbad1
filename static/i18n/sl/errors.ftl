# Napake jedra, kot jih izpiše ukazna vrstica in pokaže aplikacija.

## Datoteke z mrežo (vrstica in stolpec štejeta od 1)
error-at-line = vrstica { $line }, stolpec { $column }: { $error }
error-unknown-token = neznana celica `{ $token }`: pričakovana je `.` (prosta), `#` (zid), `S` (začetek), število, npr. `+1` (nagrada končnega stanja), ali `r` in število, npr. `r-1` (celica z nagrado)
error-bad-number = napačno število `{ $text }`: pričakovano je končno število, npr. 1, -0.04 ali +100
error-unknown-key = neznan ključ `{ $key }`: pričakovan je eden od name, gamma, noise, noise_model, living_reward, reward_convention
error-duplicate-key = `{ $key }` je podan dvakrat
error-unknown-value = neznana vrednost { $key } `{ $value }`: pričakovano je { $expected }
error-header-after-grid = vrstica glave `{ $key }:` za začetkom mreže: vrstice glave naj bodo pred prvo vrstico mreže
error-ragged = neenake vrstice: ta vrstica ima { $found } celic, prva pa { $expected }
error-no-grid = ni mreže: za glavo je pričakovana ena vrstica celic za vsako vrstico mreže
error-too-large = prevelika: največ { $max } vrstic in { $max } stolpcev
error-json-syntax = to ni mreža v obliki JSON: { $detail }
error-json-cell = vrstica { $row }, stolpec { $col }: { $error }
error-json-ragged = neenake vrstice: vrstica { $row } ima { $found } celic, vrstica 1 pa { $expected }

## Mreže
error-grid-empty = mreža je prazna: potrebuje vsaj eno vrstico in en stolpec
error-grid-too-large = mreža je { $rows } × { $cols }; podprto je največ { $max } × { $max }
error-grid-cell-count = za velikost mreže je pričakovanih { $expected } celic, danih je { $got }
error-grid-no-open = ni proste celice: mreža potrebuje vsaj eno celico, na kateri agent lahko stoji (prosta `.`, začetek `S` ali celica z nagrado)
error-grid-two-starts = več kot ena začetna celica: (vrstica { $r1 }, stolpec { $c1 }) in (vrstica { $r2 }, stolpec { $c2 })
error-grid-bad-reward = nagrada { $value } v vrstici { $row }, stolpcu { $col } ni končno število znotraj ±{ $max }
error-grid-discount = faktor zniževanja γ = { $value } je zunaj obsega: biti mora v [0, 1]
error-grid-noise = šum = { $value } je zunaj obsega: biti mora v [0, 1]
error-grid-living-reward = nagrada za korak = { $value } je zunaj obsega: biti mora končno število znotraj ±{ $max }
error-grid-adjacent-noise = šum { $noise } je prevelik za model sosednjih celic: v vrstici { $row }, stolpcu { $col } bi { $count } nenamernih celic vzelo { $taken } in nameravanemu premiku pustilo negativno verjetnost (na tej mreži je dovoljeno največ { $max })

## Povezave za deljenje in shranjeno stanje
error-link-too-long = povezava je predolga ({ $length } znakov; največ { $max })
error-link-format = to ni povezava do mreže RL Lab (začeti se mora z #{ $prefix })
error-link-escape = povezava je poškodovana: napačno kodiran znak na mestu { $at }
error-link-utf8 = povezava je poškodovana: njeno besedilo ni veljaven UTF-8
error-link-layout = mreža v povezavi ni veljavna: { $error }
error-saved-corrupt = shranjene mreže ni mogoče prebrati ({ $detail })
error-saved-version = shranjeno mrežo je zapisala druga različica RL Lab (oblika { $found }, ta bere { $reads })
error-saved-layout = shranjena mreža { $which } ni veljavna: { $error }
error-saved-current = (trenutna)

## Vpisana števila
error-number-empty = prazno polje ni število
error-number-nan = `{ $text }` ni število
error-number-not-whole-text = `{ $text }` ni celo število
error-number-not-whole = { $value } ni celo število
error-number-range = { $value }{ $unit } je zunaj obsega: biti mora v { $range }

## Reševanje
error-solve-not-converged = ni konvergiralo: ustavljeno pri omejitvi { $sweeps } prehodov z max |ΔU| = { $residual }
error-solve-diverging = koristnosti rastejo brez meje (po { $sweeps } prehodih): pri γ = 1 neka strategija nikoli ne doseže končnega stanja, a zbira nagrado
error-solve-improper = strategija iz stanja { $state } nikoli ne doseže končnega stanja, zato pri γ = 1 njena koristnost ni definirana
error-solve-too-large = natančno reševanje zmore največ { $max } stanj; ta model jih ima { $states }
error-solve-policy-shape = strategija ima { $got } vnosov, model pa { $expected } stanj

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

## Voziček z drogom
error-cartpole-range = { $name } mora biti v { $range }, dano je { $value }
error-cartpole-max-steps = max_steps mora biti v [1, { $max }], dano je { $value }
error-cartpole-start-range = začetni razpon { $start } mora biti ≥ 0 in pod obema mejama (θ_max { $theta } rad, x_max { $x } m)
error-cartpole-params = napačen parameter vozička: { $error }
error-cartpole-config = nastavitev učenca { $name } = { $value } je zunaj obsega
error-imitation-empty = ni demonstracij, iz katerih bi se učili
error-imitation-not-finite = demonstracija { $index } ima stanje, ki ni končno
error-imitation-config = nastavitev kloniranja vedenja { $name } = { $value } je zunaj obsega

error-exercise-outside = Ta celica je zunaj mreže.
error-exercise-wall = Ta celica je zid: izberite prosto celico.
error-exercise-terminal = Končno stanje nima akcij: vprašajte raje po njegovi koristnosti U.
error-exercise-sweep-zero = Prehod 0 je povsod U₀ = 0: vprašajte po prehodu 1 ali poznejšem ali po negibni točki.
error-exercise-sweep-large = Prehod { $sweep } je predaleč: največ { $max }.
error-exercise-work = { $sweeps } prehodov te mreže s { $cells } celicami je preveč dela za eno vprašanje.
error-exercise-decimals = { $n } decimalk je preveč: največ { $max }.
error-exercise-answer = »{ $text }« ni odgovor: vpišite število, na primer 0,75.
error-exercise-solve = Odgovora ni mogoče izračunati: { $error }
error-exercise-other = Te naloge ni mogoče zastaviti: { $error }
error-puzzle-not-converged = S temi parametri koristnosti ne konvergirajo (γ = 1 s pozitivno nagrado za življenje raste čez vse meje), zato ni požrešne poti: uporabite γ < 1.
error-puzzle-no-start = Postavitev nima začetne celice, od koder bi sledili strategiji.
error-puzzle-fixed = Ta uganka ohranja { $name } = { $value }; drsnik kaže { $given }.

## Žogica v lončku (src/ball_in_cup/: physics, primitive, search, task, setup)
error-cup-range = { $label } ({ $name }) mora biti v { $range }, dano je { $value }
error-cup-ball-big = žogica (polmer { $ball } m) mora biti manjša od odprtine lončka (notranja polovična širina { $opening } m)
error-cup-string-short = vrvica ({ $length } m) mora biti daljša od globine lončka s steno in premera žogice ({ $needed } m), da žogica visi prosto pod lončkom
error-cup-too-many-steps = poskus dolžine { $duration } s s korakom { $step } s ima več kot { $max } korakov
error-cup-name-gravity = težni pospešek g
error-cup-name-string-length = dolžina vrvice L
error-cup-name-ball-radius = polmer žogice r_b
error-cup-name-ball-mass = masa žogice m
error-cup-name-cup-inner-radius = odprtina lončka r_in (polovična širina)
error-cup-name-cup-depth = globina lončka H
error-cup-name-cup-wall = debelina stene lončka w
error-cup-name-restitution = koeficient odboja e
error-cup-name-contact-friction = trenje ob stiku μ
error-cup-name-time-step = časovni korak τ_s
error-cup-name-duration = dolžina poskusa T
error-cup-name-max-hand-acceleration = omejitev pospeška roke a_max
error-cup-name-alpha = širina nagrade α
error-cup-name-shaping = utež oblikovanja β
error-primitive-duration = trajanje primitiva τ mora biti v [0,1, 10] s, dano je { $value } s
error-primitive-basis-count = število baznih funkcij na os mora biti v [2, 50], dano je { $value }
error-primitive-start = začetek mora biti končen in znotraj 1000 m, dano je ({ $x }, { $y }) m
error-primitive-theta-length = θ potrebuje { $expected } števil (2 × { $basis } uteži{ $goal }), dano je { $got }
error-primitive-goal-part = { " " }+ 2 koordinati cilja
error-primitive-theta-value = θ[{ $index }] = { $value } ni končno število znotraj ±1e6
error-primitive-length-mismatch = prikaz potrebuje toliko položajev kot časov, dano je { $positions } položajev in { $times } časov
error-primitive-too-few = prikaz potrebuje vsaj 2 vzorca, dano je { $got }
error-primitive-too-many = prikaz ima lahko največ { $max } vzorcev, dano je { $got }
error-primitive-not-finite = vzorec prikaza { $index }: čas in obe koordinati morata biti končni
error-primitive-times = vzorec prikaza { $index }: časi morajo naraščati (t = { $time } s po { $previous } s)
error-primitive-demonstration-length = prikaz traja { $value } s; trajati mora med 0,1 in 10 s
error-primitive-singular = prilagajanje prikaza po metodi najmanjših kvadratov je singularno
error-search-config = nastavitev iskanja { $label } ({ $name }) = { $value } je zunaj obsega
error-search-name-step-size = velikost koraka α
error-search-name-batch = število poskusov m na posodobitev pri REINFORCE
error-search-name-best-rollouts = število najboljših poskusov σ pri PoWER
error-search-perturbations = končne razlike potrebujejo vsaj toliko motenj, kot je parametrov ({ $n }), in največ 1000, dano je { $value }
error-search-exploration = merili raziskovanja morata biti končni in v (0, 1000] m, dano je uteži { $weights } m, cilj { $goal } m
error-search-theta = θ₀ ima { $got } števil, naloga jih potrebuje { $expected }
error-task-params = napačen parameter žogice v lončku: { $error }
error-task-primitive = napačen gibalni primitiv: { $error }
error-setup-json = datoteka s parametri ni veljaven JSON za žogico v lončku: { $error }
error-setup-both = podajte bodisi "primitive" bodisi "demonstration", ne obojega
error-setup-version = datoteka je različica { $version } oblike parametrov; ta RL Lab bere različico { $supported }
error-run-primitive = podaja gibalni primitiv ("primitive"), pogled pa začne s prikazom; ukazna vrstica jo izvede
error-run-theta = podaja θ za začetek ("theta"), pogled pa začne s prilagoditvijo prikaza; ukazna vrstica jo izvede
error-run-learn-goal = uči se tudi cilja ("learn_goal": true), česar pogled ne počne; ukazna vrstica jo izvede
error-run-budget = njeno število poskusov { $budget } ni v [1, { $max }]
