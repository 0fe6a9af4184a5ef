format: skilligent.affordance/1
name: aff03
action: m03
actions: [m03]
action_prior: [1.0]
cluster:
  pattern: 00++00-00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 23
  primitives: {m03: 23}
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
    pre: {mean: 0.007966735956666164, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m03: {weight: 1.0, bias: 0.002238271806170017, std: 0.002472717351181521}
    postcondition:
      m03: [0.0002668721457987737, 0.02014314337987359]
  teabag_contact:
    pre: [0.04, 0.96]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0004164931278633902, 0.9995835068721366]
    postcondition: {m03: 1}
  teabag_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.04164931278633903, 0.958350687213661]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1}
  cup_distance:
    pre: {mean: 0.2668684158750639, std: 0.05915566734435357}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m03: {weight: 0.9818130843137427, bias: 0.015013939323242543, std: 0.002197031544092031}
    postcondition:
      m03: [0.10346737409635867, 0.45059030954256474]
  cup_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.9983361064891845, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0}
  kettle_distance:
    pre: {mean: 0.5150585183474058, std: 0.06646038434067579}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m03: {weight: 1.0, bias: -0.015153747730506682, std: 0.0032629528552971035}
    postcondition:
      m03: [0.2930480574169166, 0.7067614838168816]
  kettle_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  kettle_weight:
    pre: [0.8888888888888888, 0.037037037037037035, 0.037037037037037035, 0.037037037037037035]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9987515605493131, 0.0004161464835622138, 0.0004161464835622138, 0.0004161464835622138]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0}
  hand_distance:
    pre: {mean: 0.4303907684783278, std: 0.04392468722650433}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m03: {weight: 1.0, bias: -0.04615814581864246, std: 0.010798124801315263}
    postcondition:
      m03: [0.22598799528774285, 0.5424772500316278]
  hand_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  hand_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  teabag_cup_distance:
    pre: {mean: 0.26793317082115903, std: 0.0595427968113977}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9749765820870562, bias: 0.01759701218303642, std: 0.004271440542820634}
    postcondition:
      m03: [0.10513028358911802, 0.45252087500687677]
  teabag_kettle_distance:
    pre: {mean: 0.5161185374517036, std: 0.06652753736699603}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.012217666753711517, std: 0.004793031614641633}
    postcondition:
      m03: [0.29889821050463716, 0.708903530891347]
  teabag_hand_distance:
    pre: {mean: 0.4340546964733085, std: 0.044164935407238724}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.04466956291125839, std: 0.01087845328107263}
    postcondition:
      m03: [0.23033574718142924, 0.5484345199426712]
  cup_kettle_distance:
    pre: {mean: 0.2694367404045865, std: 0.04315952246169434}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.290632388763745e-08, std: 0.0001}
    postcondition:
      m03: [0.14065072364360112, 0.39822278297821956]
  cup_hand_distance:
    pre: {mean: 0.253666603043474, std: 0.03740511717881338}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m03: [0.14205135947061492, 0.36528184661633306]
  kettle_hand_distance:
    pre: {mean: 0.3592524438712186, std: 0.035451461300815494}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 3.058689068208517e-08, std: 0.0001}
    postcondition:
      m03: [0.2534668057834768, 0.46503814313274194]
