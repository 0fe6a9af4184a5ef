format: skilligent.affordance/1
name: aff20
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 000+00-00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 5
  primitives: {m26: 3, m05: 1, m04: 1}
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
    pre: {mean: 0.03395155764100919, std: 0.016532610474494124}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: 0.00010031042292951477, std: 0.0003134202397348854}
    postcondition:
      m26: [0.0010151497068626655, 0.06708858642101473]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.007368709608340141, std: 0.002812905381415378}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: 0.0013180596274382428, std: 0.0006420133513239038}
    postcondition:
      m26: [0.0036316000919006637, 0.013741938379656104]
  cup_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.125, 0.125, 0.5, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0024752475247524757, 0.0024752475247524757, 0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.3595784571573955, std: 0.024003499850722844}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: -0.02979398080257974, std: 0.0023034009598860324}
    postcondition:
      m26: [0.2798222713477717, 0.37974668136185985]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.12568874517064924, std: 0.0003911446524392437}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: -0.05746590410351443, std: 0.000664535521188162}
    postcondition:
      m26: [0.06728718906976044, 0.06915849306450919]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
