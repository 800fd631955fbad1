# RL Lab — pogled Globoko spodbujevano učenje: DQN s pomnilnikom izkušenj in REINFORCE z mrežo.
deep-view-label = Globoko spodbujevano učenje

## Naloge in učenci
deep-task = Naloga
deep-task-cartpole = Voziček z drogom (4 spremenljivke)
deep-task-gridworld = Mrežni svet (iz Načrtovanja)
deep-task-catch = Lovljenje (Catch, 10 × 5)
deep-method = Učenec
deep-method-dqn = DQN (ponavljanje izkušenj)
deep-method-reinforce = REINFORCE (strategija v mreži)
deep-method-not-offered = REINFORCE je na voljo za voziček z drogom in lovljenje; mrežni svet se uči z DQN.
deep-features = Vhodne značilke φ(s)
deep-features-one-hot = ena vroča (vhod na celico)
deep-features-coordinates = koordinate (vrstica, stolpec)
deep-random-start = Epizode se začnejo v naključni prosti celici

## Nastavitve
deep-settings = Nastavitve
deep-seed = Seme
deep-limit = Največ epizod
deep-limit-zero = Največje število epizod mora biti vsaj 1.
deep-stop-when-balanced = Ustavi, ko drži ravnotežje (povprečna dolžina ≥ 475, preverjeno vsakih 10 epizod)
deep-stop-when-solved = Ustavi, ko je rešeno (ujetih ≥ 90 % žog, preverjeno vsakih 10 epizod)
deep-hyper = Hiperparametri: { $method }
deep-architecture = { $layers ->
    [0] Brez skritega sloja: linearna mreža.
    [one] En skriti sloj z { $units } enotami.
    [two] Dva skrita sloja po { $units } enot.
    [few] { $layers } skriti sloji po { $units } enot.
   *[other] { $layers } skritih slojev po { $units } enot.
}
deep-field-hidden-layers = Skriti sloji
deep-field-hidden-units = Enot v skritem sloju
deep-field-learning-rate = Stopnja učenja α (Adam)
deep-field-discount = Faktor zniževanja γ
deep-field-batch-size = Velikost mini paketa B
deep-field-replay-capacity = Zmogljivost pomnilnika N
deep-field-learning-starts = Učenje se začne pri |D| =
deep-field-target-sync = Ciljna mreža se osveži vsakih C gradientnih korakov
deep-field-epsilon-end = Končni ε
deep-field-epsilon-steps = ε pada toliko korakov
deep-field-episodes-per-update = Epizod na posodobitev
deep-field-baseline-rate = Stopnja učenja osnovnice
deep-double = Dvojni DQN (double DQN)
deep-huber = Huberjeva izguba (sicer kvadratna napaka)
deep-baseline = Naučena osnovnica V(s)
deep-standardise = Standardiziraj prednosti
deep-epsilon-note = ε pada linearno od { $start } do { $end } v prvih { $steps } korakih; nato ostane { $end }.
deep-settings-stale = Nastavitve so se spremenile: Uči začne nov tek.
deep-reset-settings = Privzete nastavitve
deep-setting-out-of-range = { $name }: { $value } je zunaj obsega; biti mora v { $range }. Ostane prejšnja vrednost.
deep-setting-refused = Teh nastavitev ni mogoče uporabiti: { $reason }
deep-replay-too-big = Pomnilnik z { $capacity } stanji po { $inputs } vhodov je prevelik za stran: s temi vhodi največ { $max } (ali uporabi koordinate).

