format: skilligent.affordance/1
name: aff21
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: 00000+000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 39
  primitives: {m24: 39}
  fixed:
    m24: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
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
    pre: {mean: 0.03938975792886149, std: 0.007689073599844554}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m24: {weight: 1.0, bias: 7.989044360767109e-06, std: 0.002241168301703248}
    postcondition:
      m24: [0.01527446692842719, 0.06352102701801732]
  teabag_contact:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.0013985387866172398, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m24: {weight: 1.0, bias: 0.00036361808313942364, std: 0.001936690208596171}
    postcondition:
      m24: [-0.005364218170535225, 0.008888531910048552]
  cup_contact:
    pre: [0.024390243902439025, 0.975609756097561]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00024993751562109475, 0.9997500624843789]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.9523809523809523, 0.023809523809523808, 0.023809523809523808]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m24:
      - [0.024987506246876564, 0.9497751124437781, 0.02523738130934533]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m24: 1}
  kettle_distance:
    pre: {mean: 0.22766941249737108, std: 0.0034655123561654036}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m24: {weight: 1.0, bias: -0.0009997703685836838, std: 0.001689712434363246}
    postcondition:
      m24: [0.2144958909856888, 0.238843393271886]
  kettle_contact:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.9302325581395349, 0.023255813953488372, 0.023255813953488372, 0.023255813953488372]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9992505620784413, 0.00024981264051961036, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.2541025423998551, std: 0.03465782587298854}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m24: {weight: 0.990718106283429, bias: 0.0001095325658130835, std: 0.002157632376174572}
    postcondition:
      m24: [0.1490777421638233, 0.3546293021841811]
  hand_contact:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.975609756097561, 0.024390243902439025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_cup_distance:
    pre: {mean: 0.038371536295877993, std: 0.006924033504307612}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -6.56661304697206e-05, std: 0.0005011237962397151}
    postcondition:
      m24: [0.016963639246089332, 0.059648101084727206]
  teabag_kettle_distance:
    pre: {mean: 0.2414307800792825, std: 0.0070338133195171045}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.0011977204053626818, std: 0.0016790439885215234}
    postcondition:
      m24: [0.22079368151026033, 0.2596724378375792]
  teabag_hand_distance:
    pre: {mean: 0.27640974812260327, std: 0.037500696790048346}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.002425396269851446, std: 0.0018496811346364926}
    postcondition:
      m24: [0.16380485819497245, 0.3841638455105312]
  cup_kettle_distance:
    pre: {mean: 0.22812468429644533, std: 0.0033613905159030613}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.0007926744013619034, std: 0.0012719918427542502}
    postcondition:
      m24: [0.21682834653651178, 0.23783567325365512]
  cup_hand_distance:
    pre: {mean: 0.2550945787422489, std: 0.034809075733306584}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.0021751851413716896, std: 0.0015280335005953402}
    postcondition:
      m24: [0.1502240108211051, 0.35561477638064937]
  kettle_hand_distance:
    pre: {mean: 0.27435104140325184, std: 0.042654699111245226}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 1.2096584417902861e-10, std: 0.0001}
    postcondition:
      m24: [0.14707137870845594, 0.40163070433997944]
