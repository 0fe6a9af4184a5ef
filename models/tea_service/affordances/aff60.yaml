format: skilligent.affordance/1
name: aff60
action: m21
actions: [m21]
action_prior: [1.0]
cluster:
  pattern: -00-00+00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m21: 3}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: kettle_hand_distance, kind: continuous, noise: 0.0001, effect: false}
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
- [a, Y_teabag_cup_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_hand_distance]
- [a, Y_kettle_hand_distance]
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
- [Z_teabag_cup_distance, S_teabag_cup_distance]
- [S_teabag_cup_distance, Y_teabag_cup_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.26513699868926416, std: 0.02774646323961564}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m21: {weight: 1.0, bias: -0.12109776725333284, std: 0.024953072859010682}
    postcondition:
      m21: [-0.01258566269068126, 0.30066412556254385]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_distance:
    pre: {mean: 0.2529499081178537, std: 0.005317652705604732}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m21: {weight: 1.0, bias: -0.12504568913175218, std: 0.006285021386404754}
    postcondition:
      m21: [0.09429946757453209, 0.1615089703976709]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m21:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m21: 0}
  kettle_distance:
    pre: {mean: 0.0602663326287887, std: 0.01127379457956616}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m21: {weight: 0.24933139268413057, bias: 0.21105153742956398, std: 0.0003984213207681605}
    postcondition:
      m21: [0.21759748832232112, 0.23455816382940875]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0}
  hand_distance:
    pre: {mean: 0.23032777546189145, std: 0.026878501848188886}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m21: {weight: 1.0, bias: -0.00564681773421107, std: 0.0018375466267085713}
    postcondition:
      m21: [0.14072263810133412, 0.3086392773540267]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.03776490191948629, std: 0.00469534251169797}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 6.745223101363902e-08, std: 0.0001}
    postcondition:
      m21: [0.023749833568105633, 0.05178010517532898]
  teabag_kettle_distance:
    pre: {mean: 0.23915705310379368, std: 0.01404703480003212}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 0.9992298850414589, bias: 0.00016983030825024983, std: 0.0001}
    postcondition:
      m21: [0.19725828929132044, 0.2810271206846958]
  teabag_hand_distance:
    pre: {mean: 0.25905164186064217, std: 0.04094449154371461}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 0.9996948519083112, bias: 6.41580664850298e-05, std: 0.0001}
    postcondition:
      m21: [0.13689750722871025, 0.381175994397219]
  cup_kettle_distance:
    pre: {mean: 0.2303778140569962, std: 0.0006274922235252449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 5.3678314645052204e-08, std: 0.0001}
    postcondition:
      m21: [0.22848156668951936, 0.23227416878110235]
  cup_hand_distance:
    pre: {mean: 0.2519498120699392, std: 0.02038050414308727}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -1.3707947657537467e-07, std: 0.0001}
    postcondition:
      m21: [0.19113454666637583, 0.31276480331454953]
  kettle_hand_distance:
    pre: {mean: 0.23667339347432348, std: 0.024263400624150205}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 2.2334925011321023e-08, std: 0.0001}
    postcondition:
      m21: [0.16427204888049368, 0.3090747827380033]
