format: skilligent.affordance/1
name: aff14
action: m14
actions: [m14]
action_prior: [1.0]
cluster:
  pattern: 00000000-000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 41
  primitives: {m14: 41}
  fixed:
    m14: [cup_distance, kettle_distance, teabag_cup_distance, cup_kettle_distance]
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
    pre: {mean: 0.21894819697639628, std: 0.03271638330201953}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m14: {weight: 0.9956543910461356, bias: 0.003039425483001382, std: 0.002241168301703248}
    postcondition:
      m14: [0.12352819839904174, 0.3185441200293273]
  teabag_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_distance:
    pre: {mean: 0.19951638355096488, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m14: {weight: 1.0, bias: 0.0020942015824335536, std: 0.001936690208596171}
    postcondition:
      m14: [0.1943320125033033, 0.20888915776349365]
  cup_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_weight:
    pre: [0.9545454545454546, 0.022727272727272728, 0.022727272727272728]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m14:
      - [0.9995240361732509, 0.00023798191337458355, 0.00023798191337458355]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m14: 0}
  kettle_distance:
    pre: {mean: 0.015462801931331151, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m14: {weight: 1.0, bias: -1.53276243997863e-05, std: 0.001689712434363246}
    postcondition:
      m14: [0.010191156854351617, 0.020703791759511106]
  kettle_contact:
    pre: [0.023255813953488372, 0.9767441860465116]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00023803856224708406, 0.999761961437753]
    postcondition: {m14: 1}
  kettle_weight:
    pre: [0.022222222222222223, 0.022222222222222223, 0.9333333333333333, 0.022222222222222223]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m14:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00023792529145848207, 0.975731620271235, 0.02379252914584821, 0.00023792529145848207]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m14: 1}
  hand_distance:
    pre: {mean: 0.22738407577904257, std: 0.02747006171499067}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m14: {weight: 0.9998809508321806, bias: 0.0011972161672179464, std: 0.002157632376174572}
    postcondition:
      m14: [0.14631917690908403, 0.31078926721344324]
  hand_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  hand_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_cup_distance:
    pre: {mean: 0.037663023712045746, std: 0.004697849720226305}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 8.692439424127267e-06, std: 0.0001}
    postcondition:
      m14: [0.02367184002589445, 0.05167159227704529]
  teabag_kettle_distance:
    pre: {mean: 0.20575636408709894, std: 0.03282765434215185}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.0021226417174644396, std: 0.0013220500144569358}
    postcondition:
      m14: [0.11029268047870959, 0.3054653311304172]
  teabag_hand_distance:
    pre: {mean: 0.2760888672823433, std: 0.03690818884908542}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -1.1172269257619938e-05, std: 0.0001}
    postcondition:
      m14: [0.16591548546585305, 0.38623990456031826]
  cup_kettle_distance:
    pre: {mean: 0.18628841897539233, std: 0.0003519736156012101}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.0021272861020914476, std: 0.0013355175138961104}
    postcondition:
      m14: [0.18387914166035135, 0.19295226849461627]
  cup_hand_distance:
    pre: {mean: 0.26347505302622637, std: 0.029599015123782713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -2.8537124295467436e-06, std: 0.0001}
    postcondition:
      m14: [0.17513936436537086, 0.3518050342622227]
  kettle_hand_distance:
    pre: {mean: 0.22307500740135472, std: 0.027472164587434393}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.001072268090203611, std: 0.0006113053772259709}
    postcondition:
      m14: [0.1422824898116128, 0.3060120611715038]
