format: skilligent.affordance/1
name: aff06
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: +--+00000000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 37
  primitives: {m06: 37}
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
    pre: {mean: 0.012728359890994403, std: 0.0014227003862695385}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 0.09345220223281897, std: 0.03278689402546894}
    postcondition:
      m06: [0.041582006318134274, 0.17077911792949244]
  teabag_contact:
    pre: [0.02564102564102564, 0.9743589743589743]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9736911339121284, 0.026308866087871613]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.02564102564102564, 0.9743589743589743]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9736911339121284, 0.026308866087871613]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.08646572116442448, std: 0.005611913307849119}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 0.0007786835889281304, std: 0.0001864187071273755}
    postcondition:
      m06: [0.0763267627731129, 0.09816204673359238]
  cup_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.9047619047619048, 0.023809523809523808, 0.023809523809523808, 0.023809523809523808, 0.023809523809523808]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9989484752891695, 0.0002628811777076762, 0.0002628811777076762, 0.0002628811777076762, 0.0002628811777076762]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.25934174351977024, std: 0.04576679873621308}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: -2.1978674252303965e-05, std: 0.00013433131625676745}
    postcondition:
      m06: [0.16985358784522284, 0.34878594184581313]
  kettle_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  kettle_weight:
    pre: [0.926829268292683, 0.024390243902439025, 0.024390243902439025, 0.024390243902439025]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9992111490928216, 0.0002629503023928478, 0.0002629503023928478, 0.0002629503023928478]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 0}
  hand_distance:
    pre: {mean: 0.21450081375512414, std: 0.03548777437491286}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: -0.00018916573446975767, std: 0.000137296335148184}
    postcondition:
      m06: [0.14501835175039468, 0.2836049442909141]
  hand_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
