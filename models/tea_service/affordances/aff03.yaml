format: skilligent.affordance/1
name: aff03
action: m03
actions: [m03]
action_prior: [1.0]
cluster:
  pattern: +0++00-00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 26
  primitives: {m03: 26}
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
    pre: {mean: 0.007735772205381071, std: 0.00036002330973963043}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: 0.0030034310796680386, std: 0.0018621173860684616}
    postcondition:
      m03: [0.007073789824204365, 0.014404616745893856]
  teabag_contact:
    pre: [0.03571428571428571, 0.9642857142857143]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003702332469455757, 0.9996297667530544]
    postcondition: {m03: 1}
  teabag_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.037023324694557574, 0.9629766753054424]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1}
  cup_distance:
    pre: {mean: 0.27092351716234503, std: 0.05263987301933215}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: 0.007424706018245435, std: 0.003791808923197983}
    postcondition:
      m03: [0.17787772428947662, 0.37881872207170436]
  cup_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_weight:
    pre: [0.8709677419354839, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.9985207100591713, 0.00036982248520710053, 0.00036982248520710053, 0.00036982248520710053, 0.00036982248520710053]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0}
  kettle_distance:
    pre: {mean: 0.5220011596248832, std: 0.05802477219763133}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: -0.01576662093932414, std: 0.0028739319056886622}
    postcondition:
      m03: [0.3879941992990735, 0.6244748780720448]
  kettle_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  kettle_weight:
    pre: [0.9, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9988901220865704, 0.00036995930447650754, 0.00036995930447650754, 0.00036995930447650754]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0}
  hand_distance:
    pre: {mean: 0.4401140849613342, std: 0.04026516021357295}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: -0.043074486126573205, std: 0.01048893995675376}
    postcondition:
      m03: [0.30242713525690756, 0.4916520624126143]
  hand_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  hand_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
