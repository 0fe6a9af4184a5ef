format: skilligent.affordance/1
name: aff17
action: m18
actions: [m18]
action_prior: [1.0]
cluster:
  pattern: 000000-00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m18: 9, m27: 1, m23: 1}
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
    pre: {mean: 0.24981618238293737, std: 0.01400727089100586}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m18: {weight: 0.91629925185418, bias: 0.018481759368256554, std: 0.002472717351181521}
    postcondition:
      m18: [0.20816738066476004, 0.2866089001088588]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_distance:
    pre: {mean: 0.2372808135343475, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m18: {weight: 1.0, bias: -0.001975644186268848, std: 0.0015947032180664686}
    postcondition:
      m18: [0.2304399143362773, 0.24017042435988]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m18:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m18: 0}
  kettle_distance:
    pre: {mean: 0.01513824879851632, std: 0.0006097934028006863}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m18: {weight: 1.0, bias: -0.0027638378055142806, std: 0.00048388992959948814}
    postcondition:
      m18: [0.009821643056440564, 0.01492717892956351]
  kettle_contact:
    pre: [0.09090909090909091, 0.9090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
    postcondition: {m18: 1}
  kettle_weight:
    pre: [0.07692307692307693, 0.7692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.0009970089730807579, 0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 1}
  hand_distance:
    pre: {mean: 0.2950143999184473, std: 0.04772328462057982}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m18: {weight: 0.9960398754693502, bias: 0.0019652393038891405, std: 0.0018375466267085713}
    postcondition:
      m18: [0.15385943400985724, 0.4377632569107919]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_cup_distance:
    pre: {mean: 0.03889418754779937, std: 0.003940908307810441}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: -1.1170654153480773e-05, std: 0.0001}
    postcondition:
      m18: [0.027051281472455467, 0.05071475231483633]
  teabag_kettle_distance:
    pre: {mean: 0.23608888328661073, std: 0.013122731703027654}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.8988032365021381, bias: 0.02625048204713131, std: 0.0014920032630458748}
    postcondition:
      m18: [0.20297004921521933, 0.2739258196794058]
  teabag_hand_distance:
    pre: {mean: 0.27130989844142683, std: 0.03284079604255672}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9998767754012134, bias: 3.436851102835919e-05, std: 0.0001}
    postcondition:
      m18: [0.17332728289967012, 0.3692943868984756]
  cup_kettle_distance:
    pre: {mean: 0.22401264435064247, std: 0.0009737108305847263}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.22705839736653444, std: 0.000940385212979761}
    postcondition:
      m18: [0.22422078510622076, 0.2298960096268481]
  cup_hand_distance:
    pre: {mean: 0.25589385006584586, std: 0.024039162054452237}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.999999716597766, bias: 3.366333278613058e-07, std: 0.0001}
    postcondition:
      m18: [0.18416195564409016, 0.3276262727124796]
  kettle_hand_distance:
    pre: {mean: 0.2912760641840548, std: 0.046736678912669825}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 0.004234664476977092, std: 0.001105023394156872}
    postcondition:
      m18: [0.155096966175868, 0.4359244911461958]
