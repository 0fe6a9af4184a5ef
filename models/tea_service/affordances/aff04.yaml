format: skilligent.affordance/1
name: aff04
action: m04
actions: [m04]
action_prior: [1.0]
cluster:
  pattern: +00-00-00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 46
  primitives: {m04: 45, m03: 1}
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
    pre: {mean: 0.010138487358545747, std: 0.001907647305630276}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {bias: 0.00433541448556521, std: 0.0018673590338237256}
    postcondition:
      m04: [0.012629888734694046, 0.01631791495352787]
  teabag_contact:
    pre: [0.02127659574468085, 0.9787234042553191]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00021734405564007825, 0.99978265594436]
    postcondition: {m04: 1}
  teabag_weight:
    pre: [0.02127659574468085, 0.9787234042553191]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00021734405564007825, 0.99978265594436]
    postcondition: {m04: 1}
  cup_distance:
    pre: {mean: 0.29205957950463945, std: 0.052888112501433306}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {bias: -0.18201871148914953, std: 0.04861241572589297}
    postcondition:
      m04: [0.08706202261069139, 0.13301971342028845]
  cup_contact:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0}
  cup_weight:
    pre: [0.92, 0.02, 0.02, 0.02, 0.02]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m04:
      - [0.9991311902693312, 0.00021720243266724591, 0.00021720243266724591, 0.00021720243266724591, 0.00021720243266724591]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m04: 0}
  kettle_distance:
    pre: {mean: 0.5099987216436667, std: 0.057852645094734916}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {bias: -0.24846165171049917, std: 0.04474373154330379}
    postcondition:
      m04: [0.17297886735838752, 0.35009527250794736]
  kettle_contact:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0}
  kettle_weight:
    pre: [0.9387755102040817, 0.02040816326530612, 0.02040816326530612, 0.02040816326530612]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m04:
      - [0.9993482511405606, 0.00021724961981316537, 0.00021724961981316537, 0.00021724961981316537]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m04: 0}
  hand_distance:
    pre: {mean: 0.39527072174538697, std: 0.04629253620643246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {bias: -0.18380549690857176, std: 0.06057340229635113}
    postcondition:
      m04: [0.14354233391100316, 0.27938811576262734]
  hand_contact:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0}
  hand_weight:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0}
