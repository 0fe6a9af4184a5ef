format: skilligent.affordance/1
name: aff31
action: m08
actions: [m08]
action_prior: [1.0]
cluster:
  pattern: -00-00-00000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 32
  primitives: {m08: 32}
  fixed:
    m08: [kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.33323275321250034, std: 0.03958753510603772}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m08: {weight: 0.960273672662489, bias: -0.04588598720334133, std: 0.021052256138229388}
    postcondition:
      m08: [0.1440971578271, 0.4041201473238185]
  teabag_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_distance:
    pre: {mean: 0.320620958188124, std: 0.03290542464413022}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m08: {weight: 1.0, bias: -0.05471857401364886, std: 0.01648900940414993}
    postcondition:
      m08: [0.13548199074761377, 0.3963227776013364]
  cup_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_weight:
    pre: [0.9428571428571428, 0.02857142857142857, 0.02857142857142857]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m08:
      - [0.9993943064809208, 0.00030284675953967297, 0.00030284675953967297]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m08: 0}
  kettle_distance:
    pre: {mean: 0.13142763715288686, std: 0.01512073441061681}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m08: {weight: 0.0, bias: 0.015696574357426708, std: 0.002836788517230795}
    postcondition:
      m08: [0.004628739296677287, 0.02676440941817613]
  kettle_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  kettle_weight:
    pre: [0.9166666666666666, 0.027777777777777776, 0.027777777777777776, 0.027777777777777776]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.9990917347865579, 0.00030275507114744176, 0.00030275507114744176, 0.00030275507114744176]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 0}
  hand_distance:
    pre: {mean: 0.3522320918348808, std: 0.03373661524977091}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m08: {weight: 0.9774592484794121, bias: 0.009959231605606722, std: 0.0046429272672644465}
    postcondition:
      m08: [0.2544658541941552, 0.45403764056756585]
  hand_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  hand_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_cup_distance:
    pre: {mean: 0.03769167075223111, std: 0.004463991444167312}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 6.181153652806226e-05, std: 0.00032338880298438415}
    postcondition:
      m08: [0.024728042516287102, 0.050778922061231246]
  teabag_kettle_distance:
    pre: {mean: 0.2697471040088284, std: 0.04475105034748697}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -2.9774318431321015e-05, std: 0.0001}
    postcondition:
      m08: [0.13611068779856053, 0.40332397158223365]
  teabag_hand_distance:
    pre: {mean: 0.2618640310696849, std: 0.037141551188954514}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -2.950886504688062e-05, std: 0.00012296052968984678}
    postcondition:
      m08: [0.15102967509623869, 0.3726393693130373]
  cup_kettle_distance:
    pre: {mean: 0.26247013865071667, std: 0.045168440520150725}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -3.1404122846391547e-06, std: 0.0001}
    postcondition:
      m08: [0.12768361404513423, 0.3972503824317298]
  cup_hand_distance:
    pre: {mean: 0.2504314958193592, std: 0.03283027736278102}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 1.1846419448440643e-07, std: 0.0001}
    postcondition:
      m08: [0.152467579236227, 0.3483956493308803]
  kettle_hand_distance:
    pre: {mean: 0.3579318504199103, std: 0.0337428885814147}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -1.6203348056874345e-07, std: 0.0001}
    postcondition:
      m08: [0.2572442297042673, 0.4586191470685922]
