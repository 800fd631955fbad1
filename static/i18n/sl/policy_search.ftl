# RL Lab — pogled Iskanje strategije: žogica v lonček, gibalni primitivi, PoWER in končne razlike, učenje s kazanjem.
ps-view = Iskanje strategije: žogica v lonček

## The learners
ps-method-power = PoWER
ps-method-fd = končne razlike
ps-method-reinforce = REINFORCE

## Settings
ps-field-budget = Število poskusov
ps-field-sigma = Raziskovanje: σ uteži (m)
ps-field-power-best = PoWER: število najboljših poskusov σ
ps-field-fd-step = Končne razlike: velikost koraka α
ps-field-fd-p = Končne razlike: motenj p na posodobitev
ps-field-rf-step = REINFORCE: velikost koraka α
ps-field-rf-batch = REINFORCE: poskusov m na posodobitev
ps-field-basis = Baznih funkcij K na os
ps-field-alpha = Širina nagrade α (m⁻²)
ps-field-shaping = Utež oblikovanja β (0 = nagrada iz zapiskov)
ps-field-gravity = Težni pospešek g (m/s²)
ps-field-string = Dolžina vrvice L (m)
ps-field-ball-radius = Polmer žogice r_b (m)
ps-field-ball-mass = Masa žogice m (kg)
ps-field-cup = Odprtina lončka r_in (m, polovična širina)
ps-field-cup-depth = Globina lončka H (m)
ps-field-cup-wall = Debelina stene lončka w (m)
ps-field-restitution = Koeficient odboja e (0–1)
ps-field-friction = Trenje ob stiku μ (0–1)
ps-field-accel = Omejitev pospeška roke a_max (m/s²)
ps-field-time-step = Časovni korak τ_s (s)
ps-field-duration = Dolžina poskusa T (s)
ps-range-open = ({ $min }{ $unit }, { $max }{ $unit }]
ps-range-closed = [{ $min }{ $unit }, { $max }{ $unit }]
ps-refused = { $label } = { $value }{ $unit } ni sprejeto: vrednost mora biti v { $range }. Ostaja { $kept }{ $unit }.
ps-refused-string-short = { $label } = { $value }{ $unit } ni sprejeto: vrvica mora biti daljša od globine lončka in premera žogice ({ $needed }{ $unit }), da žogica visi prosto pod lončkom. Ostaja { $kept }{ $unit }.
ps-refused-ball-big = { $label } = { $value }{ $unit } ni sprejeto: odprtina mora biti širša od žogice (polmer { $ball }{ $unit }). Ostaja { $kept }{ $unit }.
ps-refused-perturbations = { $label } = { $value }{ $unit } ni sprejeto: končne razlike potrebujejo vsaj toliko motenj, kot je parametrov (n = { $n }), in največ 1000. Ostaja { $kept }{ $unit }.
ps-refused-reason = { $label } = { $value }{ $unit } ni sprejeto: { $reason }. Ostaja { $kept }{ $unit }.
ps-p-follows-n = Z novim K je p spet enak številu parametrov (p = n = { $n }).
ps-need-a-learner = Sodelovati mora vsaj en učenec.
ps-search-failed = S temi nastavitvami učencev ni mogoče pripraviti: { $reason }.
ps-budget-used = Vsi učenci so porabili svojih { $budget ->
        [one] { $budget } poskus
        [two] { $budget } poskusa
        [few] { $budget } poskuse
       *[other] { $budget } poskusov
    }: povečajte število poskusov ali pritisnite Ponastavi.

