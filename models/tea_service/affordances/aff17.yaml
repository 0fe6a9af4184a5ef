format: skilligent.affordance/1
name: aff17
action: m20
actions: [m20]
action_prior: [1.0]
cluster:
  pattern: +00+00+-0-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 4
  primitives: {m20: 3, m25: 1}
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
    pre: {mean: 0.24385790210356795, std: 0.01683084951776132}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {bias: 0.023858876598923384, std: 0.006308901929088703}
    postcondition:
      m20: [0.22236188044264416, 0.3130716769623385]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_distance:
    pre: {mean: 0.23528015106985603, std: 0.00017593134415728502}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {bias: 0.02186947033157176, std: 0.00046827620086082575}
    postcondition:
      m20: [0.2559667853699345, 0.25833245743292116]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m20:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m20: 0}
  kettle_distance:
    pre: {mean: 0.033339739583653695, std: 0.0012726741584837505}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {bias: 0.04785954905638467, std: 0.0030332769320994195}
    postcondition:
      m20: [0.07699262117119456, 0.08540595610888214]
  kettle_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.7506234413965087, 0.24937655860349128]
    postcondition: {m20: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m20:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m20: 0}
  hand_distance:
    pre: {mean: 0.2966867544963863, std: 0.05957374774214303}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {bias: -0.006759045701822018, std: 0.0035333104360230614}
    postcondition:
      m20: [0.17833318455874497, 0.40152223303038376]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
