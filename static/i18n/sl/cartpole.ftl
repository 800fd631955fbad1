# Pogled Voziček z drogom.
cp-label = Voziček z drogom
cp-caption-play = Potiskate vi (← →)
cp-caption-watch = Gledate { $slot }: { $name }
cp-banner-fell = Drog je padel (θ = { $theta }°) po { $steps } korakih
cp-banner-left-track = Voziček je zapustil tir (x = { $x } m) po { $steps } korakih
cp-banner-limit = Uravnoteženo vseh { $steps } korakov!
cp-banner-start = Za začetek pritisnite ← ali → (ali Potisni levo / Potisni desno)
cp-banner-paused = Premor
cp-step-word = korak
cp-anim-label = Animacija vozička z drogom ({ $caption }): korak { $step }, t = { $t } s, x = { $x } m, θ = { $theta }°{ $push }{ $banner }
cp-anim-pushing-left = , potiska levo
cp-anim-pushing-right = , potiska desno
cp-play-none = Vaše epizode se zapisujejo (stanje, dejanje) za učenca s posnemanjem.
cp-play-recorded = Zapisanih { $episodes ->
        [one] { $episodes } epizoda
        [two] { $episodes } epizodi
        [few] { $episodes } epizode
       *[other] { $episodes } epizod
    } ({ $pairs } parov stanje–dejanje) za učenca s posnemanjem.
cp-push-left = ← Potisni levo
cp-push-right = Potisni desno →
cp-pause = Premor
cp-resume = Nadaljuj
cp-new-episode = Nova epizoda
cp-speed = Hitrost
cp-speed-real = realni čas (1×)
cp-speed-slow = upočasnjeno { $speed }×
cp-speed-fast = pospešeno { $speed }×
cp-best = Najboljše doslej: { $steps } korakov
cp-forget-play = Pozabi mojo igro
cp-trace-label = x in θ v trenutni epizodi, { $steps } korakov
cp-trace-x = položaj vozička x (m)
cp-trace-theta = kot droga θ (°)
cp-trace-time = t (s)

## Učenci
cp-learners = Učenci
cp-learner-a = Učenec A
cp-learner-b = Učenec B (drug ob drugem)
cp-learner-none = brez
cp-learner-boxes = BOXES + Q-učenje
cp-learner-reinforce = REINFORCE
cp-learner-finite-difference = Iskanje strategije s končnimi razlikami
cp-learner-imitation-play = Posnemanje: kloniraj mojo igro
cp-learner-imitation-demo = Posnemanje: kloniraj vgrajeni krmilnik
cp-seed = Seme
cp-limit = Omejitev epizod
cp-train = Uči
cp-stop = Ustavi
cp-train-hint = Učenje se ustavi, ko požrešna strategija doseže { $steps } korakov v { $episodes } od { $episodes } ocenjevalnih epizod z naključnim začetkom (preverjeno vsakih { $chunk } epizod), ali ob omejitvi epizod. Oba učenca uporabljata isto seme.
cp-curves-part = { $slot } { $learner } v { $episodes } epizodah
cp-curves-none = Krivulje učenja: še brez učenja
cp-curves-label = Krivulje učenja (dolžina epizode po epizodah): { $parts }
cp-curves-title = Dolžina epizode po učnih epizodah
cp-curves-x = učna epizoda
cp-curves-y = koraki
cp-not-trained = Še ni naučen: pritisnite Uči.
cp-status-training = Učenje … { $s } s
cp-status-stopped = Ustavljeno (Uči nadaljuje)
cp-status-solved = Doseženih { $steps } korakov v { $evaluations }/{ $evaluations } ocenjevalnih epizodah po { $episodes } epizodah v { $s } s
cp-status-clone-solved = Klon doseže { $steps } korakov v vseh { $evaluations } ocenjevalnih epizodah
cp-status-clone-fails = Klon ne uravnoteži vedno
cp-status-out = Ni rešeno v { $episodes } epizodah
cp-evaluation = požrešna strategija: { $successes }/{ $episodes } ocenjevalnih epizod doseže { $steps } (povprečno { $mean } korakov)
cp-progress = Napredek učenja { $slot }
cp-stats-play = Vaših { $episodes } epizod ({ $pairs } parov)
cp-stats-episodes = Epizode { $episodes }
cp-stats-best = {" "}· najboljše { $best } · povprečje zadnjih 100: { $mean }
cp-stale = Naučen na prejšnjih fizikalnih parametrih; Glej ga požene na trenutnih.
cp-watch = Glej { $slot }
cp-boxes = BOXES
cp-boxes-heading = 162 škatel BOXES ({ $slot }): najljubši potisk vsake škatle
cp-boxes-label = BOXES učenca { $slot }: 3 × 3 × 6 × 3 = 162 škatel; voziček je v škatli { $box }, ki raje { $preferred }
cp-boxes-right = potiska desno
cp-boxes-left = potiska levo
cp-boxes-none = še nima prednostne izbire
cp-boxes-hint = Vrstice: θ̇ (3 skupine) × θ (6 razredov); stolpci: ẋ (3 skupine) × x (3 razredi). ← modro, → oranžno (močnejša barva: večja razlika Q), sivo: še ni preizkušeno; rumena škatla drži voziček zdaj.
cp-imitation-label = Kje klon odpove
cp-imitation-heading = Posnemanje: kje klon vaše igre odpove
cp-imitation-left-track = voziček je zapustil tir pri x = { $x } m
cp-imitation-fell-right = drog je padel v desno (θ = { $theta }°)
cp-imitation-fell-left = drog je padel v levo (θ = { $theta }°)
cp-imitation-fails = Klon je uravnotežil { $successes }/{ $episodes } ocenjevalnih epizod. V epizodi { $episode } { $how } po { $steps } korakih, v stanju { $novelty } standardnih odklonov od vsega, kar ste zapisali: odpove tam, kamor vaša igra ni nikoli prišla.
cp-imitation-balanced = Klon je uravnotežil vseh { $episodes } ocenjevalnih epizod: vaša igra je pokrila stanja, ki jih sreča.
cp-imitation-weights = Klon: potisni desno natanko tedaj, ko { $formula }
cp-watch-fail = Glej, kako odpove
cp-imitation-canvas = Vaša zapisana stanja (θ, θ̇) in klonova neuspešna epizoda
cp-imitation-title = Vaša igra (sivo) in klonova neuspešna epizoda (rdeče)
cp-imitation-nothing = Posnemanje: nič še ni zapisano. Najprej odigrajte nekaj epizod s ← in →.
cp-imitation-error = Posnemanje: { $error }