## Teach-in
ps-teach-click = Za učenje zamaha držite gumb miške (ali prst) na odru in vlecite: lonček sledi. Spustite, ko končate.
ps-teach-cancelled = Vlečenje je bilo prekinjeno; začetna strategija ostaja, kakršna je bila.
ps-teach-too-short = Prikaz je trajal { $tau } s; trajati mora vsaj 0,1 s. Začetna strategija ostaja, kakršna je bila.
ps-teach-too-long = Prikaz je trajal { $tau } s; trajati sme največ 10 s. Začetna strategija ostaja, kakršna je bila.
ps-teach-failed = Prikaza ni bilo mogoče prilagoditi: { $reason }. Začetna strategija ostaja, kakršna je bila.
ps-defaults-failed = Privzete nastavitve se ne ujemajo s trenutnim prikazom: { $reason }. Nastavitve ostajajo, kakršne so bile.
ps-taught = Vaš prikaz ({ $tau } s, { $samples ->
        [one] { $samples } vzorec
        [two] { $samples } vzorca
        [few] { $samples } vzorci
       *[other] { $samples } vzorcev
    }) je prilagojen s K = { $k } baznimi funkcijami na os in je zdaj začetna strategija θ₀. Pritisnite Uči.
ps-start-builtin = Začetna strategija θ₀: vgrajeni prikaz ({ $tau } s), prilagojen s K = { $k } baznimi funkcijami na os; poskus traja { $duration } s; J(θ₀) = { $j }.
ps-start-taught = Začetna strategija θ₀: vaš prikaz ({ $tau } s, { $samples ->
        [one] { $samples } vzorec
        [two] { $samples } vzorca
        [few] { $samples } vzorci
       *[other] { $samples } vzorcev
    }), prilagojen s K = { $k } baznimi funkcijami na os; poskus traja { $duration } s; J(θ₀) = { $j }.

## The stage
ps-point = ({ $x }; { $y }) m
ps-string-taut = vrvica napeta
ps-string-slack = vrvica ohlapna
ps-ball-inside = žogica je v lončku
ps-ball-missed = žogica je zgrešila lonček
ps-ball-flying = žogica še ni padla skozi ravnino roba
ps-outcome-caught = Ujeta ob t_c = { $tc } s.
ps-outcome-missed = Zgrešena: ob t_c = { $tc } s je žogica prečkala ravnino roba { $cm } cm od njegove sredine.
ps-outcome-none = Žogica nikoli ne pade skozi ravnino roba.
ps-stage = Animacija žogice v lonček, { $what }: t = { $t } s od { $duration } s; lonček v { $cup }, žogica v { $ball }; { $string }; { $state }. { $outcome }
ps-stage-drag = Učenje s kazanjem: t = { $t } s; lonček v { $cup }, žogica v { $ball }; { $string }.
ps-shown-builtin = začetna strategija (vgrajeni prikaz, J = { $j })
ps-shown-taught = začetna strategija (vaš prikaz, J = { $j })
ps-shown-none = začetna strategija ({ $method } še nima poskusov, J = { $j })
ps-shown-best = najboljši poskus učenca { $method } (poskus { $k }, J = { $j })
ps-shown-latest = zadnji poskus učenca { $method } (poskus { $k }, J = { $j })
ps-shown-rollout = poskus { $k } učenca { $method } (J = { $j })

## Status
ps-status-idle = Pritisnite Uči: učenci drug ob drugem izboljšujejo začetno strategijo, z istim θ₀ in semenom { $seed }.
ps-status-training = Učenje … { $n } od { $budget ->
        [one] { $budget } poskusa
       *[other] { $budget } poskusov
    } na učenca (seme { $seed }).
ps-status-stopped = Ustavljeno: { $n } od { $budget ->
        [one] { $budget } poskusa
       *[other] { $budget } poskusov
    } na učenca (seme { $seed }); Uči nadaljuje.
ps-status-done = Končano: { $n ->
        [one] { $n } poskus
        [two] { $n } poskusa
        [few] { $n } poskusi
       *[other] { $n } poskusov
    } na učenca (seme { $seed }).
ps-run-catch = prvi ulov v poskusu { $k }
ps-run-no-catch = še brez ulova
ps-run-line = { $n } od { $budget ->
        [one] { $budget } poskusa
       *[other] { $budget } poskusov
    }, posodobitev: { $updates }; najboljša celotna nagrada { $best }; { $catch }.