## Učenje
deep-run = Učenje
deep-train = Uči
deep-stop = Ustavi
deep-reset = Ponastavi
deep-speed = Hitrost
deep-speed-max = čim hitreje
deep-speed-steps = { $steps } korakov na sekundo
deep-progress = Napredek učenja (epizode)
deep-status-idle = Še ni naučeno: pritisni Uči.
deep-status-training = Učim … { $episodes ->
    [one] { $episodes } epizoda
    [two] { $episodes } epizodi
    [few] { $episodes } epizode
   *[other] { $episodes } epizod
}, { $steps } korakov, { $seconds } s
deep-status-checking = Preverjam požrešno strategijo po { $episodes } epizodah: odigranih { $done } od { $total } ocenjevalnih epizod
deep-status-stopped = Ustavljeno po { $episodes } epizodah ({ $steps } korakov): Uči nadaljuje.
deep-status-balanced = Ravnotežje: povprečna dolžina požrešne strategije v { $evaluated } ovrednotenjskih epizodah je { $mean } (cilj { $goal }) po { $episodes } epizodah ({ $steps } korakov) v { $seconds } s.
deep-status-solved = Rešeno: požrešna strategija je ujela { $rate } % od { $evaluated } žog (cilj { $goal } %) po { $episodes } epizodah ({ $steps } korakov) v { $seconds } s.
deep-status-done = Končano: { $episodes } epizod ({ $steps } korakov).
deep-status-limit = V { $episodes } epizodah ni rešeno.
deep-status-limit-best-cartpole = V { $episodes } epizodah ni ravnotežja. Obdržana je najboljša preverjena mreža, iz epizode { $episode }: povprečna dolžina { $mean } v { $evaluated } ovrednotenjskih epizodah (cilj { $goal }); poznejše so bile slabše.
deep-status-limit-best-catch = V { $episodes } epizodah ni rešeno. Obdržana je najboljša preverjena mreža, iz epizode { $episode }: ujetih { $rate } % v { $evaluated } igrah (cilj { $goal } %); poznejše so bile slabše.
deep-check-cartpole = Zadnje preverjanje po { $episode } epizodah: povprečna dolžina { $mean } v { $evaluated } ocenjevalnih epizodah (cilj 475).
deep-check-catch = Zadnje preverjanje po { $episode } epizodah: ujetih { $rate } % žog v { $evaluated } igrah (cilj 90 %).
deep-imported-network = Mreža naložena iz { $file }.

## Požrešni agent
deep-watch-heading = Požrešni agent
deep-grid-heading = Q mreže in požrešni agent
deep-watch = Opazuj požrešnega agenta
deep-stop-watching = Nehaj opazovati
deep-watch-note = Opazovanje igra požrešno strategijo mreže, kakršna je zdaj; med učenjem se izboljšuje.
deep-watch-hint = Pritisni »Opazuj požrešnega agenta«
deep-watch-hint-idle = Najprej uči, nato opazuj požrešnega agenta.
deep-watch-status = Epizoda { $episode }: { $steps } korakov, nagrada { $reward }
deep-action-left = potisk levo
deep-action-right = potisk desno
deep-cart-caption = Požrešni agent, epizoda { $episode }
deep-cart-caption-idle = Požrešni agent
deep-cart-banner-fell = Drog je padel po { $steps } korakih
deep-cart-banner-balanced = Ravnotežje vseh { $steps } korakov!
deep-cart-label = Voziček z drogom požrešnega agenta: korak { $steps }, θ = { $theta }°, x = { $x } m
deep-catch-left = levo
deep-catch-stay = ostani
deep-catch-right = desno
deep-catch-label = Zaslon igre: žoga v vrstici { $row }, stolpcu { $col }, lopar v stolpcu { $paddle }; mreža izbere { $action } ({ $values })
deep-catch-q-title = Q(s, a) tega zaslona
deep-catch-pi-title = π(a|s) tega zaslona
deep-grid-up = gor
deep-grid-right = desno
deep-grid-down = dol
deep-grid-left = levo
deep-grid-label = Q mreže na { $layout } s požrešnim agentom

