# RL Lab — pogled »Demonstracije«: snemanje in ustvarjanje demonstracij,
# kloniranje vedenja, inverzno spodbujevano učenje. Celice so (vrstica, stolpec),
# šteto od 0, vrstica 0 na vrhu, kot v zapisu datoteke z demonstracijami;
# demos-cell jih piše kot (vrstica, stolpec), stavki jim dodajo »celica« v pravem sklonu.
demos-view-label = Učenje iz demonstracij
demos-loading = Nalagam mrežo …
demos-signed = { $sign }{ $value }
demos-cell = ({ $row }, { $col })
demos-action-up = gor
demos-action-right = desno
demos-action-down = dol
demos-action-left = levo

## Demonstracije
demos-board-title = Demonstracije
demos-board-label = { $name }: prikazane poti in kolikokrat so bile prehojene
demos-goal-pit = Odpri mrežo za inverzno učenje (dve sobi, cilj in jama)
demos-summary = { $count ->
        [one] { $count } demonstracija
        [two] { $count } demonstraciji
        [few] { $count } demonstracije
       *[other] { $count } demonstracij
    }, { $steps ->
        [one] { $steps } korak
        [two] { $steps } koraka
        [few] { $steps } koraki
       *[other] { $steps } korakov
    }; demonstriranih { $seen } od { $open } odprtih celic.
demos-rec-ready-keys = Pritisnite puščično tipko in pokažite pot od začetne celice { $cell } (črtkan okvir).
demos-rec-ready-click = Kliknite odprto celico, da tam začnete pot, nato še sosednje celice, skozi katere gre.
demos-rec-recording = Snemam demonstracijo { $n }: doslej { $steps ->
        [one] { $steps } korak
        [two] { $steps } koraka
        [few] { $steps } koraki
       *[other] { $steps } korakov
    }, agent je na celici { $cell }.
demos-hint-keys = Puščične tipke premikajo agenta — Enter konča pot, kjer je, vračalka razveljavi potezo, Escape zavrže pot. Klik na mrežo premakne začetek.
demos-hint-click = Kliknite sosednje celice, da podaljšate pot (brez šuma); Enter jo konča, vračalka razveljavi potezo. Puščične tipke še vedno snemajo.
demos-cell-wall = Celica { $cell }: zid
demos-cell-terminal = Celica { $cell }: končno stanje, nagrada { $reward }
demos-cell-paths = Celica { $cell }: demonstracije so jo obiskale { $visits ->
        [one] { $visits }-krat
        [two] { $visits }-krat
        [few] { $visits }-krat
       *[other] { $visits }-krat
    }, tu { $steps ->
        [one] { $steps } korak
        [two] { $steps } koraka
        [few] { $steps } koraki
       *[other] { $steps } korakov
    }
demos-pending-line = Pogled Načrtovanje zdaj kaže { $name }.
demos-use-new-layout = Začni znova na novi mreži (izbriše demonstracije)

## Snemanje
demos-record-title = Snemanje
demos-input-label = Demonstriraj s
demos-input-keys = puščičnimi tipkami (klik premakne začetek)
demos-input-click = kliki vzdolž poti (brez šuma)
demos-noise-toggle = Poteze upoštevajo šum mreže (n = { $noise }, { $model })
demos-noise-perpendicular = pravokotno
demos-noise-stay = ostane na mestu
demos-noise-adjacent = sosednje celice
demos-start-row = Začetna vrstica
demos-start-col = Začetni stolpec
demos-end-path = Končaj pot tukaj
demos-undo-move = Razveljavi potezo
demos-discard = Zavrzi pot
demos-remove-last = Odstrani zadnjo demonstracijo
demos-clear = Izbriši vse
demos-step-cap = Omejitev korakov (potez na demonstracijo)
demos-seed = Seme (šum posnetih potez in sprehodov)

## Ustvarjanje
demos-generate-title = Ustvari
demos-expert-label = Strokovnjak
demos-expert-optimal = optimalna strategija (iteracija koristnosti)
demos-expert-lecturer = predavateljeve puščice (pogled Načrtovanje)
demos-expert-random = enakomerno naključna strategija
demos-lecturer-hint = Za demonstracijo lastnih puščic v pogledu Načrtovanje izberite »Vrednotenje strategije: moje puščice« in tam klikajte celice, da obrnete njihove puščice.
demos-epsilon = Šumni strokovnjak: ε (naključna akcija z verjetnostjo ε)
demos-starts = Začetne celice (vrstica,stolpec; vrstica,stolpec — od 0, vrstica 0 na vrhu)
demos-add-start = Dodaj začetno celico
demos-all-starts = Vse odprte celice
demos-episodes = Demonstracij na začetno celico
demos-gen-seed = Seme te serije
demos-generate = Ustvari

