format: skilligent.affordance/1
name: aff25
action: m03
actions: [m03]
action_prior: [1.0]
cluster:
  pattern: 00++00-00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 6
  primitives: {m03: 6}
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
    pre: {mean: 0.007643973464098989, std: 0.0003058781302939784}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: 0.00018000181032151743, std: 0.00012958102230124034}
    postcondition:
      m03: [0.007159725631186536, 0.008488224917654476]
  teabag_contact:
    pre: [0.125, 0.875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m03: 1}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.14265335235378032, 0.8573466476462197]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1}
  cup_distance:
    pre: {mean: 0.30203970649928447, std: 0.05837277068955859}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: 0.010314692141932905, std: 0.0035828516065510426}
    postcondition:
      m03: [0.20179398075190796, 0.4229148165305267]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0}
  kettle_distance:
    pre: {mean: 0.5355556648578116, std: 0.06751800505437648}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: -0.01372360089441784, std: 0.0029914345992613383}
    postcondition:
      m03: [0.3842262035719568, 0.6594379243548307]
  kettle_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  kettle_weight:
    pre: [0.7, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0}
  hand_distance:
    pre: {mean: 0.4347336341433972, std: 0.04311780086232656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {bias: -0.04244526818736702, std: 0.010445484410975139}
    postcondition:
      m03: [0.28945115725962434, 0.49512557465243634]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
