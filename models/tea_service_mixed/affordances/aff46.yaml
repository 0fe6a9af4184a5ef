format: skilligent.affordance/1
name: aff46
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: +00+0000--00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 10
  primitives: {m06: 10}
  fixed:
    m06: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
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
    pre: {mean: 0.18802029857822605, std: 0.021909500166763834}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m06: {weight: 1.0, bias: 0.036665446350725, std: 0.008716787438580917}
    postcondition:
      m06: [0.1319977084622494, 0.3173737813956527]
  teabag_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.16765549088574563, std: 0.0016350898404073255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m06: {weight: 1.0, bias: 0.03182886520207784, std: 0.001571591942086076}
    postcondition:
      m06: [0.1945967371535522, 0.20437197502209475]
  cup_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.7333333333333333, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.0139690361492353, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m06: {weight: 1.0, bias: 0.001707464658704478, std: 0.0006798201127340255}
    postcondition:
      m06: [0.01337612226611025, 0.017976879349769312]
  kettle_contact:
    pre: [0.08333333333333333, 0.9166666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0009082652134423252, 0.9990917347865577]
    postcondition: {m06: 1}
  kettle_weight:
    pre: [0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.7857142857142857]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0009066183136899366, 0.0009066183136899366, 0.9075249320036265, 0.09066183136899365]
    postcondition: {m06: 2}
  hand_distance:
    pre: {mean: 0.24745701242973359, std: 0.030345517976944944}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m06: {weight: 0.7998320263727515, bias: 0.014605530672691807, std: 0.015824356519947715}
    postcondition:
      m06: [0.12443776131234384, 0.30062138741668165]
  hand_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_cup_distance:
    pre: {mean: 0.03819535414243755, std: 0.00433332105366141}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 7.15425092034927e-07, std: 0.0001}
    postcondition:
      m06: [0.025058757557549646, 0.05133338157750954]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0024453714866505363, std: 0.0011140127957688477}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 2.987916523576503e-06, std: 0.0001}
    postcondition:
      m06: [-0.0009480290283283834, 0.005844747834676609]
  teabag_kettle_distance:
    pre: {mean: 0.17432673110039393, std: 0.022004983890344988}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.0370844003727128, std: 0.008826878074343755}
    postcondition:
      m06: [0.11876694531298727, 0.3040553176332262]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.10226704192314262, std: 0.003415866787456308}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.007818559465041593, std: 0.0047937579599105105}
    postcondition:
      m06: [-0.006716392418333113, 0.0223535113484163]
  teabag_hand_distance:
    pre: {mean: 0.2683308016245801, std: 0.032502474944114165}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -3.494042698834465e-06, std: 0.0001}
    postcondition:
      m06: [0.16980974334736407, 0.36684487181639824]
  cup_kettle_distance:
    pre: {mean: 0.15403151833287138, std: 0.0015977422759486243}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.1861808949442219, std: 0.0002572744989095254}
    postcondition:
      m06: [0.1852911255681697, 0.1870706643202741]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.10301979733092681, std: 0.0023194148730721286}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.006631174010222762, std: 0.0043588645467777356}
    postcondition:
      m06: [-0.006586359614705627, 0.01984870763515115]
  cup_hand_distance:
    pre: {mean: 0.2520763032645895, std: 0.032443712920879705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -3.843756626875639e-09, std: 0.0001}
    postcondition:
      m06: [0.15374745576429755, 0.3504051430773682]
  kettle_hand_distance:
    pre: {mean: 0.24510725175472, std: 0.03051173793586272}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.8648373016377676, bias: -0.0011626258811567231, std: 0.01376247459139127}
    postcondition:
      m06: [0.12061648055228238, 0.3010140561242063]
