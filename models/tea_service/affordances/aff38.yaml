format: skilligent.affordance/1
name: aff38
action: m08
actions: [m08]
action_prior: [1.0]
cluster:
  pattern: -00-00-00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m08: 6}
  fixed:
    m08: [kettle_distance, teabag_cup_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
    pre: {mean: 0.3474104044097195, std: 0.04386435869694888}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m08: {weight: 0.9931999312766807, bias: -0.06791535832484094, std: 0.020321365109853277}
    postcondition:
      m08: [0.13337558633039867, 0.420889676588994]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_distance:
    pre: {mean: 0.3415612341853842, std: 0.05047543514091699}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m08: {weight: 1.0, bias: -0.06939447551908624, std: 0.00967044090206936}
    postcondition:
      m08: [0.10842816106008632, 0.4359053562725096]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_weight:
    pre: [0.7777777777777778, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m08:
      - [0.9971509971509972, 0.0014245014245014246, 0.0014245014245014246]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m08: 0}
  kettle_distance:
    pre: {mean: 0.14802052270511531, std: 0.010235436847329006}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m08: {weight: 0.0, bias: 0.017350845931008482, std: 0.007368010798599226}
    postcondition:
      m08: [-0.005762283172133582, 0.04046397503415054]
  kettle_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  kettle_weight:
    pre: [0.7, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 0}
  hand_distance:
    pre: {mean: 0.36437604927436057, std: 0.05110122219217834}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m08: {weight: 0.9594475290548905, bias: 0.0015376051165513587, std: 0.00292541984787881}
    postcondition:
      m08: [0.20429484839797193, 0.4979797620812674]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_cup_distance:
    pre: {mean: 0.03522477519213397, std: 0.005976091951383259}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 6.384373118689957e-05, std: 0.0001}
    postcondition:
      m08: [0.017686357556679477, 0.05289088028996225]
  teabag_kettle_distance:
    pre: {mean: 0.27416145389488206, std: 0.04783140752609352}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -2.6705583951564898e-05, std: 0.0001}
    postcondition:
      m08: [0.13155857403002627, 0.41671092259183473]
  teabag_hand_distance:
    pre: {mean: 0.24806898055697846, std: 0.03657563740180706}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -8.585937769292155e-05, std: 0.0001}
    postcondition:
      m08: [0.1386247998223722, 0.35734144253619876]
  cup_kettle_distance:
    pre: {mean: 0.26913798993724153, std: 0.05389181722126869}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -8.352821679732022e-06, std: 0.0001}
    postcondition:
      m08: [0.10829822239964598, 0.42996105183147754]
  cup_hand_distance:
    pre: {mean: 0.24433425501630615, std: 0.019535649730714116}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 6.719459096526936e-06, std: 0.0001}
    postcondition:
      m08: [0.1860294234910039, 0.3026525254598015]
  kettle_hand_distance:
    pre: {mean: 0.3554554502634118, std: 0.045891726241077506}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -1.665878297899918e-07, std: 0.0001}
    postcondition:
      m08: [0.21851657301600316, 0.49239399433516096]
