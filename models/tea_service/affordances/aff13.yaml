format: skilligent.affordance/1
name: aff13
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+0000--00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m13: 9}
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
    pre: {mean: 0.19381289967164664, std: 0.01786864303743539}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m13: {weight: 1.0, bias: 0.03763498141814364, std: 0.004615453722405603}
    postcondition:
      m13: [0.16396097763982087, 0.29893478453975963]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16790731049666144, std: 0.0023328035806806408}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m13: {weight: 1.0, bias: 0.03156669174569326, std: 0.001976063895813817}
    postcondition:
      m13: [0.1946304811328891, 0.2043175233518203]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.014533242575157304, std: 0.0003984213207681605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m13: {weight: 1.0, bias: 0.0010670181484225408, std: 0.0003984213207681605}
    postcondition:
      m13: [0.013813099023452501, 0.017387422423707194]
  kettle_contact:
    pre: [0.09090909090909091, 0.9090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.07692307692307693, 0.07692307692307693, 0.07692307692307693, 0.7692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0009970089730807579, 0.0009970089730807579, 0.8983050847457628, 0.09970089730807578]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.24836776888133894, std: 0.024308537323936164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m13: {weight: 0.9192358042859496, bias: -0.0007515137679974804, std: 0.005767997049007222}
    postcondition:
      m13: [0.15825914453331263, 0.29685491950338133]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_cup_distance:
    pre: {mean: 0.03848095201052853, std: 0.0043759129976395274}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -0.00014488893346495315, std: 0.0004232374149935038}
    postcondition:
      m13: [0.025078289372998094, 0.05159383678112907]
  teabag_kettle_distance:
    pre: {mean: 0.179399726105516, std: 0.018013894263872475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.038707469248642525, std: 0.005168802568515328}
    postcondition:
      m13: [0.1506510189350434, 0.2855633717732737]
  teabag_hand_distance:
    pre: {mean: 0.28883259107622394, std: 0.036858829002698414}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -9.120187967675799e-05, std: 0.00017195754601777706}
    postcondition:
      m13: [0.1787024915264371, 0.39878028686665723]
  cup_kettle_distance:
    pre: {mean: 0.15351163982642269, std: 0.002350360677461439}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0, bias: 0.18608388422243144, std: 0.00023001747493564556}
    postcondition:
      m13: [0.1852781744194537, 0.18688959402540917]
  cup_hand_distance:
    pre: {mean: 0.2700153791251411, std: 0.02415630935267}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -6.11882818489969e-06, std: 0.0001}
    postcondition:
      m13: [0.19779842227759206, 0.3422200983163204]
  kettle_hand_distance:
    pre: {mean: 0.24656212124635543, std: 0.02447417253856816}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9462114742413547, bias: -0.008215724741776972, std: 0.005410160278230268}
    postcondition:
      m13: [0.1541207755896945, 0.29604759139993064]
