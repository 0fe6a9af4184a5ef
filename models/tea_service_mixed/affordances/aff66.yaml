format: skilligent.affordance/1
name: aff66
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: 000000+--000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 10
  primitives: {m11: 10}
  fixed:
    m11: [cup_distance, kettle_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0016902735538046332}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001571591942086076}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0006798201127340255}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0016327628702873399}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_cup_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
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
- [a, Y_teabag_cup_horizontal_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_kettle_horizontal_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_kettle_horizontal_distance]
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
- [Z_teabag_cup_horizontal_distance, S_teabag_cup_horizontal_distance]
- [S_teabag_cup_horizontal_distance, Y_teabag_cup_horizontal_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_kettle_horizontal_distance, S_teabag_kettle_horizontal_distance]
- [S_teabag_kettle_horizontal_distance, Y_teabag_kettle_horizontal_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_kettle_horizontal_distance, S_cup_kettle_horizontal_distance]
- [S_cup_kettle_horizontal_distance, Y_cup_kettle_horizontal_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.29633347425455525, std: 0.12680826069363071}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m11: {weight: 0.997873469483401, bias: 0.00021509035379367603, std: 0.0016902735538046332}
    postcondition:
      m11: [-0.0876259225497878, 0.6794627274143015]
  teabag_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.23597809061759842, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m11: {weight: 1.0, bias: -0.0005465561468036117, std: 0.001571591942086076}
    postcondition:
      m11: [0.2296158357578314, 0.24124723318375824]
  cup_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.7333333333333333, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.015173119275232197, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m11: {weight: 1.0, bias: 0.005787174587017276, std: 0.0017026293383046239}
    postcondition:
      m11: [0.01543879913552684, 0.026481788588972103]
  kettle_contact:
    pre: [0.08333333333333333, 0.9166666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9091734786557675, 0.09082652134423251]
    postcondition: {m11: 0}
  kettle_weight:
    pre: [0.07142857142857142, 0.7857142857142857, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.9075249320036265, 0.09066183136899365, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 0}
  hand_distance:
    pre: {mean: 0.2544451121946289, std: 0.04163424419097068}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m11: {weight: 1.0, bias: 0.00015487543346091314, std: 0.0016327628702873399}
    postcondition:
      m11: [0.1279597849070731, 0.38124019034910667]
  hand_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_cup_distance:
    pre: {mean: 0.08825384309173931, std: 0.11396537334727287}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -3.256699574923638e-05, std: 0.0001}
    postcondition:
      m11: [-0.2572292517860627, 0.43367180397804284]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.06143256205207372, std: 0.1261618488723845}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 6.930744008340332e-07, std: 0.0001}
    postcondition:
      m11: [-0.3209229484447194, 0.44378945869766856]
  teabag_kettle_distance:
    pre: {mean: 0.2836253608254617, std: 0.12711425349231872}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.004315986895882379, std: 0.005718550488511088}
    postcondition:
      m11: [-0.08857726608464, 0.6644599615273282]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2696128937803957, std: 0.12664866218419485}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.007349328269180627, std: 0.00591974278653759}
    postcondition:
      m11: [-0.09684316356231681, 0.6507676076614695]
  teabag_hand_distance:
    pre: {mean: 0.2762363095732567, std: 0.08980688204402146}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 2.9226947506635903e-05, std: 0.0001}
    postcondition:
      m11: [0.004155307445555589, 0.5483757655959711]
  cup_kettle_distance:
    pre: {mean: 0.22286678837131238, std: 0.0007768240400550471}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.003919063064803505, std: 0.005707390452240966}
    postcondition:
      m11: [0.21016259982542998, 0.24340910304680172]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.20992931175082488, std: 0.0004600030224621236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.007336566457829602, std: 0.0059133601884846535}
    postcondition:
      m11: [0.19987284043471432, 0.23465891598259458]
  cup_hand_distance:
    pre: {mean: 0.2426718412297546, std: 0.027809655274990554}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 7.654120043887324e-08, std: 0.0001}
    postcondition:
      m11: [0.15838817701878932, 0.32695565852312075]
  kettle_hand_distance:
    pre: {mean: 0.2514612984268104, std: 0.04138495475523674}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.007257547219604882, std: 0.0045558924420083515}
    postcondition:
      m11: [0.1384426119278428, 0.3789950793649879]
