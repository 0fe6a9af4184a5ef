format: skilligent.affordance/1
name: aff26
action: m03
actions: [m03]
action_prior: [1.0]
cluster:
  pattern: 00++00-00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m03: 11}
  fixed:
    m03: [teabag_distance]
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
    pre: {mean: 0.008153841506628222, std: 0.002241168301703248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m03: {weight: 1.0, bias: 0.0018424681914919509, std: 0.002241168301703248}
    postcondition:
      m03: [0.00038480655882603895, 0.01960781283741431]
  teabag_contact:
    pre: [0.07692307692307693, 0.9230769230769231]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0008326394671107411, 0.9991673605328892]
    postcondition: {m03: 1}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.08326394671107411, 0.9167360532889259]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1}
  cup_distance:
    pre: {mean: 0.24537930329370097, std: 0.06028791025376325}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m03: {weight: 0.9820163750154622, bias: 0.016391072496114857, std: 0.002555347067910254}
    postcondition:
      m03: [0.08034363982132248, 0.4343714930195071]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m03:
      - [0.9983361064891847, 0.0008319467554076539, 0.0008319467554076539]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m03: 0}
  kettle_distance:
    pre: {mean: 0.48985149907839465, std: 0.0613692685485499}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m03: {weight: 1.0, bias: -0.015843823245397758, std: 0.0033446137683077817}
    postcondition:
      m03: [0.2819458481113392, 0.6660695035546547]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0}
  hand_distance:
    pre: {mean: 0.4240913143949037, std: 0.04902355798875785}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m03: {weight: 1.0, bias: -0.04993782231453913, std: 0.011826770263726577}
    postcondition:
      m03: [0.19731520469210556, 0.5509917794686237]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  teabag_cup_distance:
    pre: {mean: 0.2462938145751976, std: 0.060977088617795334}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.011972935523772009, std: 0.003439610947633044}
    postcondition:
      m03: [0.08223295724721288, 0.4343005429507263]
  teabag_kettle_distance:
    pre: {mean: 0.49080024269743583, std: 0.06185042989731627}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.01343328145917399, std: 0.0037499715359026664}
    postcondition:
      m03: [0.28878736187713994, 0.6659465605993838]
  teabag_hand_distance:
    pre: {mean: 0.427774164673256, std: 0.049533891443064505}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.048879132830602794, std: 0.01097047158929625}
    postcondition:
      m03: [0.2048516399756215, 0.5529384237096848]
  cup_kettle_distance:
    pre: {mean: 0.2615712205921621, std: 0.039650593534161345}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.1411389025636513e-08, std: 0.0001}
    postcondition:
      m03: [0.14325562270147119, 0.3798868413056311]
  cup_hand_distance:
    pre: {mean: 0.266943588360121, std: 0.027570894617869792}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m03: [0.1846729902545965, 0.3492141864656455]
  kettle_hand_distance:
    pre: {mean: 0.3505216926148975, std: 0.029358028979789723}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 2.850833036809936e-08, std: 0.0001}
    postcondition:
      m03: [0.2629184327744716, 0.4381250094719843]
