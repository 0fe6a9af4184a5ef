format: skilligent.affordance/1
name: aff58
action: m15
actions: [m15]
action_prior: [1.0]
cluster:
  pattern: -00000+00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m15: 6}
  fixed:
    m15: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.027705564418407883, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m15: {weight: 1.0, bias: -0.017585634179099013, std: 0.0016902735538046332}
    postcondition:
      m15: [0.004274462334956922, 0.01596539814366083]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_distance:
    pre: {mean: 0.30307613567433705, std: 0.03960896887340448}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m15: {weight: 0.9953679163578317, bias: 0.0031549949567959055, std: 0.001571591942086076}
    postcondition:
      m15: [0.18524196428743822, 0.42441254895405045]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m15:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m15: 0}
  kettle_distance:
    pre: {mean: 0.5327583826121317, std: 0.011195479180290754}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m15: {weight: 1.0, bias: 0.003226416879176223, std: 0.0006798201127340255}
    postcondition:
      m15: [0.5017677356799309, 0.570201863302685]
  kettle_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  kettle_weight:
    pre: [0.7, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m15:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m15: 0}
  hand_distance:
    pre: {mean: 0.45313995580369376, std: 0.024249318663846612}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m15: {weight: 0.9809902613327979, bias: 0.014601436768086756, std: 0.0016327628702873399}
    postcondition:
      m15: [0.3868520389148201, 0.5314026019497495]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_cup_distance:
    pre: {mean: 0.30528592590682296, std: 0.03933214544515455}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 2.346572935962854e-11, std: 0.0001}
    postcondition:
      m15: [0.1860800588110565, 0.424491793049521]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.3017536391976044, std: 0.03976038258889}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.1812499010530194, 0.4222573773421894]
  teabag_kettle_distance:
    pre: {mean: 0.5365988640599534, std: 0.010782100614849612}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -5.37114325238619e-09, std: 0.0001}
    postcondition:
      m15: [0.5039197007937998, 0.5692780165838204]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5249886897705435, std: 0.011016352952649893}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -5.527119669353671e-09, std: 0.0001}
    postcondition:
      m15: [0.49159959802239583, 0.5583777704644518]
  teabag_hand_distance:
    pre: {mean: 0.46275206036648037, std: 0.02349618877150461}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 6.428917583474932e-11, std: 0.0001}
    postcondition:
      m15: [0.3915405913753743, 0.5339635294861649]
  cup_kettle_distance:
    pre: {mean: 0.24939263250258983, std: 0.03200397351914935}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.7208294326535405e-09, std: 0.0001}
    postcondition:
      m15: [0.15239645245889383, 0.346388809104627]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2406373892070576, std: 0.03320694518893666}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.7869839913364771e-09, std: 0.0001}
    postcondition:
      m15: [0.1399953326306149, 0.34127944220953244]
  cup_hand_distance:
    pre: {mean: 0.24817200992705293, std: 0.026346681370350067}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.16832151017226468, 0.3280225096818412]
  kettle_hand_distance:
    pre: {mean: 0.3261737344107269, std: 0.05057287730597073}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 7.39898212143153e-09, std: 0.0001}
    postcondition:
      m15: [0.17290022450517759, 0.47944725911424035]
