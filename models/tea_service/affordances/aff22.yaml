format: skilligent.affordance/1
name: aff22
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 000000+00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 30
  primitives: {m25: 30}
  fixed:
    m25: [teabag_distance, cup_distance, hand_distance, teabag_cup_distance, cup_hand_distance]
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
    pre: {mean: 0.039431365621750786, std: 0.007626269822107799}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m25: {weight: 1.0, bias: 0.00032268904763462105, std: 0.002241168301703248}
    postcondition:
      m25: [0.015305232400767903, 0.06420287693800293]
  teabag_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.001713587571575299, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m25: {weight: 1.0, bias: 0.0026914774742885644, std: 0.001936690208596171}
    postcondition:
      m25: [-0.005799671414432428, 0.014609801506160154]
  cup_contact:
    pre: [0.03125, 0.96875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003224766204450177, 0.999677523379555]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.030303030303030304, 0.9090909090909091, 0.06060606060606061]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m25:
      - [0.9803921568627451, 0.00980392156862745, 0.00980392156862745]
      - [0.0003331112591605596, 0.9993337774816787, 0.0003331112591605596]
      - [0.0049504950495049506, 0.0049504950495049506, 0.9900990099009901]
    postcondition: {m25: 1}
  kettle_distance:
    pre: {mean: 0.22662149345693852, std: 0.003982077409275476}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m25: {weight: 1.0, bias: 0.12410414357390932, std: 0.03524943052258991}
    postcondition:
      m25: [0.2470514750378011, 0.4543997990238944]
  kettle_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.9117647058823529, 0.029411764705882353, 0.029411764705882353, 0.029411764705882353]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9990331936835319, 0.00032226877215597806, 0.00032226877215597806, 0.00032226877215597806]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.25432600394005095, std: 0.03626366501640551}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m25: {weight: 0.0, bias: 0.1252844957191922, std: 0.002157632376174572}
    postcondition:
      m25: [0.11681181274879598, 0.13375717868958842]
  hand_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03837168872804034, std: 0.00691920196536611}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 2.6401324861075744e-05, std: 0.0008305008823475564}
    postcondition:
      m25: [0.016501630288181156, 0.06029454981762166]
  teabag_kettle_distance:
    pre: {mean: 0.24008133784773197, std: 0.0074126049300622466}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.3303222554792563, std: 0.037627527897513995}
    postcondition:
      m25: [0.21804295621090625, 0.4426015547476064]
  teabag_hand_distance:
    pre: {mean: 0.2768470772849175, std: 0.038026587938231445}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.08948685071705503, std: 0.017942221578625423}
    postcondition:
      m25: [0.03594656978307486, 0.1430271316510352]
  cup_kettle_distance:
    pre: {mean: 0.22684335772600284, std: 0.0037814302532841065}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.3488826348261492, std: 0.03551951298226301}
    postcondition:
      m25: [0.2428934908819862, 0.45487177877031215]
  cup_hand_distance:
    pre: {mean: 0.2552856635622348, std: 0.03643103968034939}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.12409034561246397, std: 0.0018853013634286884}
    postcondition:
      m25: [0.11844890318756268, 0.12973178803736526]
  kettle_hand_distance:
    pre: {mean: 0.29660267155199593, std: 0.03872414556490886}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 4.1923442099337886e-08, std: 0.0001}
    postcondition:
      m25: [0.18105158375195102, 0.41215384319892495]
