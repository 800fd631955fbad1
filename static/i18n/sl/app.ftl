# RL Lab — okvir aplikacije: naslov, zavihki, jezik, način za predavatelja.
app-title = RL Lab
app-subtitle-cartpole = CartPole-v1 (Barto, Sutton in Anderson 1983)
app-subtitle-edited = { $name } (spremenjeno)
tabs-label = Pogledi
tab-plan = Načrtovanje: iteracija koristnosti in strategije
tab-learn = Učenje: TD in Q-učenje
tab-cartpole = Voziček z drogom
language = Jezik
presenter-button = Način za predavatelja (F)
number-refused = { $label }: { $reason }; ostane { $kept }.
slider-exact = { $label }, natančna vrednost
app-crashed = RL Lab je naletel na notranjo napako in se ustavil: { $message } — znova naložite stran, da nadaljujete.
palette = Barve
palette-red-green = rdeča–zelena
palette-blue-orange = modra–oranžna (primerno pri barvni slepoti)
presenter-too-big = Ta mreža { $rows } × { $cols } je prevelika, da bi jo videli z zadnjih vrst: njene celice so tu velike { $px } px, način za predavatelja pa potrebuje { $min } px. Izberi manjšo postavitev ali večji zaslon.
view-loading = Nalagam { $view } …
view-load-failed = Pogleda { $view } ni bilo mogoče naložiti: { $error }. Preveri povezavo s strežnikom strani in poskusi znova.
view-load-retry = Poskusi znova
lang-loading = Nalagam jezik { $language } …
lang-load-failed = Jezika { $language } ni bilo mogoče naložiti: { $error }. Stran ostaja v jeziku { $current }; preveri povezavo s strežnikom strani in jezik izberi znova.
lang-file-invalid = { $file } ni datoteka kataloga (vrstica { $line })
lang-file-incomplete = V { $file } { $count ->
        [one] manjka { $count } sporočilo
        [two] manjkata { $count } sporočili
        [few] manjkajo { $count } sporočila
       *[other] manjka { $count } sporočil
    } (med njimi { $first }): stara ali prekinjena kopija
lang-file-cut = { $file } se konča sredi vrstice: prenos je bil prekinjen
tab-demos = Demonstracije
tab-deep = Globoko spodbujevano učenje
tab-policy-search = Iskanje strategije
app-subtitle-deep = Globoko spodbujevano učenje: DQN s ponavljanjem izkušenj (Mnih in sod. 2015) in REINFORCE z mrežo (Williams 1992)
app-subtitle-policy-search = Žogica v lonček (Kober in Peters 2009)
