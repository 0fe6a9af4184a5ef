format: skilligent.affordance/1
name: aff52
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: -00-00-++000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 9
  primitives: {m10: 9}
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
    pre: {mean: 0.2676871697510758, std: 0.04093520076539032}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.0007563076441420908, std: 0.00017950893391896535}
    postcondition:
      m10: [0.18660979244429146, 0.3472519317695759]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.25372382425988016, std: 0.039552193952814244}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.00063203965163199, std: 0.00017938091518819466}
    postcondition:
      m10: [0.17540713530387297, 0.33077643391262346]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.013990059042292351, std: 0.0006873688834316004}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.0022678888348887224, std: 0.0009369969717447406}
    postcondition:
      m10: [0.0108766959958218, 0.012567644418985459]
  kettle_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.0999000999000999, 0.9000999000999002]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.7692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.09970089730807578, 0.0009970089730807579, 0.2003988035892323, 0.6989032901296112]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.34519801137963513, std: 0.03375725209413262}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: 9.418239078773988e-05, std: 0.00019242346360052467}
    postcondition:
      m10: [0.2793812260798494, 0.4112031614609962]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
