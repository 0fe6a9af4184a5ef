format: skilligent.affordance/1
name: aff32
action: m23
actions: [m23]
action_prior: [1.0]
cluster:
  pattern: 0000++000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 10
  primitives: {m23: 10}
  fixed:
    m23: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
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
    pre: {mean: 0.03553060940885451, std: 0.010317609560809638}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m23: {weight: 1.0, bias: -0.00030085846043369886, std: 0.002241168301703248}
    postcondition:
      m23: [0.0032179782783960387, 0.06724152361844557]
  teabag_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  teabag_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  cup_distance:
    pre: {mean: 0.0014389758446050297, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m23: {weight: 1.0, bias: 0.0006747959670847794, std: 0.001936690208596171}
    postcondition:
      m23: [-0.005293287019497368, 0.009520830642876987]
  cup_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.09082652134423251, 0.9091734786557675]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 1}
  cup_weight:
    pre: [0.8461538461538461, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m23:
      - [0.09074410163339383, 0.6361161524500908, 0.2731397459165154]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m23: 1}
  kettle_distance:
    pre: {mean: 0.22769277540365956, std: 0.0019101458716371316}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m23: {weight: 1.0, bias: -0.00014798344428509913, std: 0.001689712434363246}
    postcondition:
      m23: [0.2196865579847514, 0.23540302593399748]
  kettle_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  kettle_weight:
    pre: [0.7857142857142857, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m23:
      - [0.9972801450589303, 0.0009066183136899366, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m23: 0}
  hand_distance:
    pre: {mean: 0.2539668521969709, std: 0.029795935176706926}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m23: {weight: 1.0, bias: -6.114287148566433e-05, std: 0.002157632376174572}
    postcondition:
      m23: [0.16448936545828105, 0.3433220531926895]
  hand_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  hand_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m23:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m23: 0}
  teabag_cup_distance:
    pre: {mean: 0.03499732760384955, std: 0.008984194681543468}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: -0.00034008994263190105, std: 0.001261453162305895}
    postcondition:
      m23: [0.0062974807655358615, 0.06301699455689944]
  teabag_kettle_distance:
    pre: {mean: 0.23826444141041744, std: 0.011412450530486269}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: -0.00041383213298132603, std: 0.002720240096384968}
    postcondition:
      m23: [0.20250003405691558, 0.27320118449795666]
  teabag_hand_distance:
    pre: {mean: 0.26778079423497053, std: 0.030644935342132324}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 0.00012499847261218943, std: 0.0009905172346351214}
    postcondition:
      m23: [0.1759468203912456, 0.3598647650239199]
  cup_kettle_distance:
    pre: {mean: 0.22809413334848533, std: 0.0017974395880735814}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: -0.0003535962730025183, std: 0.0022056446744733813}
    postcondition:
      m23: [0.22051237578372648, 0.23496869836723902]
  cup_hand_distance:
    pre: {mean: 0.2548399506522498, std: 0.02996535329202158}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: -0.00014764028668981521, std: 0.0002922930661431315}
    postcondition:
      m23: [0.1649175668837351, 0.3444670538473849]
  kettle_hand_distance:
    pre: {mean: 0.3371568320696861, std: 0.02657613503987539}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m23: {weight: 1.0, bias: 3.0774396087007716e-09, std: 0.0001}
    postcondition:
      m23: [0.2578545191194215, 0.41645915117483]
