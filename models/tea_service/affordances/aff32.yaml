format: skilligent.affordance/1
name: aff32
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: 000000+00000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 11
  primitives: {m19: 9, m18: 1, m23: 1}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0001}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0001}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0001}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0001}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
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
cpds:
  teabag_distance:
    pre: {mean: 0.24393762131342855, std: 0.014345407791582655}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {bias: -6.043230354919727e-05, std: 0.0001}
    postcondition:
      m19: [0.21573400051469752, 0.27202037750506125]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_distance:
    pre: {mean: 0.23527400310085747, std: 0.0004015545225331935}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {bias: -7.072436927951477e-05, std: 0.0001}
    postcondition:
      m19: [0.23444726232101298, 0.23595929514214298]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m19:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.014477106797787402, std: 0.003262775101647069}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {bias: 0.013991541801577405, std: 0.009220284656753026}
    postcondition:
      m19: [0.01672731805005287, 0.040209979148676744]
  kettle_contact:
    pre: [0.36363636363636365, 0.6363636363636364]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m19: 1}
  kettle_weight:
    pre: [0.3076923076923077, 0.5384615384615384, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.001422475106685633, 0.9957325746799431, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 1}
  hand_distance:
    pre: {mean: 0.282170592832232, std: 0.05054566734003803}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {bias: -7.190158500490022e-05, std: 0.00014483281556971141}
    postcondition:
      m19: [0.1830072201695107, 0.38119016232494357]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
