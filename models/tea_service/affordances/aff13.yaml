format: skilligent.affordance/1
name: aff13
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+00+0--00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 30
  primitives: {m13: 30}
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
    pre: {mean: 0.1914594242671131, std: 0.021379760624434526}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.03658146333565496, std: 0.005721072831437924}
    postcondition:
      m13: [0.17623748549993262, 0.2798442897056035]
  teabag_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16762064772926707, std: 0.0020605939019649965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.03186477127526011, std: 0.0022495555591016056}
    postcondition:
      m13: [0.19892955457378583, 0.20004128343526853]
  cup_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.8857142857142857, 0.02857142857142857, 0.02857142857142857, 0.02857142857142857, 0.02857142857142857]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9987113402061853, 0.0003221649484536082, 0.0003221649484536082, 0.0003221649484536082, 0.0003221649484536082]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.013109550312562137, std: 0.0013288230984914284}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: 0.002276404270833411, std: 0.0010254262318680548}
    postcondition:
      m13: [0.014192764785418845, 0.016579144381372247]
  kettle_contact:
    pre: [0.03125, 0.96875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003224766204450177, 0.999677523379555]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.029411764705882353, 0.029411764705882353, 0.029411764705882353, 0.9117647058823529]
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
      - [0.0003222687721559781, 0.0003222687721559781, 0.9671285852400903, 0.03222687721559781]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.24212583178026525, std: 0.02554688047421664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {bias: -0.02556561927318616, std: 0.016935452355296986}
    postcondition:
      m13: [0.17187531179927654, 0.26124511321488164]
  hand_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
