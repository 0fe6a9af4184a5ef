format: skilligent.affordance/1
name: aff17
action: m18
actions: [m18]
action_prior: [1.0]
cluster:
  pattern: 0000000--000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 45
  primitives: {m18: 45}
  fixed:
    m18: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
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
    pre: {mean: 0.2464727327560908, std: 0.01315541667109862}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m18: {weight: 0.9394927200073928, bias: 0.012166946319704323, std: 0.002241168301703248}
    postcondition:
      m18: [0.2060691575580889, 0.28138341129066974]
  teabag_contact:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_weight:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_distance:
    pre: {mean: 0.2358998460262819, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m18: {weight: 1.0, bias: -0.002265055182267824, std: 0.001936690208596171}
    postcondition:
      m18: [0.22717719439542158, 0.24009238729260654]
  cup_contact:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_weight:
    pre: [0.9583333333333334, 0.020833333333333332, 0.020833333333333332]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m18:
      - [0.9995654063450674, 0.000217296827466319, 0.000217296827466319]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m18: 0}
  kettle_distance:
    pre: {mean: 0.015123377031086103, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m18: {weight: 1.0, bias: 0.00026219650271871715, std: 0.002086842242760927}
    postcondition:
      m18: [0.006239878803784635, 0.024531268263825005]
  kettle_contact:
    pre: [0.02127659574468085, 0.9787234042553191]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9782655944359921, 0.021734405564007825]
    postcondition: {m18: 0}
  kettle_weight:
    pre: [0.02040816326530612, 0.9387755102040817, 0.02040816326530612, 0.02040816326530612]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.9778405387790572, 0.021724961981316536, 0.00021724961981316537, 0.00021724961981316537]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0}
  hand_distance:
    pre: {mean: 0.2814993899377907, std: 0.04681673005350401}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m18: {weight: 0.9949667277282531, bias: 0.0027626060590484917, std: 0.002157632376174572}
    postcondition:
      m18: [0.14368150424011275, 0.4220087616057907]
  hand_contact:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  hand_weight:
    pre: [0.9787234042553191, 0.02127659574468085]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_cup_distance:
    pre: {mean: 0.03777306230924184, std: 0.004671810272726116}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 3.0142335545090145e-06, std: 0.0001}
    postcondition:
      m18: [0.023824157984446474, 0.05172799510114622]
  teabag_kettle_distance:
    pre: {mean: 0.23304220161229605, std: 0.012302842993167033}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 0.004487716826120057, std: 0.0026008622224265743}
    postcondition:
      m18: [0.20415231122113317, 0.27090752565569903]
  teabag_hand_distance:
    pre: {mean: 0.2699504326204224, std: 0.0385143226671659}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 0.00010894617898248242, std: 0.0005049109224450626}
    postcondition:
      m18: [0.15550182298655113, 0.38461693461225854]
  cup_kettle_distance:
    pre: {mean: 0.22284113260409893, std: 0.0005340990415302149}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 0.005466465425485059, std: 0.002179423401571126}
    postcondition:
      m18: [0.2219998494884753, 0.2346153465706926]
  cup_hand_distance:
    pre: {mean: 0.2570406439464633, std: 0.032260230868967975}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 4.3450128046567607e-07, std: 0.0001}
    postcondition:
      m18: [0.1607779430713818, 0.3533042138241058]
  kettle_hand_distance:
    pre: {mean: 0.27830600866480754, std: 0.04606283890422524}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 0.00858400365487289, std: 0.002029001899431179}
    postcondition:
      m18: [0.1487163152338384, 0.4250637094055224]