## Naučeni Q
deep-q-heading = Naučeni Q pri x = ẋ = 0
deep-pi-heading = Naučena strategija pri x = ẋ = 0
deep-phase-greedy-title = Požrešna akcija (← modra, → oranžna)
deep-phase-max-title = max Q(s, a)
deep-phase-pi-title = π(potisk desno | s)
deep-axis-theta = kot droga θ (°)
deep-axis-theta-dot = dθ/dt (rad/s)
deep-phase-label-idle = Naučeni Q po kotu in kotni hitrosti droga: še ni naučeno
deep-phase-label = Požrešna akcija in max Q po θ in θ̇ pri x = ẋ = 0: potisk desno v { $right } % celic; max Q od { $lo } do { $hi }
deep-phase-label-pi = π(potisk desno) po θ in θ̇ pri x = ẋ = 0: nad polovico v { $right } % celic
deep-truth-heading = Tabelarični odgovor: iteracija koristnosti
deep-truth-label = Q iteracije koristnosti na { $layout }
deep-truth-note = Q* iz iteracije koristnosti na pravem modelu, isti trikotniki kot v pogledih Načrtovanje in Učenje.
deep-imported-heading = Tabela Q iz { $file }
deep-imported-label = Tabela Q iz { $file }
deep-disagree = { $cells ->
    [0] Požrešne akcije se ujemajo v vseh celicah.
    [one] Požrešne akcije se razlikujejo v { $cells } celici.
    [two] Požrešne akcije se razlikujejo v { $cells } celicah.
    [few] Požrešne akcije se razlikujejo v { $cells } celicah.
   *[other] Požrešne akcije se razlikujejo v { $cells } celicah.
}
deep-clear-q = Spet primerjaj z iteracijo koristnosti
deep-catch-policy-heading = Požrešna poteza za vsak zaslon
deep-catch-policy-caption = Žoga v vrstici { $row }: požrešna poteza za vsak stolpec loparja (vrstice) in žoge (stolpci)
deep-catch-paddle-ball = lopar \ žoga
deep-catch-policy-note = ← levo, • ostani, → desno: argmax po a od Q(s, a); uokvirjene celice imajo žogo nad loparjem.
deep-catch-policy-note-pi = ← levo, • ostani, → desno: najverjetnejša poteza π(a|s); uokvirjene celice imajo žogo nad loparjem.

## Krivulje učenja
deep-charts-heading = Krivulje učenja
deep-chart-episode = epizoda
deep-chart-return = Celotna nagrada na epizodo (drseče povprečje { $window })
deep-chart-loss = Povprečna izguba na epizodo
deep-chart-value = Povprečni max Q(s, a) na epizodo
deep-chart-value-baseline = Povprečni V(s) osnovnice na epizodo
deep-chart-epsilon = ε na epizodo
deep-chart-aria = { $title }: { $episodes } epizod, zadnja vrednost { $last }; označenih { $syncs } osvežitev ciljne mreže
deep-syncs-note = Vijolične oznake na dnu vsakega grafa (v legendi »osvežitev ciljne mreže«) so epizode, v katerih se je ciljna mreža osvežila (θ⁻ ← θ).
deep-chart-sync-legend = osvežitev ciljne mreže
deep-empty-replay = Uči, da se spomin ponavljanja napolni: tu se pokažejo shranjena stanja.
deep-empty-td = Uči: tu se pokažejo napake TD zadnjega mini paketa.
deep-empty-q = Uči, da tu vidiš naučeni Q.
deep-empty-pi = Uči, da tu vidiš naučeno strategijo.

