format: skilligent.affordance/1
name: aff54
action: m16
actions: [m16]
action_prior: [1.0]
cluster:
  pattern: -+0000+00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m16: 3}
  fixed:
    m16: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0016902735538046332}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001571591942086076}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0006798201127340255}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0016327628702873399}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_cup_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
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
- [a, Y_teabag_cup_horizontal_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_kettle_horizontal_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_kettle_horizontal_distance]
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
- [Z_teabag_cup_horizontal_distance, S_teabag_cup_horizontal_distance]
- [S_teabag_cup_horizontal_distance, Y_teabag_cup_horizontal_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_kettle_horizontal_distance, S_teabag_kettle_horizontal_distance]
- [S_teabag_kettle_horizontal_distance, Y_teabag_kettle_horizontal_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_kettle_horizontal_distance, S_cup_kettle_horizontal_distance]
- [S_cup_kettle_horizontal_distance, Y_cup_kettle_horizontal_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.02549881224256324, std: 0.0037097574369916583}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m16: {weight: 1.0, bias: -0.017908079812166692, std: 0.0035149812297038353}
    postcondition:
      m16: [0.002433863057405705, 0.01274760180338739]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.24937655860349128, 0.7506234413965087]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_distance:
    pre: {mean: 0.3115519720518784, std: 0.04813468435681616}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m16: {weight: 1.0, bias: 0.0017699493382086577, std: 0.001571591942086076}
    postcondition:
      m16: [0.1669313189562117, 0.45971252382396244]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_weight:
    pre: [0.5, 0.125, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m16:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m16: 0}
  kettle_distance:
    pre: {mean: 0.5221556996121377, std: 0.009613984384813565}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m16: {weight: 1.0, bias: 0.0032243927164003297, std: 0.0006798201127340255}
    postcondition:
      m16: [0.49605628585738226, 0.5547038987996937]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 0}
  hand_distance:
    pre: {mean: 0.4584278378048982, std: 0.026855072324782726}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m16: {weight: 0.9955661414614214, bias: 0.00817030367771752, std: 0.0016327628702873399}
    postcondition:
      m16: [0.38338446201864423, 0.5457466125806406]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.3145012625525934, std: 0.04827154829467904}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0009875914738631624, std: 0.0018319833482606364}
    postcondition:
      m16: [0.16989855582345986, 0.4571287863340006]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.3110665034920262, std: 0.04877638361038111}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0010205262328822535, std: 0.0018617005073323792}
    postcondition:
      m16: [0.16490699515637833, 0.4551849593619095]
  teabag_kettle_distance:
    pre: {mean: 0.5273477624291649, std: 0.007613528732581143}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0009600940559177188, std: 0.0019592095149510618}
    postcondition:
      m16: [0.4973949440848106, 0.5553803926616837]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.51553170194189, std: 0.007786647759083559}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0010169209078564334, std: 0.002016019895112612}
    postcondition:
      m16: [0.48483038176945537, 0.5441991802986118]
  teabag_hand_distance:
    pre: {mean: 0.46690638303771376, std: 0.027813571830304713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0007829654688384738, std: 0.0012913473862895839}
    postcondition:
      m16: [0.3820693261659288, 0.5501775089718217]
  cup_kettle_distance:
    pre: {mean: 0.23671195663792324, std: 0.036890462621472456}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 8.292303677048807e-09, std: 0.0001}
    postcondition:
      m16: [0.12490618194932146, 0.34851774791113244]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.22745633395971065, std: 0.038310922128179964}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 8.664419524443781e-09, std: 0.0001}
    postcondition:
      m16: [0.11134553305514737, 0.34356715219311296]
  cup_hand_distance:
    pre: {mean: 0.24485516088912626, std: 0.017783629049252667}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m16: [0.19095676401665215, 0.29875355776160034]
  kettle_hand_distance:
    pre: {mean: 0.31170031633812983, std: 0.09184105937522088}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 1.6294608791896554e-08, std: 0.0001}
    postcondition:
      m16: [0.033353812875210054, 0.5900468523902673]
