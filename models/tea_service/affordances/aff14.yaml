format: skilligent.affordance/1
name: aff14
action: m14
actions: [m14]
action_prior: [1.0]
cluster:
  pattern: 00000000-000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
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
    pre: {mean: 0.21930527504583375, std: 0.0324569736185688}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m14: {weight: 0.9930846912847946, bias: 0.0036923365294472543, std: 0.002472717351181521}
    postcondition:
      m14: [0.12493281593602477, 0.3180292798549072]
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
      m14: [0.19568421959717622, 0.20782986153543156]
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
      m14: [0.013401247527122354, 0.017452942338112773]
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
      m14: [0.13885835653402795, 0.31215084448055097]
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
  teabag_cup_distance:
    pre: {mean: 0.03769198658661236, std: 0.0046284742638783545}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -8.338893980036407e-05, std: 0.0005666704250858032}
    postcondition:
      m14: [0.023602890289616294, 0.05161430500400771]
  teabag_kettle_distance:
    pre: {mean: 0.20611743606009783, std: 0.032568410766527854}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.992309587484394, bias: 0.0037868501851546174, std: 0.0013437157976121364}
    postcondition:
      m14: [0.1117999144883631, 0.30483840178221944]
  teabag_hand_distance:
    pre: {mean: 0.27351370445304035, std: 0.039156277253549435}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.9991340217848157, bias: 0.0001750066908930789, std: 0.0002930705575549617}
    postcondition:
      m14: [0.1567087855739973, 0.39019492289464824]
  cup_kettle_distance:
    pre: {mean: 0.18625961526590284, std: 0.0003389908559354447}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.0022924090685179886, std: 0.0012141857445332647}
    postcondition:
      m14: [0.18458070855528452, 0.19252334011355715]
  cup_hand_distance:
    pre: {mean: 0.2607331507366298, std: 0.03182008384546708}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 1.0922376320147513e-06, std: 0.0001}
    postcondition:
      m14: [0.1657527923849707, 0.35571569356355287]
  kettle_hand_distance:
    pre: {mean: 0.22005227640793532, std: 0.029559018189977544}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.9931654136405096, bias: 0.0025778815444626796, std: 0.0004624993338145599}
    postcondition:
      m14: [0.13351462258075047, 0.30873776075062054]
