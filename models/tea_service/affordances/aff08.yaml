format: skilligent.affordance/1
name: aff08
action: m08
actions: [m08]
action_prior: [1.0]
cluster:
  pattern: +00+00-00+00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 51
  primitives: {m08: 50, m23: 1}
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
    pre: {mean: 0.13802516638934356, std: 0.03180753921810396}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {bias: 0.19963024470696505, std: 0.037343246972725626}
    postcondition:
      m08: [0.26705528569419823, 0.40825553649841895]
  teabag_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_distance:
    pre: {mean: 0.11750366161404037, std: 0.005336047717221626}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {bias: 0.20535215341651067, std: 0.03512529873230069}
    postcondition:
      m08: [0.25521998602196605, 0.39049164403913605]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_weight:
    pre: [0.9272727272727272, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m08:
      - [0.999216300940439, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m08: 0}
  kettle_distance:
    pre: {mean: 0.2590012822890124, std: 0.043139611028418304}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {bias: -0.12443011421016768, std: 0.04856980906303489}
    postcondition:
      m08: [0.10317823061584988, 0.16596410554183963]
  kettle_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  kettle_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 0}
  hand_distance:
    pre: {mean: 0.21162503264159882, std: 0.03363511064837532}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {bias: 0.13866281879182302, std: 0.059457921228575475}
    postcondition:
      m08: [0.27851653339629745, 0.4220591694705462]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
