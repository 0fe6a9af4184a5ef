format: skilligent.affordance/1
name: aff51
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: +--000000000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 7
  primitives: {m06: 7}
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
    pre: {mean: 0.010762978121548283, std: 0.0013796382151605505}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 0.09530929868330482, std: 0.03086443590239798}
    postcondition:
      m06: [0.044259193580893835, 0.16788536002881235]
  teabag_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8751560549313359, 0.12484394506866417]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8751560549313359, 0.12484394506866417]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.08746166922294775, std: 0.005319646676176187}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: 0.00032540553629436094, std: 0.0001}
    postcondition:
      m06: [0.07738967531227862, 0.09818447420620562]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.24758324145452407, std: 0.046870506526267765}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: -1.54998730707488e-06, std: 0.0001}
    postcondition:
      m06: [0.15585471439435658, 0.33930866854007746]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 0}
  hand_distance:
    pre: {mean: 0.21556870184173546, std: 0.03555179986474348}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {bias: -0.00012335830211583038, std: 0.00012911016556607432}
    postcondition:
      m06: [0.1460068401992542, 0.284883846879985]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
