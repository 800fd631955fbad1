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
error-link-cut = povezava je poškodovana: odrezana je (manjka njen konec s preverbo); nič ni bilo odprto in nič vašega se ni spremenilo — znova kopirajte vso povezavo
error-link-shorter = povezava je poškodovana: dolga je { $length } znakov, narejena pa je bila z { $made } (odrezana); nič ni bilo odprto in nič vašega se ni spremenilo — znova kopirajte vso povezavo
error-link-changed = povezava je poškodovana: ne ujema se s svojo preverbo (spremenjena, odkar je bila narejena); nič ni bilo odprto in nič vašega se ni spremenilo — znova kopirajte vso povezavo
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