## Fizika
cp-params = Fizikalni parametri
cp-physics = Fizika
cp-field-gravity = Težni pospešek g (m/s²)
cp-field-cart-mass = Masa vozička M (kg)
cp-field-pole-mass = Masa droga m (kg)
cp-field-half-length = Polovična dolžina droga ℓ (m)
cp-field-force = Sila potiska |F| (N)
cp-field-tau = Časovni korak τ (s)
cp-field-theta-threshold = Meja kota θ_max (°)
cp-field-x-threshold = Meja tira x_max (m)
cp-field-max-steps = Omejitev korakov
cp-field-start-range = Začetni razpon ± (vsaka spremenljivka)
cp-integrator = Integrator
cp-integrator-euler = Euler (Gymnasium)
cp-integrator-semi-implicit = polimplicitni Euler
cp-reward = Nagrada
cp-reward-step = +1 na korak (Gymnasium)
cp-reward-failure = −1 ob neuspehu (BOXES): zakasnjena nagrada, nič, dokler palica ne pade
cp-reset-defaults = Ponastavi na privzeto
cp-rejected = { $label } = { $value } zavrnjeno: { $error }. Ostane prejšnja vrednost { $kept }.
cp-max-steps-page = { $label }: na tej strani največ { $max } korakov (daljše epizode bi jo zamrznile); ostane { $kept }.
cp-limit-range = Omejitev epizod mora biti v [1, 1000000], dano je { $value }.

## Bližnjice na tipkovnici (pomoč, odprta s ?)
keys-cp-left = Potisni voziček v levo (ti si na vrsti)
keys-cp-right = Potisni voziček v desno (ti si na vrsti)
keys-cp-pause = Ustavi ali nadaljuj animacijo
keys-cp-new = Nova epizoda z naključnega začetka
keys-cp-train = Uči izbrane učence ali Ustavi
cp-shortcuts = Bližnjice na tipkovnici (?)

# Errors (moved from errors.ftl: only this view makes them).
## Voziček z drogom
error-cartpole-range = { $name } mora biti v { $range }, dano je { $value }
error-cartpole-max-steps = max_steps mora biti v [1, { $max }], dano je { $value }
error-cartpole-start-range = začetni razpon { $start } mora biti ≥ 0 in pod obema mejama (θ_max { $theta } rad, x_max { $x } m)
error-cartpole-params = napačen parameter vozička: { $error }
error-cartpole-config = nastavitev učenca { $name } = { $value } je zunaj obsega
error-imitation-empty = ni demonstracij, iz katerih bi se učili
error-imitation-not-finite = demonstracija { $index } ima stanje, ki ni končno
error-imitation-config = nastavitev kloniranja vedenja { $name } = { $value } je zunaj obsega
