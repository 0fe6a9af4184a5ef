format: skilligent.affordance/1
name: aff51
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: 0000000+0000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m10: 3}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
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
    pre: {mean: 0.2486348049468811, std: 0.03285642815797508}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m10: {weight: 0.9938197944806055, bias: 0.0011524399281351294, std: 0.002472717351181521}
    postcondition:
      m10: [0.15053577421307282, 0.3459654871492671]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.23071248696601612, std: 0.03605902637654098}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m10: {weight: 0.9966636788757133, bias: 0.0004978045622104632, std: 0.0015947032180664686}
    postcondition:
      m10: [0.12309583108917635, 0.3377852900794739]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.013061468315559571, std: 0.00048267957895590965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m10: {weight: 1.0, bias: -0.0008991451830860474, std: 0.00043447260216902405}
    postcondition:
      m10: [0.010817275528295514, 0.013507370736651531]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.24937655860349128, 0.7506234413965087]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 0}
  hand_distance:
    pre: {mean: 0.36488394767953514, std: 0.03358831197678885}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m10: {weight: 0.9932101533849025, bias: 0.002638163953261774, std: 0.0018375466267085713}
    postcondition:
      m10: [0.26534838221945656, 0.46474082897202684]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.041074836590717, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -4.364325789651957e-09, std: 0.0001}
    postcondition:
      m10: [0.040742458417321895, 0.041407206035460525]
  teabag_kettle_distance:
    pre: {mean: 0.24299034251888532, std: 0.0333979839036247}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -0.00019703919127242453, std: 0.00016684311888926347}
    postcondition:
      m10: [0.14256062655214363, 0.3430259801030822]
  teabag_hand_distance:
    pre: {mean: 0.25239745083700754, std: 0.02481980190733334}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9999993097769349, bias: 1.0997563379411268e-07, std: 0.0001}
    postcondition:
      m10: [0.17833589134940575, 0.32645888185479266]
  cup_kettle_distance:
    pre: {mean: 0.22697814015370463, std: 0.03653379867443331}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -0.0002239003102228095, std: 0.00021008660255426658}
    postcondition:
      m10: [0.11708084558265372, 0.33642763410430987]
  cup_hand_distance:
    pre: {mean: 0.22732326369584463, std: 0.026176459860263877}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9999983572735022, bias: 3.274906989203519e-07, std: 0.0001}
    postcondition:
      m10: [0.14921363696332945, 0.30543279854985994]
  kettle_hand_distance:
    pre: {mean: 0.36731084639763, std: 0.03343251735604395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.990505547528854, bias: 0.0032774776757352, std: 0.00013563765453709003}
    postcondition:
      m10: [0.26828553123286053, 0.4659162861673524]
