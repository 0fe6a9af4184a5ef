format: skilligent.affordance/1
name: aff14
action: m14
actions: [m14]
action_prior: [1.0]
cluster:
  pattern: 00000000-000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5]
  count: 42
  primitives: {m14: 42}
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
    pre: {mean: 0.21930527504583375, std: 0.0324569736185688}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m14: {weight: 0.9930846912847946, bias: 0.0036923365294472543, std: 0.002472717351181521}
    postcondition:
      m14: [0.12901299883573897, 0.313949096955193]
  teabag_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_weight:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_distance:
    pre: {mean: 0.19949268810899207, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m14: {weight: 1.0, bias: 0.0022643524573117816, std: 0.0015947032180664686}
    postcondition:
      m14: [0.1959408604467121, 0.20757322068589568]
  cup_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_weight:
    pre: [0.9148936170212766, 0.02127659574468085, 0.02127659574468085, 0.02127659574468085, 0.02127659574468085]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m14:
      - [0.9990706319702604, 0.00023234200743494428, 0.00023234200743494428, 0.00023234200743494428, 0.00023234200743494428]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m14: 0}
  kettle_distance:
    pre: {mean: 0.015440054888485892, std: 0.0005382710081076874}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m14: {weight: 1.0, bias: -1.29599558683313e-05, std: 0.0003984213207681605}
    postcondition:
      m14: [0.013486860984495704, 0.017367328880739424]
  kettle_contact:
    pre: [0.022727272727272728, 0.9772727272727273]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0002325040688212044, 0.9997674959311789]
    postcondition: {m14: 1}
  kettle_weight:
    pre: [0.021739130434782608, 0.021739130434782608, 0.9347826086956522, 0.021739130434782608]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m14:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00023239600278875206, 0.9762956077155474, 0.023239600278875207, 0.00023239600278875206]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m14: 1}
  hand_distance:
    pre: {mean: 0.224327572884841, std: 0.02917652572386773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m14: {weight: 0.9930835987757801, bias: 0.0027285671221753635, std: 0.0018375466267085713}
    postcondition:
      m14: [0.14252007581991483, 0.3084891251946641]
  hand_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  hand_weight:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