ps-curves-empty = Celotna nagrada na poskus: učenja še ni bilo.
ps-curves = Celotna nagrada na poskus, { $count ->
        [one] en učenec
        [two] dva učenca
        [few] { $count } učenci
       *[other] { $count } učencev
    }: { $a } { $b } { $c }
ps-update-none = { $method } še ni posodobil strategije.
ps-update-power = Posodobitev { $update } učenca { $method } je utežila doslej najboljše poskuse (σ = { $count }); ujetih: { $caught }; celotne nagrade od { $lo } do { $hi }.
ps-update-fd = Posodobitev { $update } učenca { $method } je uporabila { $count ->
        [one] { $count } poskus
        [two] { $count } poskusa
        [few] { $count } poskuse
       *[other] { $count } poskusov
    } (θᵢ in njegove motnje); ujetih: { $caught }; celotne nagrade od { $lo } do { $hi }.
ps-update-reinforce = Posodobitev { $update } učenca { $method } je uporabila paket (število poskusov: { $count }); ujetih: { $caught }; celotne nagrade od { $lo } do { $hi }.

## The reward formula
ps-formula = r(t_c = { $t } s) = exp(−{ $alpha }·({ $xc } − { $xb })² − { $alpha }·({ $yc } − { $yb })²) = { $r }
ps-formula-negative = (−{ $v })
ps-formula-none = r = 0: žogica nikoli ni padla skozi ravnino roba.
ps-formula-caught = Ujeta: žogica je padla { $cm } cm od sredine roba, znotraj odprtine (|x_b − x_c| < r_in = { $rin } cm).
ps-formula-missed = Zgrešena: žogica je padla { $cm } cm od sredine roba, zunaj odprtine (r_in = { $rin } cm).
ps-formula-never = Brez prečkanja ni nagrade: r(t) iz zapiskov je 0, razen ko žogica prečka rob navzdol (odprtina je ± { $rin } cm).

## The stage and its controls
ps-teach-hint = Naučite zamah: z miško ali prstom vlecite lonček po odru — žogica med gibanjem niha na vrvici — in spustite. Vaše gibanje, prilagojeno s K baznimi funkcijami na os, postane začetna strategija θ₀. Pri manjši hitrosti kažete v počasnem posnetku.
ps-canvas-time = t = { $t } s
ps-canvas-teaching = Učenje s kazanjem: vaše vlečenje se snema
ps-canvas-cm = { $cm } cm
ps-canvas-scale = 10 cm
ps-banner-teaching = Zamahnite žogico gor in čez lonček, nato spustite
ps-banner-caught = Ujeta!
ps-banner-missed = Zgrešena za { $cm } cm
ps-banner-never = Brez prečkanja: r = 0
ps-banner-hint = Vlecite lonček, da naučite zamah, ali pritisnite Predvajaj
ps-play = Predvajaj
ps-pause = Premor
ps-restart = Od začetka
ps-seek-crossing = Na t_c
ps-speed = Hitrost
ps-speed-real = v realnem času (1×)
ps-speed-slow = počasi { $v }×
ps-speed-fast = hitro { $v }×
ps-show = Prikazani poskus
ps-show-start = začetna strategija θ₀
ps-show-best = najboljši poskus
ps-show-latest = zadnji poskus
ps-show-rollout = poskus številka …
ps-show-learner = učenca
ps-show-index = Številka poskusa (0 = θ₀)
ps-time = Čas t (s)
ps-use-builtin = Uporabi vgrajeni prikaz
ps-formula-heading = Nagrada ob t_c
ps-formula-general = r(t_c) = exp(−α(x_c − x_b)² − α(y_c − y_b)²) v trenutku t_c, ko žogica navzdol prečka ravnino roba; sicer r = 0. (x_c, y_c) je sredina roba, (x_b, y_b) žogica.

