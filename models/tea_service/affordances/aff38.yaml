format: skilligent.affordance/1
name: aff38
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: +00+0000+-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 6
  primitives: {m11: 4, m18: 2}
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
    pre: {mean: 0.26348499966268124, std: 0.016124545751014296}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.05416590621249792, std: 0.016830273350292944}
    postcondition:
      m11: [0.28136831542449775, 0.35393349632586063]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.25921986110343764, std: 0.01742308411336269}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.053332165044856744, std: 0.012977071978778343}
    postcondition:
      m11: [0.2899564849252717, 0.3351475673713171]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.012224315941536747, std: 0.00013640508782940562}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.0001746653015251131, std: 0.0001}
    postcondition:
      m11: [0.012067361394212061, 0.01273060109191166]
  kettle_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m11: 1}
  kettle_weight:
    pre: [0.5, 0.125, 0.25, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.2481389578163772, 0.002481389578163772, 0.002481389578163772, 0.7468982630272953]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.004926108374384236, 0.004926108374384236, 0.4926108374384236, 0.49753694581280783]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 3}
  hand_distance:
    pre: {mean: 0.3432044612990145, std: 0.020916098387065735}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: -0.007333043346538198, std: 0.005680926557066981}
    postcondition:
      m11: [0.30505061171512693, 0.3666922241898255]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
