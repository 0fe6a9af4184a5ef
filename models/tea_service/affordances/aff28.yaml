format: skilligent.affordance/1
name: aff28
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: +00+00+0+-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 5
  primitives: {m11: 3, m18: 2}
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
    pre: {mean: 0.2493634460042414, std: 0.017267678000278324}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.060954215324493376, std: 0.027629019503202006}
    postcondition:
      m11: [0.2747474544767414, 0.34588786818072814]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.24034283011656887, std: 0.02929139194432992}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.05653210205032583, std: 0.015772348470237892}
    postcondition:
      m11: [0.2700809834589912, 0.3236688808747982]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.012153140556610452, std: 0.00020558800899350598}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.0029622982431077444, std: 0.0002441144999806616}
    postcondition:
      m11: [0.014243127546934636, 0.015987750052501755]
  kettle_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m11: 1}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.2481389578163772, 0.002481389578163772, 0.002481389578163772, 0.7468982630272953]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 3}
  hand_distance:
    pre: {mean: 0.35682273446589274, std: 0.025426971252671262}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: -0.008980296771331294, std: 0.006273973377443216}
    postcondition:
      m11: [0.30344819797507133, 0.3922366774140515]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