## Settings
ps-settings = Nastavitve
ps-settings-learners = Nastavitve učencev
ps-settings-task = Naloga
ps-settings-hint = Nova nastavitev velja za naslednje učenje: Uči ga začne znova (število poskusov učenje le podaljša). Nov prikaz nastavi dolžino poskusa T na svojo dolžino in še 0,4 s.
ps-default-settings = Privzete nastavitve
ps-files = Učenje kot datoteka
ps-download-run = Prenesi učenje (JSON)
ps-load-run = Naloži učenje
ps-files-hint = Datoteka vsebuje vse, kar določa učenje: nalogo s τ_s in T, prikaz (vaš ali vgrajeni), K, učence, njihove nastavitve in seme. rl-lab ball-in-cup train --learner power --params DATOTEKA --format json ponovi učenje PoWER in izpiše enake celotne nagrade.
ps-file-failed = { $name }: { $reason }
ps-load-failed = Datoteka { $name } ni bila naložena: { $reason }. Pogled ostaja, kakršen je bil.
ps-loaded-builtin = Naloženo učenje { $name }: vgrajeni prikaz, seme { $seed }, poskus traja { $duration } s. Pritisnite Uči, da ga ponovite.
ps-loaded-taught = Naloženo učenje { $name }: njegov prikaz ({ $tau } s), seme { $seed }, poskus traja { $duration } s. Pritisnite Uči, da ga ponovite.

## The learners
ps-learners = Učenci
ps-learners-legend = Drug ob drugem, isti θ₀ in seme
ps-seed = Seme
ps-pace = Tempo
ps-pace-fastest = čim hitreje
ps-pace-rate = { $n } poskusov/s na učenca
ps-train = Uči
ps-stop = Ustavi
ps-step-rollout = En poskus
ps-step-update = Ena posodobitev
ps-reset = Ponastavi
ps-stale = To učenje je potekalo z drugimi nastavitvami, drugo začetno strategijo ali drugimi učenci; Uči začne novo.
ps-progress = Poskusi: { $method }
ps-chart-title = Celotna nagrada J na poskus
ps-chart-x = poskus
ps-chart-y = celotna nagrada J
ps-chart-best = (najboljši doslej)
ps-chart-catch = { $method }: prvi ulov, poskus { $k }
ps-chart-hint = Vsaka oznaka je celotna nagrada enega poskusa (PoWER ●, končne razlike ▲, REINFORCE ×); črta je doslej najboljši; navpična črtkana črta označi prvi ulov učenca. Končne razlike za vsak gradient porabijo 1 + p poskusov: θᵢ in njegovih p motenj; PoWER posodobi θ po vsakem poskusu iz σ doslej najboljših.
ps-update-heading = Poskusi ene posodobitve
ps-update-learner = Učenec
ps-update-empty = Posodobitve še ni: pritisnite Ena posodobitev ali Uči.
ps-update-hint = Pot žogice vsakega poskusa do t_c, bledo, najboljša krepko; zelen krog, kjer je žogica padla v lonček, rdeč križ, kjer je zgrešila, in lonček v tistem trenutku.
ps-primitive-heading = Gibalni primitiv
ps-primitive-basis = { $k } baznih funkcij φᵢ(t) na os (τ = { $tau } s)
ps-primitive-path = Pot roke: oblikuje jo f = Σᵢ φᵢ wᵢ
ps-primitive-t = t (s)
ps-primitive-label = Gibalni primitiv: { $k } baznih funkcij na os skozi čas in pot roke x(t), y(t) za { $what }, za θ₀ in za prikaz.
ps-primitive-legend = Spodaj: x(t) roke modro in y(t) oranžno (m) za prikazani poskus (polna črta) in za θ₀ (črtkano); vzorci prikaza kot sive pike; t_c kot zelena pikčasta črta.
ps-primitive-hint = τ² ÿ = α_z(β_z(g − y) − τẏ) + f(x) za vsako os; faza x = exp(−α_x t/τ) teče od 1 do 0,01; uteži wᵢ so parametri strategije θ, zato učenje preoblikuje pot, začetek in cilj pa ostaneta.

# Errors (moved from errors.ftl: only this view makes them).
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
error-primitive-too-many-steps = prilagajanje prikaza dolžine { $duration } s s korakom { $step } s ima več kot { $max } korakov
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
