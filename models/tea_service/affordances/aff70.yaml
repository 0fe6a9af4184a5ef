format: skilligent.affordance/1
name: aff70
action: m07
actions: [m07]
action_prior: [1.0]
cluster:
  pattern: +00+00-00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 5
  primitives: {m07: 4, m20: 1}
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
    pre: {mean: 0.10822367791076168, std: 0.030278087876712503}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m07: {weight: 0.936327288900951, bias: 0.03887652275058294, std: 0.002472717351181521}
    postcondition:
      m07: [0.0549323340264366, 0.22548627734087573]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_distance:
    pre: {mean: 0.08589278680986273, std: 0.0064534922696425304}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m07: {weight: 1.0, bias: 0.03255329174086522, std: 0.0034549240526177845}
    postcondition:
      m07: [0.09505381245071043, 0.1418383446507455]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m07:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m07: 0}
  kettle_distance:
    pre: {mean: 0.3105236418332377, std: 0.033019818085741885}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m07: {weight: 0.9462929995478422, bias: 0.011772540469895544, std: 0.0018769960168258585}
    postcondition:
      m07: [0.21219805218514398, 0.39903972567643586]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m07:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m07: 0}
  hand_distance:
    pre: {mean: 0.18027275367359819, std: 0.01670501829102653}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m07: {weight: 0.9343037733057586, bias: 0.008319018585799469, std: 0.0018375466267085713}
    postcondition:
      m07: [0.12962050586828383, 0.22387655926623984]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.03810439215384427, std: 0.0045626075077162325}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.8922930044536944, bias: 0.004062668260686573, std: 0.0006614736982228714}
    postcondition:
      m07: [0.025748225206284364, 0.05037767643075976]
  teabag_kettle_distance:
    pre: {mean: 0.32384850431467704, std: 0.029549778732110368}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9945904475419505, bias: 0.0016226527269464636, std: 0.00048415489447828553}
    postcondition:
      m07: [0.23600841458810234, 0.4114301485500425]
  teabag_hand_distance:
    pre: {mean: 0.23265767419038197, std: 0.01906316810009555}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9828946274518953, bias: 0.003725447021787835, std: 0.0003217951570510198}
    postcondition:
      m07: [0.17648313902449217, 0.28832371101344334]
  cup_kettle_distance:
    pre: {mean: 0.3160697041570445, std: 0.03128621032851784}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9999905327919304, bias: 2.509001294753732e-06, std: 0.0001}
    postcondition:
      m07: [0.22271326944652994, 0.4094251722748412]
  cup_hand_distance:
    pre: {mean: 0.21713764150242243, std: 0.014836122772220649}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9995961670257189, bias: 8.176681111657369e-05, std: 0.0001}
    postcondition:
      m07: [0.17287838917544598, 0.2613850527724394]
  kettle_hand_distance:
    pre: {mean: 0.3725053116597301, std: 0.038469002823310616}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9999995825736431, bias: 1.879992197334479e-07, std: 0.0001}
    postcondition:
      m07: [0.25771558237058034, 0.48729510596024894]