## Pomnilnik izkušenj
deep-replay-heading = Pomnilnik izkušenj D
deep-replay-count = D hrani { $len } od N = { $capacity } prehodov. Zadnji mini paket jih je ponovil { $batch }: izguba { $loss }, ‖∇‖ = { $norm }, po { $gradient_steps } gradientnih korakih.
deep-replay-count-early = D hrani { $len } od N = { $capacity } prehodov; učenje se začne pri { $starts }.
deep-replay-scatter-title = Shranjena stanja (θ, θ̇)
deep-scatter-left = potisk levo
deep-scatter-right = potisk desno
deep-scatter-batch = zadnji mini paket
deep-replay-scatter-label = Shranjena stanja (θ, θ̇) { $shown } od { $len } prehodov, potisk levo kot modri krogi, potisk desno kot oranžni trikotniki; { $batch } stanj zadnjega mini paketa obkroženih s črno
deep-replay-heat-title-grid = Shranjena stanja po celicah (uokvirjene: v zadnjem mini paketu)
deep-replay-heat-title-catch = Prižgane točke shranjenih zaslonov (uokvirjene: v zadnjem mini paketu)
deep-replay-heat-label = Kje je { $len } shranjenih stanj, temnejše za več; največ v vrstici { $row }, stolpcu { $col }; celice zadnjega mini paketa oranžno uokvirjene
deep-replay-empty = Pomnilnik je prazen: pritisni Uči.
deep-td-title = Napake TD δ = y − Q zadnjega mini paketa
deep-td-axis = δ
deep-td-label = Histogram { $count } napak TD δ = y − Q zadnjega mini paketa, od { $lo } do { $hi }
deep-td-empty = Noben mini paket še ni bil ponovljen.
deep-replay-none = REINFORCE nima pomnilnika izkušenj: uči se iz vsake cele epizode, ki jo je pravkar odigral, nato jo pozabi.
deep-replay-note = Vsak korak se shrani v D (ko je poln, se prepiše najstarejši); vsak gradientni korak se uči iz naključnega mini paketa s ciljem y = r, ko je s′ končno stanje, sicer y = r + γ max Q(s′, a′; θ⁻), zato se zaporedni, povezani koraki ne učijo drug za drugim.
deep-replay-note-double = Vsak korak se shrani v D (ko je poln, se prepiše najstarejši); vsak gradientni korak se uči iz naključnega mini paketa s ciljem dvojnega DQN: y = r, ko je s′ končno stanje, sicer y = r + γ Q(s′, argmax Q(s′, a′; θ); θ⁻) (sprotna mreža izbere a′, ciljna ga ovrednoti), zato se zaporedni, povezani koraki ne učijo drug za drugim.

## Mreža
deep-network-heading = Nevronska mreža
deep-network-empty = Mreža: še ni naučena
deep-network-label = Sloji { $sizes }, vsaka črta je utež, osenčena po |W|: najtemnejše črte so največje uteži
deep-net-inputs = { $count } vhodov
deep-net-hidden = { $count } { $activation }
deep-net-q-outputs = { $count } vrednosti Q
deep-net-pi-outputs = { $count } logitov akcij
deep-network-layer = Sloj { $layer }: { $inputs } → { $outputs } ({ $activation }), povprečna |W| = { $mean }, največja |W| = { $max }
deep-network-shown = (narisanih { $shown } največjih od { $total } uteži)
deep-download-network = Prenesi mrežo (JSON)
deep-load-network = Naloži datoteko z mrežo
deep-download-q = Prenesi tabelo Q (JSON)
deep-load-q = Naloži tabelo Q za primerjavo
deep-files-note = Datoteke so v dokumentiranih oblikah JSON RL Laba (rl-lab-network, rl-lab-q-table), kot jih bere in piše ukazna vrstica.

## Datoteke
deep-import-network-done = Mreža { $file } naložena ({ $sizes }): Uči nadaljuje iz nje.
deep-import-network-shape = { $file }: mreža ima { $got_inputs } vhodov in { $got_outputs } izhodov, ta naloga pa potrebuje { $inputs } vhodov in { $outputs } izhodov.
deep-import-failed = { $file } ni mogoče uporabiti: { $reason }
deep-import-not-json = { $file } ni veljaven JSON: { $detail }
deep-import-not-network = { $file } ni datoteka z mrežo RL Laba (njena oblika je »{ $found }«, pričakovana »rl-lab-network«).
deep-import-version = { $file } je v različici oblike { $version }; ta RL Lab bere različico 1.
deep-import-layer = { $file }, sloj { $layer }: { $detail }
deep-import-q-done = Tabela Q { $file } naložena: prikazana je ob Q mreže.
deep-file-unreadable = Datoteke { $file } ni mogoče prebrati: { $reason }
deep-new-layout = Postavitev v pogledu Načrtovanje se je spremenila (zdaj { $layout }); ta tek ostane na začetni.
deep-use-new-layout = Začni znova na novi postavitvi
deep-phase-note = Vsaka celica vpraša mrežo o stanju (x = 0, ẋ = 0, θ, θ̇): levo akcija z večjim Q, desno ta Q. Stanje opazovanega vozička je obkroženo.
deep-phase-note-pi = Vsaka celica vpraša mrežo strategije o stanju (x = 0, ẋ = 0, θ, θ̇): levo najverjetnejši potisk, desno verjetnost potiska v desno. Stanje opazovanega vozička je obkroženo.
