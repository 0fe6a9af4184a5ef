format: skilligent.affordance/1
name: aff18
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: 0000+0000000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 26
  primitives: {m24: 26}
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
    pre: {mean: 0.038919679445399126, std: 0.008402868736171892}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: 6.953326532195227e-06, std: 0.0001}
    postcondition:
      m24: [0.02232526593702246, 0.05552799960684017]
  teabag_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.001301304594069965, std: 0.0001067045573559683}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: 6.89082678879497e-05, std: 0.0001}
    postcondition:
      m24: [0.0010508822045884319, 0.001689543519327398]
  cup_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.037023324694557574, 0.9629766753054424]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.8709677419354839, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m24:
      - [0.9985207100591713, 0.00036982248520710053, 0.00036982248520710053, 0.00036982248520710053, 0.00036982248520710053]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m24: 0}
  kettle_distance:
    pre: {mean: 0.22225432435451548, std: 0.013439396889373427}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: -1.2604906329812944e-05, std: 0.0001}
    postcondition:
      m24: [0.1958931817528481, 0.24859025714352317]
  kettle_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.9, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9988901220865704, 0.00036995930447650754, 0.00036995930447650754, 0.00036995930447650754]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.24728895982585128, std: 0.036538777014284894}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: -1.4500112412454969e-05, std: 0.0001}
    postcondition:
      m24: [0.17570812836201222, 0.3188407910648654]
  hand_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
