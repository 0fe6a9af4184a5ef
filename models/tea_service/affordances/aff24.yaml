format: skilligent.affordance/1
name: aff24
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: 0000--000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 44
  primitives: {m27: 44}
  fixed:
    m27: [teabag_distance, cup_distance, hand_distance, teabag_cup_distance, teabag_hand_distance, cup_hand_distance]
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
    pre: {mean: 0.042505241971434626, std: 0.003465541453229479}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m27: {weight: 1.0, bias: 0.00520465059111442, std: 0.002241168301703248}
    postcondition:
      m27: [0.029784588562450493, 0.06563519656264762]
  teabag_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.007893272415698793, std: 0.0036105990430862216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m27: {weight: 1.0, bias: -0.0001470747794444311, std: 0.003154092588107108}
    postcondition:
      m27: [0.0017661507266300601, 0.013726244545878664]
  cup_contact:
    pre: [0.021739130434782608, 0.9782608695652174]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9777827149522328, 0.022217285047767165]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.02127659574468085, 0.9361702127659575, 0.0425531914893617]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m27:
      - [0.9803921568627451, 0.00980392156862745, 0.00980392156862745]
      - [0.9770558836892322, 0.02271694684234439, 0.0002271694684234439]
      - [0.5, 0.0049504950495049506, 0.49504950495049505]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.3147561806379608, std: 0.04411811623892164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m27: {weight: 1.0, bias: -0.0021586203280287044, std: 0.001689712434363246}
    postcondition:
      m27: [0.18032068692253933, 0.4448744336973248]
  kettle_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.9375, 0.020833333333333332, 0.020833333333333332, 0.020833333333333332]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9993337774816791, 0.00022207417277370645, 0.00022207417277370645, 0.00022207417277370645]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.06847107417970821, std: 0.002157632376174572}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m27: {weight: 1.0, bias: -0.000558425127715831, std: 0.002157632376174572}
    postcondition:
      m27: [0.06133557995278208, 0.0744897181512027]
  hand_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.040371847775829604, std: 0.0033741710037805493}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: 8.591430156924708e-06, std: 0.00011114590003075215}
    postcondition:
      m27: [0.030302856029717006, 0.05045802238225605]
  teabag_kettle_distance:
    pre: {mean: 0.29598925114724267, std: 0.049694246939770426}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.00206040783476574, std: 0.004487355463537287}
    postcondition:
      m27: [0.15451230502929314, 0.43334538159566083]
  teabag_hand_distance:
    pre: {mean: 0.02932473882622584, std: 0.009041790834519536}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.007614467085695984, std: 0.001919261514887138}
    postcondition:
      m27: [-0.005199681601819665, 0.04862022508287937]
  cup_kettle_distance:
    pre: {mean: 0.31171834865324904, std: 0.047050224944343036}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.0027703744755693425, std: 0.004297039658161824}
    postcondition:
      m27: [0.17655225046365763, 0.4413436978917017]
  cup_hand_distance:
    pre: {mean: 0.06770194119190526, std: 0.0013705741152303828}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.007400087038727543, std: 0.0014122205131241214}
    postcondition:
      m27: [0.05977644964848264, 0.060827258657872765]
  kettle_hand_distance:
    pre: {mean: 0.2904432177599061, std: 0.046831173692250996}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -6.363287795675309e-09, std: 0.0001}
    postcondition:
      m27: [0.1507012012272902, 0.4301852215659466]
