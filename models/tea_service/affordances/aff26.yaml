format: skilligent.affordance/1
name: aff26
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: +--+00000-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 3
  primitives: {m06: 3}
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
    pre: {mean: 0.012143914327157945, std: 0.0012510168477271677}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 0.11415265765174314, std: 0.002144065930436542}
    postcondition:
      m06: [0.12443959722131276, 0.12815354673648938]
  teabag_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.7506234413965087, 0.24937655860349128]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.7506234413965087, 0.24937655860349128]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.08583696243016563, std: 0.002967607822389239}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 0.0010184343256119481, std: 0.0001}
    postcondition:
      m06: [0.08097507761002108, 0.09273571590153408]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.21920616819748986, std: 0.013926152650171416}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 2.3602289431712276e-05, std: 0.00022633136616859731}
    postcondition:
      m06: [0.19225364645707024, 0.2462058945167729]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 0}
  hand_distance:
    pre: {mean: 0.23919120832883378, std: 0.00866328270004827}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: -0.0005082851290157767, std: 0.0001}
    postcondition:
      m06: [0.22164434905986014, 0.2557214973397759]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
