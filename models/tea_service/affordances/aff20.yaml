format: skilligent.affordance/1
name: aff20
action: m23
actions: [m23]
action_prior: [1.0]
cluster:
  pattern: 0000+0000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 40
  primitives: {m23: 40}
  fixed:
    m23: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
    pre: {mean: 0.039519450244697385, std: 0.007447286592461029}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m23: {weight: 1.0, bias: -5.061114650117067e-05, std: 0.002241168301703248}
    postcondition:
      m23: [0.015807277939801682, 0.06313040025659075]
  teabag_contact:
    pre: [0.9761904761904762, 0.023809523809523808]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  teabag_weight:
    pre: [0.9761904761904762, 0.023809523809523808]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  cup_distance:
    pre: {mean: 0.001405079912185516, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m23: {weight: 1.0, bias: 7.365095274194125e-06, std: 0.001936690208596171}
    postcondition:
      m23: [-0.004388210744590391, 0.007213100759509811]
  cup_contact:
    pre: [0.9761904761904762, 0.023809523809523808]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.0243842965130456, 0.9756157034869544]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 1}
  cup_weight:
    pre: [0.9534883720930233, 0.023255813953488372, 0.023255813953488372]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m23:
      - [0.9995124329595321, 0.0002437835202340322, 0.0002437835202340322]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m23: 0}
  kettle_distance:
    pre: {mean: 0.22759835360315978, std: 0.0034222099025562874}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m23: {weight: 1.0, bias: 5.00841726912081e-05, std: 0.001689712434363246}
    postcondition:
      m23: [0.21625673500545614, 0.2390401405462458]
  kettle_contact:
    pre: [0.9761904761904762, 0.023809523809523808]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  kettle_weight:
    pre: [0.9318181818181818, 0.022727272727272728, 0.022727272727272728, 0.022727272727272728]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m23:
      - [0.9992688276870584, 0.00024372410431391668, 0.00024372410431391668, 0.00024372410431391668]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m23: 0}
  hand_distance:
    pre: {mean: 0.25413085619019027, std: 0.03415199808198793}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m23: {weight: 1.0, bias: 5.251214442886787e-05, std: 0.002157632376174572}
    postcondition:
      m23: [0.15188656286118246, 0.3564801738080559]
  hand_contact:
    pre: [0.9761904761904762, 0.023809523809523808]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  hand_weight:
    pre: [0.9761904761904762, 0.023809523809523808]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  teabag_cup_distance:
    pre: {mean: 0.03843147224048765, std: 0.006633842405265345}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 9.627104928627925e-06, std: 0.0003332159212919456}
    postcondition:
      m23: [0.01800237433701069, 0.058879824353821865]
  teabag_kettle_distance:
    pre: {mean: 0.24132218701384306, std: 0.007051360031234588}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 2.99686822745171e-05, std: 0.00044393550593595276}
    postcondition:
      m23: [0.22057925762061215, 0.262125053771623]
  teabag_hand_distance:
    pre: {mean: 0.27633150411664004, std: 0.03706450752818197}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 0.00016308128558322686, std: 0.00028062119478791556}
    postcondition:
      m23: [0.16602646233104087, 0.38696270847340575]
  cup_kettle_distance:
    pre: {mean: 0.22803129916056863, std: 0.0033983109310146823}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 3.717787796897396e-05, std: 0.0003816003323828083}
    postcondition:
      m23: [0.2181065658989248, 0.23803038817815036]
  cup_hand_distance:
    pre: {mean: 0.2550597289102977, std: 0.034304426840991296}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 0.0001176113475666679, std: 0.0001581045337245652}
    postcondition:
      m23: [0.15263690606880903, 0.3577177744469197]
  kettle_hand_distance:
    pre: {mean: 0.27550050420196437, std: 0.04272729834172552}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: -3.1375829087632036e-10, std: 0.0001}
    postcondition:
      m23: [0.14800420911274564, 0.4029967986636665]
