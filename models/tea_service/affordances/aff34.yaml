format: skilligent.affordance/1
name: aff34
action: m05
actions: [m05]
action_prior: [1.0]
cluster:
  pattern: 00000+000-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 3
  primitives: {m05: 3}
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
    pre: {mean: 0.03363624835731919, std: 0.015329251293592706}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: -9.834805458774215e-05, std: 0.0001}
    postcondition:
      m05: [0.0033635934661493186, 0.06371220713931358]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  cup_distance:
    pre: {mean: 0.0014082245579915382, std: 0.00021998193448812973}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: 9.286977728896625e-05, std: 0.00013339279915994636}
    postcondition:
      m05: [0.0007186034537941067, 0.002283585216766902]
  cup_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m05: 1}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m05:
      - [0.24752475247524758, 0.0024752475247524757, 0.7450495049504952, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m05: 2}
  kettle_distance:
    pre: {mean: 0.21093995601977175, std: 0.02445712681953787}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: -0.0003492540821187033, std: 0.0001}
    postcondition:
      m05: [0.1627960376634363, 0.25838536621186975]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0}
  hand_distance:
    pre: {mean: 0.2475399306692098, std: 0.04515970054003926}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: -0.0014000968341386828, std: 0.0002687727665453138}
    postcondition:
      m05: [0.15818320962971655, 0.33409645804042565]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
