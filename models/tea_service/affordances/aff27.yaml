format: skilligent.affordance/1
name: aff27
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: -00-00-+0000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 5
  primitives: {m10: 5}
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
    pre: {mean: 0.2941581198388537, std: 0.04452264618338697}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.0007462247634838825, std: 0.0002501467664198299}
    postcondition:
      m10: [0.2060189634194275, 0.3808048267313121]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.29013392001300603, std: 0.042308931956066845}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.0007169326015818434, std: 0.0002058928695150473}
    postcondition:
      m10: [0.20605941155586432, 0.37277456326698405]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.6, 0.1, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.01451228179604456, std: 0.00039776132768724973}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.002420479960583724, std: 0.00047755002933604426}
    postcondition:
      m10: [0.011465337341451524, 0.01271826632947015]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.1663893510815308, 0.8336106489184693]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 0}
  hand_distance:
    pre: {mean: 0.352544848189396, std: 0.022782598338012834}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: 0.00027311455802134785, std: 0.0001}
    postcondition:
      m10: [0.3081366291762739, 0.3974992963185609]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
