format: skilligent.affordance/1
name: aff36
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: +00+00+00000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 34
  primitives: {m19: 34}
  fixed:
    m19: [cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance, cup_kettle_distance]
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
    pre: {mean: 0.2432796467583377, std: 0.01321192034778734}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m19: {weight: 1.0, bias: 0.024274129454167404, std: 0.00654657614284294}
    postcondition:
      m19: [0.21064574954082704, 0.324461802884183]
  teabag_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_weight:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_distance:
    pre: {mean: 0.2343850945199788, std: 0.0029591399127330397}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m19: {weight: 1.0, bias: 0.02190120029496697, std: 0.0022708576039301613}
    postcondition:
      m19: [0.24850281470249086, 0.26406977492740064]
  cup_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.9459459459459459, 0.02702702702702703, 0.02702702702702703]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m19:
      - [0.9994288977727014, 0.0002855511136493433, 0.0002855511136493433]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.01764124219975173, std: 0.007545334839730337}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m19: {weight: 0.15746971400116166, bias: 0.06491883841699835, std: 0.0029455479814724803}
    postcondition:
      m19: [0.05583651116271876, 0.07955708839891817]
  kettle_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  kettle_weight:
    pre: [0.9210526315789473, 0.02631578947368421, 0.02631578947368421, 0.02631578947368421]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9991435912075366, 0.0002854695974878676, 0.0002854695974878676, 0.0002854695974878676]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  hand_distance:
    pre: {mean: 0.28134479438271354, std: 0.05408934775818417}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m19: {weight: 0.9924259185275438, bias: -0.0023815158712589286, std: 0.002157632376174572}
    postcondition:
      m19: [0.11641973391295837, 0.43724496632093857]
  hand_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.0377200218630191, std: 0.004575401656689667}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -1.6259789211884859e-06, std: 0.0001}
    postcondition:
      m19: [0.024058927225564193, 0.051377864542631636]
  teabag_kettle_distance:
    pre: {mean: 0.23616950715919588, std: 0.011546545666217073}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -2.8295441015407276e-06, std: 0.0001}
    postcondition:
      m19: [0.20171600146128252, 0.27061735376890617]
  teabag_hand_distance:
    pre: {mean: 0.25155973021267497, std: 0.03432420002572558}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -9.429082262422705e-07, std: 0.0001}
    postcondition:
      m19: [0.1491399845493258, 0.3539775900595716]
  cup_kettle_distance:
    pre: {mean: 0.22807243743089306, std: 0.003574300901595275}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -4.748537502607463e-06, std: 0.0001}
    postcondition:
      m19: [0.21739242041376503, 0.2387429573730158]
  cup_hand_distance:
    pre: {mean: 0.24053819038409122, std: 0.028644012173711174}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -4.274239417131734e-07, std: 0.0001}
    postcondition:
      m19: [0.1550659334839884, 0.32600959243631056]
  kettle_hand_distance:
    pre: {mean: 0.28488104775441775, std: 0.05309174371753417}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -5.8323772196204685e-06, std: 0.0001}
    postcondition:
      m19: [0.12645357118629774, 0.4432968595680985]
