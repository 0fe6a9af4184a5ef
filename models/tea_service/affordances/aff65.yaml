format: skilligent.affordance/1
name: aff65
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: +00+0000++00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 8
  primitives: {m11: 6, m18: 2}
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
    pre: {mean: 0.3091406480575695, std: 0.046575590582523974}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.07314118158149814, std: 0.014498563132795109}
    postcondition:
      m11: [0.3165030119671528, 0.4480606473109824]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.2949919629674777, std: 0.05028751563493457}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.0608465469559376, std: 0.01380501517696093}
    postcondition:
      m11: [0.2819586137302389, 0.42971840611659173]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.01187696847551454, std: 0.0004022116398257959}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 1.4373109129961538e-05, std: 0.00016064153275260535}
    postcondition:
      m11: [0.010846467985989988, 0.012936215183299021]
  kettle_contact:
    pre: [0.125, 0.875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m11: 1}
  kettle_weight:
    pre: [0.5, 0.2, 0.2, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.1988071570576541, 0.001988071570576541, 0.001988071570576541, 0.7972166998011929]
      - [0.004926108374384236, 0.4926108374384236, 0.004926108374384236, 0.49753694581280783]
      - [0.004926108374384236, 0.004926108374384236, 0.4926108374384236, 0.49753694581280783]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 3}
  hand_distance:
    pre: {mean: 0.3693776817773431, std: 0.03179112032691274}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {bias: 0.005144591151548509, std: 0.003661264094372324}
    postcondition:
      m11: [0.31822837817192073, 0.4308161676858626]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
