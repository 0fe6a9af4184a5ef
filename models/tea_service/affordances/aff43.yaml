format: skilligent.affordance/1
name: aff43
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: +00+---00000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 17
  primitives: {m27: 17}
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
    pre: {mean: 0.041905422571001126, std: 0.0027062962685342465}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: 0.006406863365690339, std: 0.00048423187623087774}
    postcondition:
      m27: [0.04248508094065938, 0.05413949093272358]
  teabag_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.004025487980137561, std: 0.0017610289905581745}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: 0.003982836132962743, std: 0.0021810658147995068}
    postcondition:
      m27: [0.006713965908968282, 0.009302682317232327]
  cup_contact:
    pre: [0.05263157894736842, 0.9473684210526315]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9444752915047196, 0.055524708495280406]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.045454545454545456, 0.045454545454545456, 0.8181818181818182, 0.045454545454545456, 0.045454545454545456]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m27:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.9429046563192902, 0.0005543237250554323, 0.055432372505543226, 0.0005543237250554323, 0.0005543237250554323]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.32735186165984664, std: 0.035590182270410074}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -0.0013957191596577652, std: 0.0005171934672833269}
    postcondition:
      m27: [0.25650125830904486, 0.3954110266913328]
  kettle_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.8571428571428571, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9983361064891845, 0.0005546311702717691, 0.0005546311702717691, 0.0005546311702717691]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.06798226638150694, std: 0.0002862085049611224}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: 7.32989056925808e-05, std: 0.0001}
    postcondition:
      m27: [0.06733870834520778, 0.06877242222919128]
  hand_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