## Datoteka in povezava
demos-file-title = Datoteka in povezava
demos-save = Shrani (JSON)
demos-load = Naloži datoteko z demonstracijami
demos-copy-link = Kopiraj povezavo
demos-link-label = Povezava za deljenje
demos-drop-hint = Ali pa datoteko z demonstracijami povlecite na stran. Povezava odpre to mrežo s temi demonstracijami.

## Drugo ob drugem
demos-compare-title = Kloniranje vedenja in inverzno učenje drugo ob drugem
demos-irl-group = Inverzno spodbujevano učenje
demos-walk-group = Zaženi strategiji
demos-method-label = Metoda inverznega učenja
demos-method-maxent = IRL z največjo entropijo (Ziebart in sod. 2008)
demos-method-projection = projekcijska metoda (Abbeel in Ng 2004)
demos-features-label = Značilke φ(s)
demos-features-one-hot = enojne (one-hot): ena utež na celico
demos-features-hand-made = ročno izbrane: končna stanja, razdalje, zidovi, konstanta
demos-irl-step = Korak
demos-irl-run = Do konvergence
demos-irl-stop = Ustavi
demos-irl-reset = Ponastavi
demos-walk = Zaženi klon in π̂ z začetka
demos-stop-walk = Ustavi
demos-speed = Hitrost (korakov na sekundo)
demos-walk-hint = Klik na celico katere koli mreže premakne začetek.
demos-bc-title = Kloniranje vedenja: π_BC(s) = argmax_a N(s, a)
demos-bc-label = { $name }: akcije klona in demonstrirani koraki N(s); šrafirane celice: tu ni demonstracije
demos-bc-legend = Števila: demonstrirani koraki N(s). Šrafirane celice z »?«: tu ni demonstracije — klon tam nima akcije.
demos-plan-title = Inverzno učenje: π̂ za izpeljano nagrado R̂
demos-plan-label = { $name }: izpeljana nagrada R̂ (normirana) in strategija π̂, ki jo zanjo najde iteracija koristnosti
demos-plan-empty = Naredite korak ali zaženite inverzno učenje, da izpeljete nagrado: tu se pojavijo puščice π̂.
demos-truth-title = Resnica: π* za nagrado R mreže
demos-truth-label = { $name }: nagrada R mreže (normirana) in optimalna strategija π*
demos-identifiable = Nagrada je določljiva le do premika in merila natančno (celo R = 0 naredi vsako strategijo optimalno), zato obe karti kažeta (R − min) / (max − min): primerjajte, kje je nagrada visoka, ne njenih števil.
demos-cell-bc = Celica { $cell }: { $steps ->
        [one] { $steps } demonstriran korak
        [two] { $steps } demonstrirana koraka
        [few] { $steps } demonstrirani koraki
       *[other] { $steps } demonstriranih korakov
    }; klon gre { $action }
demos-cell-unseen = Celica { $cell }: tu ni demonstracije
demos-cell-value = Celica { $cell }: { $what } { $value }
demos-cell-value-arrow = Celica { $cell }: { $what } { $value }, strategija gre { $action }
demos-what-reward-inferred = R̂ (normirana)
demos-what-reward-true = R (normirana)
demos-what-expert = μ̃
demos-what-learner = μ
demos-what-difference = μ̃ − μ

## Sprehodi
demos-walk-clone-moving = Klon: korak { $steps }, na celici { $cell } …
demos-walk-clone-terminal = Klon je dosegel končno stanje { $reward } na celici { $cell } po { $steps ->
        [one] { $steps } koraku
        [two] { $steps } korakih
        [few] { $steps } korakih
       *[other] { $steps } korakih
    }.
demos-walk-clone-lost = Klon se je izgubil na celici { $cell } po { $steps ->
        [one] { $steps } koraku
        [two] { $steps } korakih
        [few] { $steps } korakih
       *[other] { $steps } korakih
    }: tu ni demonstracije.
