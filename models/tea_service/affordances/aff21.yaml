format: skilligent.affordance/1
name: aff21
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 000000-00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 15
  primitives: {m26: 12, m05: 2, m04: 1}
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
    pre: {mean: 0.03891604252646375, std: 0.00933489882062048}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: -2.166234104315854e-05, std: 0.0001}
    postcondition:
      m26: [0.020523896618017696, 0.05726486375282348]
  teabag_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.004899528417061973, std: 0.003626070483036913}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: 0.00012715390675784166, std: 0.00016914932210662642}
    postcondition:
      m26: [-0.001970234143303366, 0.012023598790942992]
  cup_contact:
    pre: [0.07142857142857142, 0.9285714285714286]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0007686395080707148, 0.9992313604919293]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.058823529411764705, 0.058823529411764705, 0.6470588235294118, 0.11764705882352941, 0.11764705882352941]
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
      - [0.0009057971014492755, 0.0009057971014492755, 0.996376811594203, 0.0009057971014492755, 0.0009057971014492755]
      - [0.004901960784313726, 0.004901960784313726, 0.004901960784313726, 0.9803921568627453, 0.004901960784313726]
      - [0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.9803921568627451]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.34454846875856077, std: 0.034717466725900085}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: -0.027133482679312242, std: 0.00868995296272919}
    postcondition:
      m26: [0.24591767269627185, 0.3889122994622253]
  kettle_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.8125, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.9976976208749041, 0.0007674597083653109, 0.0007674597083653109, 0.0007674597083653109]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.12137948611165246, std: 0.01658849672739557}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {bias: -0.05342419876683461, std: 0.01646044055396256}
    postcondition:
      m26: [0.06730885261338689, 0.06860172207624886]
  hand_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
