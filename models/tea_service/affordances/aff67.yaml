format: skilligent.affordance/1
name: aff67
action: m01
actions: [m01]
action_prior: [1.0]
cluster:
  pattern: '-00000000000000000'
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m01: 4}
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
    pre: {mean: 0.03776929647957196, std: 0.005902419514734302}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m01: {weight: 1.0, bias: -0.013647400375159699, std: 0.002472717351181521}
    postcondition:
      m01: [0.007171716936707005, 0.04107207527211753]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_distance:
    pre: {mean: 0.30142501948786093, std: 0.003127940430797348}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m01: {weight: 1.0, bias: -0.000759524567508385, std: 0.0015947032180664686}
    postcondition:
      m01: [0.288820399016674, 0.3125105908240312]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0}
  kettle_distance:
    pre: {mean: 0.5883007601422598, std: 0.035411368312887194}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m01: {weight: 0.9759033594199761, bias: 0.014626718005042172, std: 0.0006811036073864564}
    postcondition:
      m01: [0.4855982572921989, 0.6919045550621996]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0}
  hand_distance:
    pre: {mean: 0.4029445263652466, std: 0.012308248716406369}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m01: {weight: 0.9997692157709569, bias: 0.0040067391461234, std: 0.0018375466267085713}
    postcondition:
      m01: [0.36953177252868674, 0.4441847720103246]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_cup_distance:
    pre: {mean: 0.30332532591718936, std: 0.0007105634057713669}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -3.431945658216584e-09, std: 0.0001}
    postcondition:
      m01: [0.3011841389041211, 0.3054665060663663]
  teabag_kettle_distance:
    pre: {mean: 0.5926541114024494, std: 0.03714174806541409}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -4.486212012988489e-09, std: 0.0001}
    postcondition:
      m01: [0.4818247197786125, 0.7034834940538623]
  teabag_hand_distance:
    pre: {mean: 0.4170712456721051, std: 0.00887356730169513}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -9.040889994982315e-09, std: 0.0001}
    postcondition:
      m01: [0.3905912928834469, 0.4435511803789834]
  cup_kettle_distance:
    pre: {mean: 0.30824076778278187, std: 0.04971229358351298}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.0504757341767146e-09, std: 0.0001}
    postcondition:
      m01: [0.15990164546356833, 0.4565798922029469]
  cup_hand_distance:
    pre: {mean: 0.2256027015543794, std: 0.021815346848862993}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m01: [0.16050620364285523, 0.29069919946590356]
  kettle_hand_distance:
    pre: {mean: 0.39376181454331827, std: 0.05752470287077163}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 6.777081867914703e-09, std: 0.0001}
    postcondition:
      m01: [0.22211092759144252, 0.5654127150493578]
