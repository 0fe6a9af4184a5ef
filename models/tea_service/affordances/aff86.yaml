format: skilligent.affordance/1
name: aff86
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: +000+0000000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 5
  primitives: {m24: 5}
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
    pre: {mean: 0.03359043126045279, std: 0.011803107674247904}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: 0.001312035922005667, std: 0.0007787778876540884}
    postcondition:
      m24: [0.01154158447441312, 0.058263349890503795]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.001410565537078658, std: 0.00012252573496212418}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: -2.505891255276155e-05, std: 0.0001}
    postcondition:
      m24: [0.0011200548509684993, 0.001650958398083293]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.1663893510815308, 0.8336106489184693]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.6, 0.1, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m24:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m24: 0}
  kettle_distance:
    pre: {mean: 0.2289257452742862, std: 0.0031566664801208474}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: 5.664300935248612e-06, std: 0.0001}
    postcondition:
      m24: [0.22297081434973715, 0.23489200480070588]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.2686854564011894, std: 0.030509138085238183}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {bias: 2.837550412735923e-05, std: 0.0001}
    postcondition:
      m24: [0.20899984561123555, 0.32842781819939804]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
