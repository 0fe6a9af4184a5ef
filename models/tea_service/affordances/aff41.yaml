format: skilligent.affordance/1
name: aff41
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 000+00+00-00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 16
  primitives: {m25: 16}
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
    pre: {mean: 0.03886858842638721, std: 0.008980430642861869}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: 0.00010282457241640101, std: 0.00013414298931775163}
    postcondition:
      m25: [0.02121982042554025, 0.05672300557206699]
  teabag_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.0020420603021597257, std: 0.0018824660375575731}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: 0.002654044536257277, std: 0.0019913942614613305}
    postcondition:
      m25: [-0.0010408774076622034, 0.01043308708449621]
  cup_contact:
    pre: [0.05555555555555555, 0.9444444444444444]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0005878894767783657, 0.9994121105232215]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.047619047619047616, 0.047619047619047616, 0.8095238095238095, 0.047619047619047616, 0.047619047619047616]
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
      - [0.0005868544600938966, 0.0005868544600938966, 0.9976525821596243, 0.0005868544600938966, 0.0005868544600938966]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m25: 2}
  kettle_distance:
    pre: {mean: 0.2197354624302938, std: 0.015456273941637792}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: 0.11548043299835345, std: 0.0323717607167752}
    postcondition:
      m25: [0.2815352817158978, 0.38889650914139673]
  kettle_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.85, 0.05, 0.05, 0.05]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9982384028185552, 0.0005871990604815031, 0.0005871990604815031, 0.0005871990604815031]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.22817643231441756, std: 0.03266175829622797}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {bias: -0.10193019014590879, std: 0.03268364665847641}
    postcondition:
      m25: [0.12520296906941394, 0.1272895152676036]
  hand_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
