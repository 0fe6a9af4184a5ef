format: skilligent.affordance/1
name: aff01
action: m01
actions: [m01]
action_prior: [1.0]
cluster:
  pattern: -00000+00+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 14
  primitives: {m01: 14}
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
    pre: {mean: 0.028958473812776605, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m01: {weight: 1.0, bias: -0.0192478342677733, std: 0.002472717351181521}
    postcondition:
      m01: [0.0020534511274356813, 0.01736782796257094]
  teabag_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_distance:
    pre: {mean: 0.2296938212693875, std: 0.05476349629817068}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m01: {weight: 0.9910195534484234, bias: 0.004264956321927229, std: 0.0015947032180664686}
    postcondition:
      m01: [0.06988111134087893, 0.3939109376714763]
  cup_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_weight:
    pre: [0.7894736842105263, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.9973404255319149, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0}
  kettle_distance:
    pre: {mean: 0.45520269462318536, std: 0.0395312336463454}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m01: {weight: 0.9929134767510378, bias: 0.006982638591285478, std: 0.0003984213207681605}
    postcondition:
      m01: [0.34182894184489887, 0.5760901156271678]
  kettle_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  kettle_weight:
    pre: [0.8333333333333334, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0}
  hand_distance:
    pre: {mean: 0.3917904005427966, std: 0.04200843471119082}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m01: {weight: 0.9726577825481391, bias: 0.020345826296844675, std: 0.0018375466267085713}
    postcondition:
      m01: [0.2793587334921542, 0.5234888835327428]
  hand_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  hand_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_cup_distance:
    pre: {mean: 0.23409165729352702, std: 0.05464141862176483}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.6480543120676673e-11, std: 0.0001}
    postcondition:
      m01: [0.07104434907300139, 0.39713896548109157]
  teabag_kettle_distance:
    pre: {mean: 0.461552606894495, std: 0.039699858729782066}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 0.9999999615959468, bias: 9.809859579419061e-09, std: 0.0001}
    postcondition:
      m01: [0.34308999845043675, 0.5800151995072907]
  teabag_hand_distance:
    pre: {mean: 0.4066537705435623, std: 0.04163622056475012}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -4.634374630084283e-11, std: 0.0001}
    postcondition:
      m01: [0.2824131836648459, 0.5308943573295911]
  cup_kettle_distance:
    pre: {mean: 0.2352921148145884, std: 0.020280988353248486}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 0.9999999134829999, bias: 1.7698251299015843e-08, std: 0.0001}
    postcondition:
      m01: [0.17477401042709495, 0.29581021388504863]
  cup_hand_distance:
    pre: {mean: 0.2814565823236393, std: 0.012390854834311772}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m01: [0.24448173821472963, 0.31843142643254896]
  kettle_hand_distance:
    pre: {mean: 0.36350910932100483, std: 0.019649234589577975}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.595890329806972e-08, std: 0.0001}
    postcondition:
      m01: [0.3048761100952896, 0.4221421404645267]
