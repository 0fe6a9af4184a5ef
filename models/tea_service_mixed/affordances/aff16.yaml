format: skilligent.affordance/1
name: aff16
action: m18
actions: [m18]
action_prior: [1.0]
cluster:
  pattern: 000-00-00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 41
  primitives: {m18: 39, m27: 2}
  fixed:
    m18: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.010751260970891699, std: 0.002237121520913656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m18: {weight: 1.0, bias: 0.0035792562686991145, std: 0.0016693779623958536}
    postcondition:
      m18: [0.008341771827741352, 0.020319262651440274]
  teabag_contact:
    pre: [0.024390243902439025, 0.975609756097561]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00024993751562109475, 0.9997500624843789]
    postcondition: {m18: 1}
  teabag_weight:
    pre: [0.024390243902439025, 0.975609756097561]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00024993751562109475, 0.9997500624843789]
    postcondition: {m18: 1}
  cup_distance:
    pre: {mean: 0.2960547089336335, std: 0.04987801974518202}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m18: {weight: 0.13577252016881794, bias: 0.06769365685570557, std: 0.009452193443801347}
    postcondition:
      m18: [0.07244963111769515, 0.1433298704732465]
  cup_contact:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_weight:
    pre: [0.9302325581395349, 0.023255813953488372, 0.023255813953488372, 0.023255813953488372]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.9992505620784413, 0.00024981264051961036, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0}
  kettle_distance:
    pre: {mean: 0.5060705942526127, std: 0.05304619843106399}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m18: {weight: 0.45852630370720904, bias: 0.013538737977570877, std: 0.030085756729640437}
    postcondition:
      m18: [0.13004414724157876, 0.3611266867086855]
  kettle_contact:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  kettle_weight:
    pre: [0.9302325581395349, 0.023255813953488372, 0.023255813953488372, 0.023255813953488372]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.9992505620784413, 0.00024981264051961036, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0}
  hand_distance:
    pre: {mean: 0.4036469937957624, std: 0.040681236350059775}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m18: {weight: 0.027062785762701953, bias: 0.19944649992411775, std: 0.03510293713115893}
    postcondition:
      m18: [0.10532064222410238, 0.31541998185784004]
  hand_contact:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  hand_weight:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_cup_distance:
    pre: {mean: 0.2978699456106706, std: 0.049422899168269044}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.10087383203473138, std: 0.011573491401412634}
    postcondition:
      m18: [0.06633658207057086, 0.1354110819988919]
  teabag_kettle_distance:
    pre: {mean: 0.5099072582461618, std: 0.05276768117756344}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.2328794600184338, std: 0.0385858314956922}
    postcondition:
      m18: [0.11774065438667232, 0.3480182656501953]
  teabag_hand_distance:
    pre: {mean: 0.40814655724910254, std: 0.04072976300465281}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.21009722805228662, std: 0.03553868504702395}
    postcondition:
      m18: [0.1040508761579687, 0.3161435799466045]
  cup_kettle_distance:
    pre: {mean: 0.24771067548960418, std: 0.038959994692958154}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 1.3947033375071845e-08, std: 0.0001}
    postcondition:
      m18: [0.13145583597214916, 0.3639655429011261]
  cup_hand_distance:
    pre: {mean: 0.2503231491692513, std: 0.0343938591352}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 3.0345809924721303e-09, std: 0.0001}
    postcondition:
      m18: [0.1476933016107167, 0.3529530027969481]
  kettle_hand_distance:
    pre: {mean: 0.32525663587338094, std: 0.0564508260408201}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: -1.3707245674692395e-08, std: 0.0001}
    postcondition:
      m18: [0.15681018364864022, 0.49370306068363035]
