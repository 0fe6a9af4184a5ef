format: skilligent.affordance/1
name: aff76
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: -++000+00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m02: 3}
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
    pre: {mean: 0.025359456343047298, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m02: {weight: 1.0, bias: -0.017659757938623524, std: 0.002472717351181521}
    postcondition:
      m02: [0.00023202346993484758, 0.015167373338912705]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.24937655860349128, 0.7506234413965087]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.24937655860349128, 0.7506234413965087]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  cup_distance:
    pre: {mean: 0.31944979756971953, std: 0.021329201736857404}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m02: {weight: 1.0, bias: 0.002187442073573594, std: 0.0015947032180664686}
    postcondition:
      m02: [0.2573216268302661, 0.3859528524563202]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.5622582769414876, std: 0.016974675151657376}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m02: {weight: 0.9752704839700821, bias: 0.01738385041447384, std: 0.0003984213207681605}
    postcondition:
      m02: [0.5163137757594891, 0.6151617288072766]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.46629691090551556, std: 0.0071579798235347734}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m02: {weight: 1.0, bias: 0.006344453487937496, std: 0.0018375466267085713}
    postcondition:
      m02: [0.45015617111019013, 0.495126557676716]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.32435265503325644, std: 0.020202467944434022}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -7.153329665197476e-05, std: 0.002317579437188604}
    postcondition:
      m02: [0.25795386761636663, 0.39060837585684227]
  teabag_kettle_distance:
    pre: {mean: 0.568414649897688, std: 0.018152843983889503}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.8871029191769394, bias: 0.06409209563536568, std: 0.001236046078073191}
    postcondition:
      m02: [0.5201394048250714, 0.6165293769000142]
  teabag_hand_distance:
    pre: {mean: 0.47722239093910884, std: 0.007824735094618541}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.7918786550142325, bias: 0.09914858465504939, std: 0.0008860364409062554}
    postcondition:
      m02: [0.45836872063175077, 0.4957328988374235]
  cup_kettle_distance:
    pre: {mean: 0.28977193555134695, std: 0.035686707730849164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 1.8218941096511305e-08, std: 0.0001}
    postcondition:
      m02: [0.18328430666698692, 0.39625960087358925]
  cup_hand_distance:
    pre: {mean: 0.20753325581809465, std: 0.018078581356528286}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m02: [0.15358692248432376, 0.26147958915186553]
  kettle_hand_distance:
    pre: {mean: 0.3422693274416598, std: 0.02349167334594205}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 3.284342479463002e-08, std: 0.0001}
    postcondition:
      m02: [0.2721707977544876, 0.4123679228156816]
