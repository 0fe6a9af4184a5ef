format: skilligent.affordance/1
name: aff71
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: -+0000000000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 6
  primitives: {m02: 6}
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
    pre: {mean: 0.008948794817019346, std: 0.00037484656182210107}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: -0.0013332251904882326, std: 0.00019823788623889264}
    postcondition:
      m02: [0.007161034830323464, 0.008070104422738762]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.14265335235378032, 0.8573466476462197]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.315366190893335, std: 0.027204081973241256}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: -3.143671580003541e-05, std: 0.0001}
    postcondition:
      m02: [0.2620427672352794, 0.36862674111979044]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.563681009119083, std: 0.04319554550184888}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 3.3270790275337823e-05, std: 0.0001}
    postcondition:
      m02: [0.4790570864259659, 0.6483714733927507]
  kettle_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.7, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.4349342819873761, std: 0.02677273557318147}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.0002737663183176309, std: 0.0001}
    postcondition:
      m02: [0.38278534336442954, 0.487630753246958]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