demos-walk-clone-cap = Klon je bil po { $steps } korakih še na poti (omejitev korakov).
demos-walk-planned-moving = π̂: korak { $steps }, na celici { $cell } …
demos-walk-planned-terminal = π̂ je dosegla končno stanje { $reward } na celici { $cell } po { $steps ->
        [one] { $steps } koraku
        [two] { $steps } korakih
        [few] { $steps } korakih
       *[other] { $steps } korakih
    }.
demos-walk-planned-lost = π̂ na celici { $cell } po { $steps } korakih nima akcije.
demos-walk-planned-cap = π̂ je bila po { $steps } korakih še na poti (omejitev korakov).
demos-walk-no-demos = Najprej posnemite ali ustvarite demonstracije: klon nima česa posnemati.

## Inverzno učenje
demos-irl-idle = { $method }: Korak naredi eno iteracijo, Do konvergence teče do konca.
demos-irl-status-maxent = { $method }, iteracija { $n }: povprečni logaritem verjetja demonstriranih akcij { $loglik }, ciljna funkcija ℓ(θ) = { $objective }, ‖∇ℓ‖∞ = { $residual } — { $progress }
demos-irl-status-projection = { $method }, iteracija { $n }: ‖f̃ − μ̄‖₂ = { $objective }, strategija te iteracije sama { $residual } — { $progress }
demos-irl-progress-running = teče …
demos-irl-progress-paused = še ni konvergiralo
demos-irl-progress-converged = konvergiralo
demos-irl-progress-cap = ustavljeno pri omejitvi iteracij
demos-irl-progress-stalled = noben korak ga ne izboljša več
demos-irl-ran = { $n ->
        [one] { $n } iteracija
        [two] { $n } iteraciji
        [few] { $n } iteracije
       *[other] { $n } iteracij
    } v { $ms } ms ({ $work } ms računanja, preostanek risanje med sličicami).
demos-value-compare = Z začetne celice { $cell } pod pravo nagrado: U^π̂ = { $value }, U* = { $optimal } (π̂ izgubi { $regret }).
demos-value-undefined = Z začetne celice { $cell }: π̂ nikoli ne doseže končnega stanja, zato U^π̂ ni definirana; U* = { $optimal }.
demos-value-optimal-only = Z začetne celice { $cell }: U* = { $optimal } pod pravo nagrado. Izpeljite nagrado, da π̂ primerjate z njo.
demos-value-not-converged = Od začetka { $cell }: iteracija vrednosti pri pravi nagradi v { $sweeps } prehodih ni konvergirala, zato ni U*, s katerim bi primerjali (po zadnjem prehodu U = { $value }, še se spreminja). Pri γ = 1 nagrada za bivanje, ki plačuje ostajanje, požene U čez vse meje.
demos-value-diverging = Od začetka { $cell }: pri pravi nagradi vrednosti rastejo čez vse meje (U = { $value } po { $sweeps } prehodih), zato ni U*, s katerim bi primerjali: pri γ = 1 je nagrada za bivanje vredna toliko več, kolikor dlje agent ne konča.
demos-inside-title = Znotraj inverznega učenja: kateri cilj zasleduje strokovnjak?
demos-inside-empty = Naredite korak inverznega učenja, da vidite pogostosti obiskov stanj strokovnjaka in učenca drugo ob drugem.
demos-irl-explain-maxent = IRL z največjo entropijo se vzpenja po svoji ciljni funkciji ℓ(θ) = θ · f̃ − log Z(θ) − (λ/2)‖θ‖², θ ← θ + η ∇ℓ, kjer je ∇ℓ = f̃ − E_πθ[f] − λθ = Σ_s (μ̃(s) − μ(s)) φ(s) − λθ: znižane pogostosti obiskov stanj μ̃ strokovnjaka minus tiste mehko optimalne strategije za R_θ = θ · φ. Kjer je razlika pozitivna, nagrada naraste. ℓ ni logaritem verjetja (pri šumnih premikih je lahko pozitiven); graf kaže povprečni logaritem verjetja demonstriranih akcij pri mehko optimalni strategiji, (1/N) Σ log π_θ(a | s), ki nikoli ni nad 0.
demos-irl-explain-projection = Projekcijska metoda (učenje vajenca) v vsaki iteraciji doda optimalno strategijo za nagrado w · φ z w = f̃ − μ̄ in premakne pričakovane značilke mešanice μ̄ proti strokovnjakovim f̃; ustavi se, ko so znotraj tolerance.
demos-expert-visits = Strokovnjak μ̃(s)
demos-learner-visits = Učenec μ(s)
demos-visits-difference = Razlika μ̃(s) − μ(s)
demos-visits-label = { $name }: { $what }
demos-chart-title-maxent = Povprečni logaritem verjetja demonstriranih akcij (1/N) Σ log π_θ(a | s) (višje je bolje)
demos-chart-title-projection = Razdalja ‖f̃ − μ̄‖₂ (nižje je bolje)
demos-chart-x = iteracija
demos-chart-label = { $title }: { $n ->
        [one] { $n } iteracija
        [two] { $n } iteraciji
        [few] { $n } iteracije
       *[other] { $n } iteracij
    }, zadnja vrednost { $last }

