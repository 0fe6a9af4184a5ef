format: skilligent.affordance/1
name: aff71
action: m21
actions: [m21]
action_prior: [1.0]
cluster:
  pattern: +00+00-00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m21: 5, m00: 1}
  fixed:
    m21: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.08227948579116073, std: 0.03563551851663289}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m21: {weight: 0.7491226020869935, bias: 0.06877571592536291, std: 0.010248689542215451}
    postcondition:
      m21: [0.04344662305744024, 0.21737965378179386]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_distance:
    pre: {mean: 0.08403387649579577, std: 0.0070812827651814455}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m21: {weight: 1.0, bias: 0.047879759240509426, std: 0.013645357460198298}
    postcondition:
      m21: [0.08111510247454642, 0.182712168998064]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_weight:
    pre: [0.6, 0.1, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m21:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m21: 0}
  kettle_distance:
    pre: {mean: 0.27006480932607124, std: 0.03828895775225372}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m21: {weight: 0.8512466589046832, bias: 0.017083921700491493, std: 0.007086460840449559}
    postcondition:
      m21: [0.14584392848829775, 0.3481074481657821]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0}
  hand_distance:
    pre: {mean: 0.19718493522949695, std: 0.04058827800405863}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m21: {weight: 1.0, bias: 0.0005819786585686993, std: 0.004193773934519273}
    postcondition:
      m21: [0.0716265370484381, 0.3239072907276932]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.03483443994073639, std: 0.00623792053717635}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 0.00046660601367225983, std: 0.001120025791389029}
    postcondition:
      m21: [0.018661901747620144, 0.051940190161197164]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0022950798871268175, std: 0.0018225336166697247}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 0.00011643329255038217, std: 0.0001}
    postcondition:
      m21: [-0.0030812098821774133, 0.007904236241531814]
  teabag_kettle_distance:
    pre: {mean: 0.27801841366327573, std: 0.031806226788633006}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 4.4669523186147145e-05, std: 0.0001}
    postcondition:
      m21: [0.1816214844368827, 0.3745046819360412]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.26770008050448013, std: 0.038977195939736295}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 0.00013660761605837067, std: 0.00014504135659548062}
    postcondition:
      m21: [0.14968277083492035, 0.3859906054061568]
  teabag_hand_distance:
    pre: {mean: 0.2310880124195009, std: 0.03937392146232227}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -0.0001789684988753315, std: 0.0002789096363119648}
    postcondition:
      m21: [0.11087275848486577, 0.35094532935638534]
  cup_kettle_distance:
    pre: {mean: 0.27550226171869535, std: 0.036102371815398986}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 7.098945364343856e-05, std: 0.00015995584723286674}
    postcondition:
      m21: [0.1662251912783705, 0.38492131106630717]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.26761188379930523, std: 0.037129851881830066}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 7.338175042667094e-05, std: 0.00016630085842501255}
    postcondition:
      m21: [0.15522261539618631, 0.38014791570327766]
  cup_hand_distance:
    pre: {mean: 0.23002217750833837, std: 0.03336492193813426}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 4.718671499331917e-06, std: 0.0001}
    postcondition:
      m21: [0.12903337323773148, 0.3310204191219439]
  kettle_hand_distance:
    pre: {mean: 0.32335826598645917, std: 0.04388491542087527}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 4.3290807716367397e-08, std: 0.0001}
    postcondition:
      m21: [0.1903541849911799, 0.45636243356335376]
