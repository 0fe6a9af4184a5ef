format: skilligent.affordance/1
name: aff29
action: m19
actions: [m18, m19]
action_prior: [0.22727272727272727, 0.7727272727272727]
cluster:
  pattern: 000000+00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 21
  primitives: {m19: 16, m18: 4, m23: 1}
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
    pre: {mean: 0.24402951184477964, std: 0.01409549391068731}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m18: {weight: 0.9838823914579596, bias: 0.0024614846488464973, std: 0.002472717351181521}
      m19: {weight: 1.0, bias: 0.0017888737804746657, std: 0.002472717351181521}
    postcondition:
      m18: [0.1885251892431928, 0.287622126903493]
      m19: [0.20324580148420465, 0.2906697819061467]
  teabag_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  teabag_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  cup_distance:
    pre: {mean: 0.2355822701003895, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m18: {weight: 1.0, bias: -0.0013829767792964826, std: 0.0015947032180664686}
      m19: {weight: 1.0, bias: 0.001553103996811231, std: 0.0015947032180664686}
    postcondition:
      m18: [0.23031929470996576, 0.24003514673432896]
      m19: [0.23044374444245425, 0.24333804005142007]
  cup_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  cup_weight:
    pre: [0.84, 0.04, 0.04, 0.04, 0.04]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m18:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m19:
      - [0.997652582159624, 0.0005868544600938965, 0.0005868544600938965, 0.0005868544600938965, 0.0005868544600938965]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m18: 0, m19: 0}
  kettle_distance:
    pre: {mean: 0.017239363024551837, std: 0.0029058654944773953}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m18: {weight: 1.0, bias: 0.002219888627408266, std: 0.0003984213207681605}
      m19: {weight: 0.0, bias: 0.028503506506805307, std: 0.004377106740880534}
    postcondition:
      m18: [0.016369185329396227, 0.019046368674189816]
      m19: [0.015334686206283064, 0.04167232680732755]
  kettle_contact:
    pre: [0.5, 0.5]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
      m19:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m18: 1, m19: 0}
  kettle_weight:
    pre: [0.4583333333333333, 0.4583333333333333, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.001988071570576541, 0.9940357852882705, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m19:
      - [0.9972801450589303, 0.0009066183136899366, 0.0009066183136899366, 0.0009066183136899366]
      - [0.001422475106685633, 0.9957325746799431, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 1, m19: 0}
  hand_distance:
    pre: {mean: 0.27296215890289355, std: 0.04526309686013991}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m18: {weight: 1.0, bias: 0.0006553187039357658, std: 0.0018375466267085713}
      m19: {weight: 0.9960558917102368, bias: 0.00014441252864016985, std: 0.0018375466267085713}
    postcondition:
      m18: [0.11782374155559827, 0.4594778121062624]
      m19: [0.13973188536745293, 0.39684106973616884]
  hand_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  hand_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.037653950196967184, std: 0.004374532497782876}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9997621656948972, bias: 9.70228179986328e-06, std: 0.0001}
      m19: {weight: 0.9999154367335733, bias: 3.355205525035817e-06, std: 0.0001}
    postcondition:
      m18: [0.020909042270866176, 0.05221284894545425]
      m19: [0.025147337759631787, 0.05070786433822325]
  teabag_kettle_distance:
    pre: {mean: 0.23402995280006564, std: 0.01314149147657136}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9766375259251806, bias: 0.0008472399822591001, std: 0.00030278211266550364}
      m19: {weight: 1.0, bias: -0.006815857612240963, std: 0.010805072741875815}
    postcondition:
      m18: [0.1765226922316785, 0.2669694757385225]
      m19: [0.17663273579203861, 0.28171891128518567]
  teabag_hand_distance:
    pre: {mean: 0.2676997138942978, std: 0.04100110482534216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9998700486569387, bias: 2.5854989007555174e-05, std: 0.0001}
      m19: {weight: 0.9999589051394557, bias: 8.22545266404226e-06, std: 0.0001}
    postcondition:
      m18: [0.09966388011857821, 0.4082658647193492]
      m19: [0.15435310267227087, 0.38790433801755675]
  cup_kettle_distance:
    pre: {mean: 0.22614740320197302, std: 0.004030478078371319}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: -0.004511201593201834, std: 0.00026825302474674424}
      m19: {weight: 1.0, bias: -0.006898441574687509, std: 0.011279621042112872}
    postcondition:
      m18: [0.21768325504995506, 0.21966751161693682]
      m19: [0.18018021225900316, 0.25979812013323045]
  cup_hand_distance:
    pre: {mean: 0.2581006240918521, std: 0.036639721360708165}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9999867016508662, bias: 2.9725889344606182e-06, std: 0.0001}
      m19: {weight: 0.9999952492481113, bias: 1.1317329497786965e-06, std: 0.0001}
    postcondition:
      m18: [0.11506294275202222, 0.38780353252360833]
      m19: [0.15351570794964275, 0.36601884321476774]
  kettle_hand_distance:
    pre: {mean: 0.274554435229539, std: 0.043852425710062}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9884234116164184, bias: 0.0018446998120211222, std: 0.0007511835827548056}
      m19: {weight: 1.0, bias: -0.0035497738401960768, std: 0.006949558520211166}
    postcondition:
      m18: [0.11427825127870345, 0.45031041635454]
      m19: [0.13865791907974093, 0.398761466656801]