## Obvestila
demos-stored-terminal = Demonstracija { $n } shranjena: končno stanje na celici { $cell } je dosegla po { $steps ->
        [one] { $steps } koraku
        [two] { $steps } korakih
        [few] { $steps } korakih
       *[other] { $steps } korakih
    }.
demos-stored-cap = Demonstracija { $n } shranjena: odrezana pri omejitvi korakov po { $steps } korakih, na celici { $cell }.
demos-stored-ended = Demonstracija { $n } shranjena: { $steps ->
        [one] { $steps } korak
        [two] { $steps } koraka
        [few] { $steps } koraki
       *[other] { $steps } korakov
    }, končana na celici { $cell }.
demos-generated = { $count ->
        [one] Ustvarjena je { $count } demonstracija
        [two] Ustvarjeni sta { $count } demonstraciji
        [few] Ustvarjene so { $count } demonstracije
       *[other] Ustvarjenih je { $count } demonstracij
    } ({ $expert }, ε = { $epsilon }, seme { $seed }); naslednja serija dobi seme { $next }.
demos-loaded = { $count ->
        [one] Naložena je { $count } demonstracija
        [two] Naloženi sta { $count } demonstraciji
        [few] Naložene so { $count } demonstracije
       *[other] Naloženih je { $count } demonstracij
    } iz { $name }.
demos-load-failed = { $name } ni bilo mogoče naložiti: { $error }. Demonstracije so ostale, kot so bile.
demos-read-failed = { $name } ni bilo mogoče prebrati: { $error }
demos-save-failed = Brskalnik je zavrnil prenos.
demos-removed-last = Demonstracija { $n } odstranjena.
demos-cleared = { $count ->
        [one] Izbrisana je { $count } demonstracija
        [two] Izbrisani sta { $count } demonstraciji
        [few] Izbrisane so { $count } demonstracije
       *[other] Izbrisanih je { $count } demonstracij
    }.
demos-link-failed = Ni povezave: { $error }
demos-link-bad = Demonstracij iz povezave ni bilo mogoče prebrati: { $error }. Pogled se je odprl brez njih.
demos-link-loaded = { $count ->
        [one] Iz povezave je odprta { $count } demonstracija
        [two] Iz povezave sta odprti { $count } demonstraciji
        [few] Iz povezave so odprte { $count } demonstracije
       *[other] Iz povezave je odprtih { $count } demonstracij
    }.
demos-layout-kept = Mreža se je spremenila; demonstracije ({ $count }) se ujemajo z njo in so ostale (inverzno učenje začne znova).
demos-layout-pending = Mreža se je v pogledu Načrtovanje spremenila (zdaj { $name }), a demonstracije ({ $count }) se z njo ne ujemajo ({ $error }). Ostanejo na mreži, na kateri so nastale.
demos-no-layout = Mreže še ni.
demos-start-not-open = Celica { $cell } je { $kind }: začetek mora biti odprta celica.
demos-kind-outside = zunaj mreže
demos-kind-wall = zid
demos-kind-terminal = končno stanje
demos-gen-no-starts = Navedite vsaj eno začetno celico.
demos-gen-bad-starts = Začetne celice: »{ $text }« ni celica; pišite jih kot vrstica,stolpec; vrstica,stolpec, npr. 4,0; 2,1 (od 0, vrstica 0 na vrhu).
demos-gen-no-arrows = Predavateljeve puščice pridejo iz pogleda Načrtovanje: tam izberite »Vrednotenje strategije: moje puščice« in jih nastavite s klikom na celice.
demos-gen-arrows-other-layout = Puščice iz pogleda Načrtovanje so za drugo mrežo: najprej začnite znova na mreži iz pogleda Načrtovanje.
demos-rec-err-not-recording = Nobena demonstracija se ne snema: najprej pritisnite puščično tipko.
demos-rec-err-not-adjacent = Celica { $to } ni ob agentu na celici { $from }: kliknite sosednjo odprto celico.
demos-rec-err-full = Shranjenih je že { $max } demonstracij; najprej jih nekaj odstranite.
demos-rec-err-click-while-recording = Najprej končajte demonstracijo (Enter jo konča, kjer je), nato s klikom premaknite začetek.

