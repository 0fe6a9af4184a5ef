format: skilligent.affordance/1
name: aff54
action: m23
actions: [m23]
action_prior: [1.0]
cluster:
  pattern: '000000000000'
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 19
  primitives: {m23: 14, m18: 2, m19: 2, m12: 1}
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
    pre: {mean: 0.04122969616851123, std: 0.0030806744741016627}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {bias: -4.074624392677361e-05, std: 0.00012369970081103167}
    postcondition:
      m23: [0.03504564349524385, 0.04733225635392506]
  teabag_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  teabag_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  cup_distance:
    pre: {mean: 0.0014621995993224118, std: 0.00015111750130010083}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {bias: -8.389300827935503e-05, std: 0.00011482686397798201}
    postcondition:
      m23: [0.0010708871559351647, 0.0016857260261509482]
  cup_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  cup_weight:
    pre: [0.7894736842105263, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m23:
      - [0.9973404255319149, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m23: 0}
  kettle_distance:
    pre: {mean: 0.2216185441044647, std: 0.018434057327174024}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {bias: 6.524041535220713e-05, std: 0.00017517115305863256}
    postcondition:
      m23: [0.18564996348579266, 0.25771760555384116]
  kettle_contact:
    pre: [0.8125, 0.1875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.003322259136212625, 0.9966777408637875]
    postcondition: {m23: 0}
  kettle_weight:
    pre: [0.8333333333333334, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m23:
      - [0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m23: 0}
  hand_distance:
    pre: {mean: 0.2586989976816922, std: 0.029767975180487613}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {bias: 6.925377160182735e-05, std: 0.00011866002872617624}
    postcondition:
      m23: [0.20048170091394557, 0.31705480199264247]
  hand_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  hand_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
