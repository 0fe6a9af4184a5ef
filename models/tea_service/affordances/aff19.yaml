format: skilligent.affordance/1
name: aff19
action: m20
actions: [m20]
action_prior: [1.0]
cluster:
  pattern: -00-00+00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 41
  primitives: {m20: 41}
  fixed:
    m20: [cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance, cup_kettle_distance]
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
    pre: {mean: 0.2692958090978597, std: 0.01820000535627572}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m20: {weight: 1.0, bias: -0.12331144238215688, std: 0.019064445965971132}
    postcondition:
      m20: [0.041523505814055825, 0.25044522761734983]
  teabag_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_distance:
    pre: {mean: 0.2565856455167103, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m20: {weight: 1.0, bias: -0.1301727242225846, std: 0.012643614941735973}
    postcondition:
      m20: [0.08872523468602203, 0.16410060790222944]
  cup_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_weight:
    pre: [0.9545454545454546, 0.022727272727272728, 0.022727272727272728]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m20:
      - [0.9995240361732509, 0.00023798191337458355, 0.00023798191337458355]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m20: 0}
  kettle_distance:
    pre: {mean: 0.06833102462972653, std: 0.0030186286836307538}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m20: {weight: 1.0, bias: 0.15703008073641067, std: 0.007687174554846056}
    postcondition:
      m20: [0.20458306799781825, 0.24613914273445606]
  kettle_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  kettle_weight:
    pre: [0.9333333333333333, 0.022222222222222223, 0.022222222222222223, 0.022222222222222223]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m20:
      - [0.9992862241256247, 0.00023792529145848207, 0.00023792529145848207, 0.00023792529145848207]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m20: 0}
  hand_distance:
    pre: {mean: 0.28521330007048773, std: 0.04814195184017308}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m20: {weight: 0.38249916358780534, bias: 0.09426291020918753, std: 0.024130540809764435}
    postcondition:
      m20: [0.11232544707549266, 0.29438807078504103]
  hand_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  hand_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.999761961437753, 0.00023803856224708406]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_cup_distance:
    pre: {mean: 0.037731277506225354, std: 0.004757073533117577}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -2.0392411500720527e-06, std: 0.0001}
    postcondition:
      m20: [0.023531180928859495, 0.05192729560129108]
  teabag_kettle_distance:
    pre: {mean: 0.23696168693239375, std: 0.011164271070881669}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 4.792474255521109e-06, std: 0.0001}
    postcondition:
      m20: [0.20367565831010337, 0.27025730050319524]
  teabag_hand_distance:
    pre: {mean: 0.2616905000472016, std: 0.036820829813268216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -3.243742265250547e-05, std: 0.00018364123634830512}
    postcondition:
      m20: [0.15175768125122063, 0.3715584439978777]
  cup_kettle_distance:
    pre: {mean: 0.2279098390936555, std: 0.0033184525168907957}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 2.2494268823630296e-08, std: 0.0001}
    postcondition:
      m20: [0.21800349393161542, 0.23781622924423315]
  cup_hand_distance:
    pre: {mean: 0.2485362671632175, std: 0.030493636638277435}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -2.890819966603396e-08, std: 0.0001}
    postcondition:
      m20: [0.15754457662797086, 0.3395278998820649]
  kettle_hand_distance:
    pre: {mean: 0.29563559550715296, std: 0.04789012131164441}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -1.9809633448513867e-08, std: 0.0001}
    postcondition:
      m20: [0.15273375027268732, 0.43853740112235173]
