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
