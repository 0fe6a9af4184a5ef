format: skilligent.affordance/1
name: aff75
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+00+0-+00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 19
  primitives: {m13: 19}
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
    pre: {mean: 0.1766329787424569, std: 0.02899945738170021}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.032827447597307775, std: 0.008251194912538227}
    postcondition:
      m13: [0.13760085972488856, 0.2813199929546408]
  teabag_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16742280669421022, std: 0.0024129487471687837}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.0320837661964131, std: 0.002682031997751033}
    postcondition:
      m13: [0.19879117639803648, 0.2002219693832101]
  cup_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.8333333333333334, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9980039920159678, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.013425082659381965, std: 0.0011192917633076978}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.002065714842144493, std: 0.0009782206230069775}
    postcondition:
      m13: [0.014673788591977245, 0.01630780641107567]
  kettle_contact:
    pre: [0.047619047619047616, 0.9523809523809523]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0004997501249375312, 0.9995002498750624]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.043478260869565216, 0.043478260869565216, 0.043478260869565216, 0.8695652173913043]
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
      - [0.0004992511233150275, 0.0004992511233150275, 0.9490763854218672, 0.04992511233150275]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.19127074521959597, std: 0.03242683190314532}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.037310014571965554, std: 0.014143941176002046}
    postcondition:
      m13: [0.15354068668729345, 0.30362083289582953]
  hand_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
