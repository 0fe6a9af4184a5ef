format: skilligent.affordance/1
name: aff64
action: m21
actions: [m21]
action_prior: [1.0]
cluster:
  pattern: +00+00-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m21: 11, m00: 1}
  fixed:
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.09997866167068029, std: 0.03501003934345322}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m21: {weight: 1.0, bias: 0.04819102870334379, std: 0.02114282695121058}
    postcondition:
      m21: [0.022420055655988896, 0.2739193250920592]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_distance:
    pre: {mean: 0.08546876137365277, std: 0.005122378688981965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m21: {weight: 0.0, bias: 0.13361846229743402, std: 0.019002077610971703}
    postcondition:
      m21: [0.07563551840839369, 0.19160140618647434]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_weight:
    pre: [0.75, 0.0625, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m21:
      - [0.9966777408637875, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m21: 0}
  kettle_distance:
    pre: {mean: 0.25647477548945097, std: 0.038299789471473986}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m21: {weight: 0.77671588621796, bias: 0.03163351329518748, std: 0.009850959920498344}
    postcondition:
      m21: [0.13582351653034846, 0.3258595751337089]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0}
  hand_distance:
    pre: {mean: 0.21942014371659482, std: 0.03619005561834772}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m21: {weight: 0.8573415047939054, bias: 0.012108987810871363, std: 0.011286861555200603}
    postcondition:
      m21: [0.09991846176583268, 0.3005355062480708]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.037209136632713614, std: 0.004838920045184255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 9.300647358492817e-05, std: 0.00014282595700777103}
    postcondition:
      m21: [0.023035813696223463, 0.05156847251637362]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0022327434119769622, std: 0.000997177199412178}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 6.178722796776823e-05, std: 0.00011192450257951431}
    postcondition:
      m21: [-0.0007743179675718222, 0.005363379247461281]
  teabag_kettle_distance:
    pre: {mean: 0.2705292623603543, std: 0.03683338555620517}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -2.5951299465521892e-05, std: 0.0001}
    postcondition:
      m21: [0.15891196354465986, 0.3820946585771178]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.25603145586838494, std: 0.03869762804815869}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -1.1850609657274278e-05, std: 0.0001}
    postcondition:
      m21: [0.1388256836656815, 0.3732135268517738]
  teabag_hand_distance:
    pre: {mean: 0.2678384583149056, std: 0.0471812761682127}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -6.82454958934118e-05, std: 0.00014027151180556367}
    postcondition:
      m21: [0.124627699890339, 0.4109127257476853]
  cup_kettle_distance:
    pre: {mean: 0.26385920816444597, std: 0.038328466911685816}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 1.9099269437207087e-06, std: 0.0001}
    postcondition:
      m21: [0.14768595796297662, 0.38003627821980274]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.25557104344756215, std: 0.03945931386062355}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 2.1253943950891054e-06, std: 0.0001}
    postcondition:
      m21: [0.1359696024142138, 0.3751767352697006]
  cup_hand_distance:
    pre: {mean: 0.25759140960976656, std: 0.03673681839913882}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -7.847692830442227e-06, std: 0.0001}
    postcondition:
      m21: [0.1462057971375597, 0.3689613266963126]
  kettle_hand_distance:
    pre: {mean: 0.3265572392782547, std: 0.03650068051088258}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 5.600645751714272e-08, std: 0.0001}
    postcondition:
      m21: [0.21593280586075486, 0.4371817847086697]
