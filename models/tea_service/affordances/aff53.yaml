format: skilligent.affordance/1
name: aff53
action: m17
actions: [m17]
action_prior: [1.0]
cluster:
  pattern: 000-00000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m17: 3, m12: 1}
  fixed:
    m17: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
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
    pre: {mean: 0.2348562320139416, std: 0.002241168301703248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m17: {weight: 1.0, bias: -0.00861785400258185, std: 0.002241168301703248}
    postcondition:
      m17: [0.21895812002193552, 0.23351863600078396]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  cup_distance:
    pre: {mean: 0.2482294565531283, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m17: {weight: 1.0, bias: -0.011917421221467042, std: 0.001936690208596171}
    postcondition:
      m17: [0.23045394873566521, 0.24217012192765724]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.16666666666666666, 0.16666666666666666]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m17:
      - [0.9950248756218907, 0.0024875621890547268, 0.0024875621890547268]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m17: 0}
  kettle_distance:
    pre: {mean: 0.015337616286069973, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m17: {weight: 1.0, bias: -1.372670139676048e-05, std: 0.001689712434363246}
    postcondition:
      m17: [0.010079997497646287, 0.02056778167170014]
  kettle_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m17: 1}
  kettle_weight:
    pre: [0.14285714285714285, 0.5714285714285714, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.9925558312655088, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 1}
  hand_distance:
    pre: {mean: 0.20771877442035516, std: 0.015356107950885354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m17: {weight: 0.9825742821785752, bias: 0.007233887343526794, std: 0.002157632376174572}
    postcondition:
      m17: [0.16584676471706783, 0.25681926131217353]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.03192012558304962, std: 0.0008984914854302818}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 9.466808586581592e-08, std: 0.0001}
    postcondition:
      m17: [0.029223271222209562, 0.03461716928006143]
  teabag_kettle_distance:
    pre: {mean: 0.22226443094390738, std: 0.0012705695081348433}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.008207615748962024, std: 0.0005110737015138057}
    postcondition:
      m17: [0.21167213526874343, 0.21644149512114727]
  teabag_hand_distance:
    pre: {mean: 0.2002286267518318, std: 0.019075845753410803}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -1.1514777230788494e-07, std: 0.0001}
    postcondition:
      m17: [0.1433055104321539, 0.2571515127759651]
  cup_kettle_distance:
    pre: {mean: 0.2346548568124034, std: 0.0003570016626073939}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 0.0, bias: 0.2229922785155666, std: 0.0002773709130056004}
    postcondition:
      m17: [0.22206324709292813, 0.22392130993820508]
  cup_hand_distance:
    pre: {mean: 0.21796245649627324, std: 0.018054710581778297}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -1.3972213039337156e-07, std: 0.0001}
    postcondition:
      m17: [0.16408770319947094, 0.27183693034881484]
  kettle_hand_distance:
    pre: {mean: 0.2029699849917966, std: 0.014758693571140824}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.004672375333908602, std: 0.0004140425259118621}
    postcondition:
      m17: [0.16475841941816963, 0.2505263012332407]
