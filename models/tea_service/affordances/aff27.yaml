format: skilligent.affordance/1
name: aff27
action: m12
actions: [m12, m16]
action_prior: [0.5961538461538461, 0.40384615384615385]
cluster:
  pattern: -00-00000-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 50
  primitives: {m12: 30, m16: 20}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: kettle_hand_distance, kind: continuous, noise: 0.0001, effect: false}
structure:
- [a, Y_teabag_distance]
- [a, Y_teabag_contact]
- [a, Y_teabag_weight]
- [a, Y_cup_distance]
- [a, Y_cup_contact]
- [a, Y_cup_weight]
- [a, Y_kettle_distance]
- [a, Y_kettle_contact]
- [a, Y_kettle_weight]
- [a, Y_hand_distance]
- [a, Y_hand_contact]
- [a, Y_hand_weight]
- [a, Y_teabag_cup_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_hand_distance]
- [a, Y_kettle_hand_distance]
- [Z_teabag_distance, S_teabag_distance]
- [S_teabag_distance, Y_teabag_distance]
- [Z_teabag_contact, S_teabag_contact]
- [S_teabag_contact, Y_teabag_contact]
- [Z_teabag_weight, S_teabag_weight]
- [S_teabag_weight, Y_teabag_weight]
- [Z_cup_distance, S_cup_distance]
- [S_cup_distance, Y_cup_distance]
- [Z_cup_contact, S_cup_contact]
- [S_cup_contact, Y_cup_contact]
- [Z_cup_weight, S_cup_weight]
- [S_cup_weight, Y_cup_weight]
- [Z_kettle_distance, S_kettle_distance]
- [S_kettle_distance, Y_kettle_distance]
- [Z_kettle_contact, S_kettle_contact]
- [S_kettle_contact, Y_kettle_contact]
- [Z_kettle_weight, S_kettle_weight]
- [S_kettle_weight, Y_kettle_weight]
- [Z_hand_distance, S_hand_distance]
- [S_hand_distance, Y_hand_distance]
- [Z_hand_contact, S_hand_contact]
- [S_hand_contact, Y_hand_contact]
- [Z_hand_weight, S_hand_weight]
- [S_hand_weight, Y_hand_weight]
- [Z_teabag_cup_distance, S_teabag_cup_distance]
- [S_teabag_cup_distance, Y_teabag_cup_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.32459448008468106, std: 0.04205869871148801}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m12: {weight: 0.3498656406009021, bias: 0.06640377128635158, std: 0.021559590609861807}
      m16: {weight: 0.8370097495395064, bias: 0.028112007233361026, std: 0.002472717351181521}
    postcondition:
      m12: [0.10586341042837491, 0.26243319168724955]
      m16: [0.19208590943830423, 0.3775146821740471]
  teabag_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0}
  teabag_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0}
  cup_distance:
    pre: {mean: 0.31278645097265584, std: 0.03002647099634746}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m12: {weight: 0.0055371123495310285, bias: 0.16619735561683416, std: 0.0015947032180664686}
      m16: {weight: 1.0, bias: -0.021218553744238432, std: 0.0015947032180664686}
    postcondition:
      m12: [0.1606063906733365, 0.17535549361469735]
      m16: [0.2716209822615322, 0.28352939119848897]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0}
  cup_weight:
    pre: [0.9272727272727272, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m12:
      - [0.9987113402061853, 0.0003221649484536082, 0.0003221649484536082, 0.0003221649484536082, 0.0003221649484536082]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m16:
      - [0.9980988593155891, 0.0004752851711026615, 0.0004752851711026615, 0.0004752851711026615, 0.0004752851711026615]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m12: 0, m16: 0}
  kettle_distance:
    pre: {mean: 0.013934484098670517, std: 0.0016378509698926407}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m12: {weight: 0.6341143383864517, bias: 0.0049147294880830805, std: 0.0006275727076323805}
      m16: {weight: 1.0, bias: -3.4306318817362965e-05, std: 0.0003984213207681605}
    postcondition:
      m12: [0.009515443105035982, 0.016718558383620886]
      m16: [0.013767691548427646, 0.01703110547698818]
  kettle_contact:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003224766204450177, 0.999677523379555]
      m16:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00047596382674916705, 0.9995240361732508]
    postcondition: {m12: 1, m16: 1}
  kettle_weight:
    pre: [0.018518518518518517, 0.3888888888888889, 0.018518518518518517, 0.5740740740740741]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.00032226877215597806, 0.00032226877215597806, 0.00032226877215597806, 0.999033193683532]
      m16:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.00047551117451260095, 0.998573466476462, 0.00047551117451260095, 0.00047551117451260095]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 3, m16: 1}
  hand_distance:
    pre: {mean: 0.32047639275158873, std: 0.05281886558999598}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m12: {weight: 0.12325122555859361, bias: 0.17858777091335798, std: 0.03915248773176372}
      m16: {weight: 0.6159975516334831, bias: 0.052186962873955224, std: 0.01080082035751838}
    postcondition:
      m12: [0.1041780453868536, 0.33997516585026005]
      m16: [0.15524993273054305, 0.2841285524222894]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.037351199212285524, std: 0.004508045764341086}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -1.7762017088520284e-06, std: 0.0001}
      m16: {weight: 1.0, bias: 1.4038646622997753e-05, std: 0.0001}
    postcondition:
      m12: [0.02405924816720693, 0.051356099683596806]
      m16: [0.023464255704640925, 0.05019146726870052]
  teabag_kettle_distance:
    pre: {mean: 0.3144817296147179, std: 0.04378153156755531}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.32890857954504926, bias: 0.06315474673164381, std: 0.02243642646155843}
      m16: {weight: 0.8242732716189582, bias: 0.03015617883219953, std: 0.001967128616469718}
    postcondition:
      m12: [0.09298146863334718, 0.2501281694555504]
      m16: [0.1796857080840717, 0.36174127520228594]
  teabag_hand_distance:
    pre: {mean: 0.26062725320384006, std: 0.046158414160258156}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.079010469280349e-05, std: 0.0001399130512133365}
      m16: {weight: 0.9999597871427629, bias: 5.50740530713828e-06, std: 0.0001}
    postcondition:
      m12: [0.13253872387268928, 0.39574259872850237]
      m16: [0.10663823431193767, 0.4039741587359693]
  cup_kettle_distance:
    pre: {mean: 0.30283838950664377, std: 0.03262475395060969}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.008755862423966065, bias: 0.15276699083093095, std: 0.0022384606441207574}
      m16: {weight: 0.7448985076092138, bias: 0.05198903920025796, std: 0.001195142085412849}
    postcondition:
      m12: [0.14876560111778572, 0.16229199828155225]
      m16: [0.25958959984732427, 0.26743127149683127]
  cup_hand_distance:
    pre: {mean: 0.2507556494016488, std: 0.03747933309624446}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.9991600345282424, bias: 0.00023958509972898853, std: 0.00010729924475025178}
      m16: {weight: 0.9999927583625119, bias: 1.3107418095639757e-06, std: 0.0001}
    postcondition:
      m12: [0.1487722644661924, 0.35467086577209617]
      m16: [0.12277350021328201, 0.3759235755489947]
  kettle_hand_distance:
    pre: {mean: 0.3153077171171842, std: 0.056188668887023376}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 0.0832570434450558, bias: 0.1917854608942016, std: 0.03998352520264621}
      m16: {weight: 0.6456445543901208, bias: 0.04385078983731039, std: 0.010856971248199888}
    postcondition:
      m12: [0.10138080632613003, 0.3406900828975199]
      m16: [0.14402147572468038, 0.2810773485082472]