## Napake v datotekah, povezavah in pri inverznem učenju (trajektorije in koraki šteti od 1)
demos-json-null = null
demos-json-bool = logična vrednost
demos-json-number = število
demos-json-string = niz
demos-json-array = tabela
demos-json-object = objekt
demos-err-not-json = ni JSON: { $message } (vrstica { $line }, stolpec { $column })
demos-err-too-large = datoteka ima { $bytes } bajtov; prebere se jih največ { $max }
demos-err-shape = datoteka mora biti objekt JSON {"{"}"demonstrations": [[…], …]{"}"}: { $detail }
demos-err-not-array = trajektorija { $trajectory }: pričakovana je tabela korakov, najdeno { $found }
demos-err-empty-trajectory = trajektorija { $trajectory } nima koraka: demonstracija potrebuje vsaj en korak (celica, akcija)
demos-err-long-trajectory = trajektorija { $trajectory } ima { $steps } korakov; dovoljenih je največ { $max }
demos-err-too-many-trajectories = { $count } trajektorij; dovoljenih je največ { $max }
demos-err-too-many-steps = skupaj { $count } korakov; dovoljenih je največ { $max }
demos-err-step = trajektorija { $trajectory }, korak { $step }: { $problem }
demos-err-empty = ni demonstracij: potrebna je vsaj ena trajektorija
demos-step-not-object = pričakovan je objekt {"{"}"row": r, "col": c, "action": "up"{"}"}, najdeno { $found }
demos-step-missing = `{ $field }` manjka
demos-step-bad-index = `{ $field }` je { $value }: pričakovano je celo število ≥ 0
demos-step-unknown-action = neznana akcija { $value }: pričakovano je "up", "right", "down" ali "left"
demos-step-unknown-key = neznan ključ `{ $key }`: korak ima `row`, `col` in `action`
demos-step-end-not-last = korak brez akcije konča trajektorijo, zato mora biti zadnji
demos-step-outside = celica { $cell } je zunaj mreže { $rows } × { $cols }
demos-step-wall = celica { $cell } je zid
demos-step-terminal-action = celica { $cell } je končno stanje: konča trajektorijo in nima akcije (izpustite `action`)
demos-step-unreachable = poteza { $action } iz celice { $from } ne more doseči celice { $to } (P = 0 na tej mreži)
demos-link-err-too-long = demonstracije potrebujejo { $chars } znakov; povezava jih nosi največ { $max }: raje jih shranite v datoteko
demos-link-err-bad = trajektorija { $trajectory }, znak { $at }: { $problem }
demos-link-err-not-neighbour = trajektorija { $trajectory } gre iz celice { $from } v celico { $to }, ki ni sosednja celica
demos-link-problem-start = pričakovana je začetna celica kot VRSTICA.STOLPEC-
demos-link-problem-action = pričakovana je akcija U, R, D ali L
demos-link-problem-no-step = trajektorija nima koraka
demos-link-problem-off-grid = trajektorija zapusti mrežo
demos-link-problem-too-long = trajektorija je predolga
demos-link-problem-too-many-steps = skupaj preveč korakov
demos-irl-err-no-demos = Inverzno učenje potrebuje demonstracije: najprej jih posnemite ali ustvarite.
demos-irl-err-table = obzorje H = { $horizon } × { $open } odprtih celic × 4 akcije je { $entries } vnosov strategije, preveč za MaxEnt: uporabite krajše demonstracije
demos-irl-err-reward-range = izpeljana nagrada { $value } na celici { $cell } je zunaj dovoljenega obsega
