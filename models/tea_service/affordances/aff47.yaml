format: skilligent.affordance/1
name: aff47
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: -000--000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m27: 6}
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
    pre: {mean: 0.018231292222706492, std: 0.002241168301703248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m27: {weight: 1.0, bias: -0.010638048574280844, std: 0.002241168301703248}
    postcondition:
      m27: [-0.0027073354435736873, 0.017893822740424982]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.011315137761979602, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m27: {weight: 1.0, bias: -0.003449732117740673, std: 0.001936690208596171}
    postcondition:
      m27: [0.0020153411023956045, 0.01371547018608226]
  cup_contact:
    pre: [0.125, 0.875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8573466476462197, 0.14265335235378032]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.1111111111111111, 0.7777777777777778, 0.1111111111111111]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m27:
      - [0.9803921568627451, 0.00980392156862745, 0.00980392156862745]
      - [0.8561253561253561, 0.14245014245014245, 0.0014245014245014246]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.2932405447523813, std: 0.04538418496460498}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m27: {weight: 0.9981640973020157, bias: -0.0015835413520845591, std: 0.001689712434363246}
    postcondition:
      m27: [0.15583022499668367, 0.4264070595893713]
  kettle_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.7, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.0686073527767812, std: 0.002157632376174572}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m27: {weight: 1.0, bias: -0.0005471733085479213, std: 0.002157632376174572}
    postcondition:
      m27: [0.06158658380478016, 0.07453377513168644]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.015335685032769475, std: 0.0024952741645909277}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -3.349771719212408e-05, std: 0.00015251668279931796}
    postcondition:
      m27: [0.00750205807261914, 0.023102316558535563]
  teabag_kettle_distance:
    pre: {mean: 0.2989692247007891, std: 0.050909526657379515}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.003310551751715527, std: 0.006708109701241998}
    postcondition:
      m27: [0.15867450093332308, 0.432642844964824]
  teabag_hand_distance:
    pre: {mean: 0.08334067312057057, std: 0.0020830653325442975}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.007988678430998784, std: 0.0011281869005877467}
    postcondition:
      m27: [0.06764558605839147, 0.0830584033207521]
  cup_kettle_distance:
    pre: {mean: 0.29164281559237165, std: 0.050898806812872635}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.8839398285006745, bias: 0.029932012906171465, std: 0.0052675043964262105}
    postcondition:
      m27: [0.15255692638392251, 0.42289650022477]
  cup_hand_distance:
    pre: {mean: 0.06828938990963583, std: 0.0009686129787191662}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.007975326695801399, std: 0.0010316571938070176}
    postcondition:
      m27: [0.059772080048967065, 0.060856046378701796]
  kettle_hand_distance:
    pre: {mean: 0.2686814349415238, std: 0.04724734843785646}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -8.120337444128545e-09, std: 0.0001}
    postcondition:
      m27: [0.1276975775564378, 0.4096652760859349]
