format: skilligent.affordance/1
name: aff48
action: m18
actions: [m18]
action_prior: [1.0]
cluster:
  pattern: -00-00+--+00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 12
  primitives: {m18: 10, m21: 2}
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
    pre: {mean: 0.2452587325073199, std: 0.01273716530358253}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: -0.0016058429640391698, std: 0.0008298343799533287}
    postcondition:
      m18: [0.21958812330874253, 0.2677176557778189]
  teabag_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_distance:
    pre: {mean: 0.2369823444199323, std: 0.0005240197329949713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: -0.0014304493518600442, std: 0.0005688997037126514}
    postcondition:
      m18: [0.2349676192207986, 0.23613617091534592]
  cup_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_weight:
    pre: [0.7333333333333333, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m18:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m18: 0}
  kettle_distance:
    pre: {mean: 0.015045317840571212, std: 0.0005699389684643088}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: 0.0050997133784891555, std: 0.0011499135484156632}
    postcondition:
      m18: [0.018158740014303218, 0.022131322423817518]
  kettle_contact:
    pre: [0.08333333333333333, 0.9166666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9091734786557675, 0.09082652134423251]
    postcondition: {m18: 0}
  kettle_weight:
    pre: [0.07142857142857142, 0.7857142857142857, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.9075249320036265, 0.09066183136899365, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0}
  hand_distance:
    pre: {mean: 0.28037297458741717, std: 0.04010245713022916}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: 0.0008057889150713676, std: 0.00041864343558151444}
    postcondition:
      m18: [0.20273030109990142, 0.3596272259050758]
  hand_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  hand_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
