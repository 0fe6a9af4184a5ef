format: skilligent.affordance/1
name: aff19
action: m05
actions: [m05]
action_prior: [1.0]
cluster:
  pattern: 00000+-00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 23
  primitives: {m05: 21, m04: 2}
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
    pre: {mean: 0.04060498396592082, std: 0.005822832898539238}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: 4.803594068570213e-05, std: 0.0001}
    postcondition:
      m05: [0.029329883838584904, 0.05197615597462813]
  teabag_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  teabag_weight:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  cup_distance:
    pre: {mean: 0.0013898602602790936, std: 0.0001678882170705697}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: 8.07637883858163e-05, std: 0.0001}
    postcondition:
      m05: [0.000974914038134911, 0.0019663340591949087]
  cup_contact:
    pre: [0.043478260869565216, 0.9565217391304348]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00045433893684688776, 0.999545661063153]
    postcondition: {m05: 1}
  cup_weight:
    pre: [0.8461538461538461, 0.038461538461538464, 0.038461538461538464, 0.038461538461538464, 0.038461538461538464]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m05:
      - [0.04537205081669691, 0.0004537205081669691, 0.9078947368421051, 0.04582577132486388, 0.0004537205081669691]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m05: 2}
  kettle_distance:
    pre: {mean: 0.22263160135925006, std: 0.014079583851150865}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: -0.0018130309973555657, std: 0.0024188672800479006}
    postcondition:
      m05: [0.19232875528963028, 0.24930838543415873]
  kettle_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  kettle_weight:
    pre: [0.88, 0.04, 0.04, 0.04]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9986382206082612, 0.000453926463912846, 0.000453926463912846, 0.000453926463912846]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0}
  hand_distance:
    pre: {mean: 0.2424128756562424, std: 0.032119389775496804}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {bias: -0.005696030692940628, std: 0.010127198423718899}
    postcondition:
      m05: [0.17479282734213797, 0.29864086258446565]
  hand_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  hand_weight:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
