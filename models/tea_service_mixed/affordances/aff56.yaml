format: skilligent.affordance/1
name: aff56
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: 000000---000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m11: 5, m10: 1}
  fixed:
    m11: [cup_distance, kettle_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.3243260569151462, std: 0.10854948868183507}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m11: {weight: 1.0, bias: -0.0034969787062264445, std: 0.0016902735538046332}
    postcondition:
      m11: [-0.010744184062805806, 0.6524023404806454]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.2358479412935564, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m11: {weight: 1.0, bias: -0.0033950994480205334, std: 0.001571591942086076}
    postcondition:
      m11: [0.22762610652842438, 0.23727957716264728]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.6, 0.1, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.01557670330794, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m11: {weight: 1.0, bias: -0.003411536720685192, std: 0.0006798201127340255}
    postcondition:
      m11: [0.010034702208747583, 0.014295630965762042]
  kettle_contact:
    pre: [0.14285714285714285, 0.8571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8336106489184693, 0.1663893510815308]
    postcondition: {m11: 0}
  kettle_weight:
    pre: [0.1111111111111111, 0.6666666666666666, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.8308457711442787, 0.1658374792703151, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 0}
  hand_distance:
    pre: {mean: 0.27226809325645296, std: 0.04879769938241758}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m11: {weight: 0.9972366837813568, bias: 0.002714483210083918, std: 0.0016327628702873399}
    postcondition:
      m11: [0.12664076519084205, 0.4218196620664025]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_cup_distance:
    pre: {mean: 0.10680287251979884, std: 0.09414361525549299}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -9.063368865400157e-07, std: 0.0001}
    postcondition:
      m11: [-0.17851474113672525, 0.3921186735025498]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.08347083962881637, std: 0.1107016771062565}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 3.3761084031602195e-06, std: 0.0001}
    postcondition:
      m11: [-0.252013773808335, 0.41896220528277406]
  teabag_kettle_distance:
    pre: {mean: 0.311010596027549, std: 0.10913146991269607}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.00578444919458897, std: 0.0020727099945509315}
    postcondition:
      m11: [-0.015174466744292014, 0.648764557188568]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.29147105038811716, std: 0.11092851471193538}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.00944715608016788, std: 0.001438671338319742}
    postcondition:
      m11: [-0.03396482305842613, 0.6358012359949963]
  teabag_hand_distance:
    pre: {mean: 0.32035187615723093, std: 0.11182057768245733}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -2.9173540011695477e-06, std: 0.0001}
    postcondition:
      m11: [-0.01854972815642536, 0.6592476457628849]
  cup_kettle_distance:
    pre: {mean: 0.22245290463565287, std: 0.00044714252199320683}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.0061060260309874215, std: 0.0008712118603780384}
    postcondition:
      m11: [0.22497594605803112, 0.23214191527524952]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.20965561003888894, std: 0.00027129993533502354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.009467349923827756, std: 0.0014337250858277217}
    postcondition:
      m11: [0.21538666810631713, 0.22285925181911637]
  cup_hand_distance:
    pre: {mean: 0.25534067755305856, std: 0.0403981988755542}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -1.6577295425257432e-08, std: 0.0001}
    postcondition:
      m11: [0.13290396938864407, 0.3777773525628823]
  kettle_hand_distance:
    pre: {mean: 0.2689225958122803, std: 0.04727852719866338}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.008530824340440469, std: 0.0026818734085425856}
    postcondition:
      m11: [0.13132720453214405, 0.4235796357732976]
