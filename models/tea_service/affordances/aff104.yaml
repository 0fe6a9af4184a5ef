format: skilligent.affordance/1
name: aff104
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 000000+00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 5
  primitives: {m25: 5}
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
    pre: {mean: 0.03725007430639904, std: 0.011651088649056209}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: 3.79968439070795e-05, std: 0.0001}
    postcondition:
      m25: [0.014451214726439593, 0.06012492757417265]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.0014451200398405365, std: 0.00023614964131020164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: 3.0461615983772655e-05, std: 0.0001305995157793856}
    postcondition:
      m25: [0.0010079417882379901, 0.0019432215234106284]
  cup_contact:
    pre: [0.14285714285714285, 0.8571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.1, 0.1, 0.5, 0.2, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m25:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0019841269841269845, 0.0019841269841269845, 0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845]
      - [0.004901960784313726, 0.004901960784313726, 0.004901960784313726, 0.9803921568627453, 0.004901960784313726]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m25: 2}
  kettle_distance:
    pre: {mean: 0.21872239518666597, std: 0.016286977968480113}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: 0.11062748839575431, std: 0.03596767871239435}
    postcondition:
      m25: [0.24414219715959462, 0.41455757000524596]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.22750942300281923, std: 0.031878220857388076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: -0.10151361583657433, std: 0.032126182271790635}
    postcondition:
      m25: [0.12446448039935701, 0.1275271339331329]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
