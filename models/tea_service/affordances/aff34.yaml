format: skilligent.affordance/1
name: aff34
action: m01
actions: [m01, m17]
action_prior: [0.9090909090909091, 0.09090909090909091]
cluster:
  pattern: '-00000000000000000'
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 42
  primitives: {m01: 39, m17: 3}
  fixed:
    m01: [teabag_distance]
    m17: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance, kettle_hand_distance]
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
    pre: {mean: 0.04469624968590584, std: 0.06212959635523761}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m01: {weight: 1.0, bias: -0.017444233092005986, std: 0.002241168301703248}
      m17: {weight: 1.0, bias: -0.009817103373375602, std: 0.002241168301703248}
    postcondition:
      m01: [0.0025837529323931973, 0.017871387782221283]
      m17: [0.2464949076473647, 0.26589898712910376]
  teabag_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m17: 0}
  teabag_weight:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m17: 0}
  cup_distance:
    pre: {mean: 0.29493068375123394, std: 0.04436516742495557}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m01: {weight: 0.9929979625670587, bias: 0.003830250050075379, std: 0.001936690208596171}
      m17: {weight: 1.0, bias: -0.007525857776899042, std: 0.001936690208596171}
    postcondition:
      m01: [0.17138736225879175, 0.4298661811798316]
      m17: [0.2298968155661558, 0.24198735455642664]
  cup_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m17: 0}
  cup_weight:
    pre: [0.9555555555555556, 0.022222222222222223, 0.022222222222222223]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m01:
      - [0.9995002498750626, 0.00024987506246876566, 0.00024987506246876566]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m17:
      - [0.9950248756218907, 0.0024875621890547268, 0.0024875621890547268]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m01: 0, m17: 0}
  kettle_distance:
    pre: {mean: 0.500680438749003, std: 0.14145851586585326}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m01: {weight: 0.9922749294104649, bias: 0.007280936939921929, std: 0.001689712434363246}
      m17: {weight: 1.0, bias: -0.00010542974319598455, std: 0.001689712434363246}
    postcondition:
      m01: [0.42501122660336654, 0.6573176593572574]
      m17: [0.009642865898173338, 0.020161100687729652]
  kettle_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m01: 0, m17: 1}
  kettle_weight:
    pre: [0.8695652173913043, 0.08695652173913043, 0.021739130434782608, 0.021739130434782608]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9992505620784413, 0.00024981264051961036, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m17:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.9925558312655088, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0, m17: 1}
  hand_distance:
    pre: {mean: 0.43698557813091743, std: 0.03700344283742782}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m01: {weight: 0.9848561326501739, bias: 0.013380109703293218, std: 0.002157632376174572}
      m17: {weight: 0.952357734128383, bias: 0.019026301970815323, std: 0.002157632376174572}
    postcondition:
      m01: [0.3722059160802992, 0.5296357972999831]
      m17: [0.320712616505398, 0.36933377382720606]
  hand_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m17: 0}
  hand_weight:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.28384935767057273, std: 0.0796131811509404}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.7442701058452023e-10, std: 0.0001}
      m17: {weight: 1.0, bias: -1.7286638070064992e-09, std: 0.0001}
    postcondition:
      m01: [0.1748023084171214, 0.4302304316097503]
      m17: [0.04054898539490759, 0.04180741010957245]
  teabag_kettle_distance:
    pre: {mean: 0.5224991676854762, std: 0.0845293793024712}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -4.5197074416414296e-09, std: 0.0001}
      m17: {weight: 1.0, bias: -0.009632737083872486, std: 0.0002079892978892456}
    postcondition:
      m01: [0.4284014862849649, 0.6582289745218818]
      m17: [0.23516791604987275, 0.24934719697431335]
  teabag_hand_distance:
    pre: {mean: 0.4442859736765725, std: 0.04886970796248691}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 3.2923413995078477e-10, std: 0.0001}
      m17: {weight: 1.0, bias: 6.672996229658186e-08, std: 0.0001}
    postcondition:
      m01: [0.37753918668686126, 0.5337462023918594]
      m17: [0.2159150488504233, 0.37738229809024915]
  cup_kettle_distance:
    pre: {mean: 0.2628614176219378, std: 0.0449593593509871}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.2645074204255862e-09, std: 0.0001}
      m17: {weight: 1.0, bias: -0.007236692683880784, std: 0.00013016316571897598}
    postcondition:
      m01: [0.12895698100528355, 0.40179397559653884]
      m17: [0.220410608681323, 0.22547329641867625]
  cup_hand_distance:
    pre: {mean: 0.2523712712734094, std: 0.03524866418341933}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0, std: 0.0001}
      m17: {weight: 1.0, bias: 3.471715152395897e-08, std: 0.0001}
    postcondition:
      m01: [0.14459739554679124, 0.3569302928535299]
      m17: [0.19355201976936282, 0.35298369611622765]
  kettle_hand_distance:
    pre: {mean: 0.35307481208961133, std: 0.037436099922269775}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.1144437982133436e-08, std: 0.0001}
      m17: {weight: 1.0, bias: 0.002997436033831735, std: 0.00031068435733275083}
    postcondition:
      m01: [0.23917986366692412, 0.4694211887472933]
      m17: [0.32212351190868377, 0.3581527070386569]
