format: skilligent.affordance/1
name: aff13
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+0000--00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 25
  primitives: {m13: 25}
  fixed:
    m13: [cup_distance, kettle_distance, teabag_cup_distance, cup_kettle_distance]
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
    pre: {mean: 0.19050903301504096, std: 0.023502923313800016}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m13: {weight: 1.0, bias: 0.03545478501483056, std: 0.005925179394083943}
    postcondition:
      m13: [0.13869319130322422, 0.3132344447565188]
  teabag_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16826999022884104, std: 0.0021942602090912304}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m13: {weight: 1.0, bias: 0.031402849359874925, std: 0.001936690208596171}
    postcondition:
      m13: [0.19372788232631333, 0.20561779685111853]
  cup_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.9285714285714286, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m13:
      - [0.9992313604919292, 0.00038431975403535736, 0.00038431975403535736]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.013340219751329015, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m13: {weight: 1.0, bias: 0.0020573088505855624, std: 0.001689712434363246}
    postcondition:
      m13: [0.010029689789720457, 0.020765367414108695]
  kettle_contact:
    pre: [0.037037037037037035, 0.9629629629629629]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00038446751249519417, 0.9996155324875048]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.034482758620689655, 0.034482758620689655, 0.034482758620689655, 0.896551724137931]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.00038417210910487906, 0.00038417210910487906, 0.9608144448713024, 0.0384172109104879]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.2477178109362525, std: 0.023378412750849155}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m13: {weight: 0.8165571589570041, bias: 0.015957809185983707, std: 0.014421518318545217}
    postcondition:
      m13: [0.14626465900075675, 0.2902024632135199]
  hand_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_cup_distance:
    pre: {mean: 0.03879576663713999, std: 0.004263525916506281}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 5.696866205029266e-06, std: 0.0001}
    postcondition:
      m13: [0.02611055971304678, 0.05149236729364326]
  teabag_kettle_distance:
    pre: {mean: 0.17776523207171674, std: 0.023263223536370406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.035063631923882975, std: 0.0067338459434523}
    postcondition:
      m13: [0.1255151922711591, 0.3001425357200404]
  teabag_hand_distance:
    pre: {mean: 0.27387827458857605, std: 0.029010308777291646}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -2.5918335970128713e-05, std: 0.0001}
    postcondition:
      m13: [0.18717571183028947, 0.36052900067492233]
  cup_kettle_distance:
    pre: {mean: 0.1556435792057087, std: 0.0024291162828572284}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0, bias: 0.18647227521510196, std: 0.0005275459798466449}
    postcondition:
      m13: [0.18484252505619625, 0.18810202537400766]
  cup_hand_distance:
    pre: {mean: 0.25752268541533985, std: 0.027697833466215457}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -8.847199469226296e-06, std: 0.0001}
    postcondition:
      m13: [0.17482676858235907, 0.3402009078493821]
  kettle_hand_distance:
    pre: {mean: 0.2460870025614731, std: 0.023921374780412643}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.8560415153017821, bias: 0.005271735088507546, std: 0.01369751183584372}
    postcondition:
      m13: [0.14241720297572935, 0.28944764833887954]
