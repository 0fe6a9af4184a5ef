format: skilligent.affordance/1
name: aff76
action: m15
actions: [m15]
action_prior: [1.0]
cluster:
  pattern: '-00000000000000000000'
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m15: 11, m05: 1}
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
    pre: {mean: 0.027793840783596268, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m15: {weight: 1.0, bias: -0.012984294323041745, std: 0.0030411032811559335}
    postcondition:
      m15: [0.0033391885475797436, 0.026279904373529304]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_distance:
    pre: {mean: 0.30213451504991357, std: 0.037726496805344664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m15: {weight: 1.0, bias: 0.0008347379994986854, std: 0.001571591942086076}
    postcondition:
      m15: [0.18852240710366103, 0.41741609899516346]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_weight:
    pre: [0.75, 0.0625, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m15:
      - [0.9966777408637875, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m15: 0}
  kettle_distance:
    pre: {mean: 0.5379472668658329, std: 0.039128611008929434}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m15: {weight: 1.0, bias: 0.0019442158185191834, std: 0.0006798201127340255}
    postcondition:
      m15: [0.4207297558333616, 0.6590532095353425]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m15:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m15: 0}
  hand_distance:
    pre: {mean: 0.4381951232815512, std: 0.03504447297597986}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m15: {weight: 1.0, bias: 0.004594363447580493, std: 0.0016327628702873399}
    postcondition:
      m15: [0.33544435165093844, 0.5501346218073249]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_cup_distance:
    pre: {mean: 0.3052167346803482, std: 0.03668030237751016}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 2.4393436765473613e-11, std: 0.0001}
    postcondition:
      m15: [0.19404788489590974, 0.41638558451357344]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.3016655912825616, std: 0.03726217469619403}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.18873324460961222, 0.414597937955511]
  teabag_kettle_distance:
    pre: {mean: 0.5427140893177913, std: 0.038110235493717136}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.0159682186448229e-10, std: 0.0001}
    postcondition:
      m15: [0.42721148894681804, 0.6582166894855709]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5311812078059367, std: 0.03902487680566112}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.5223024356232756e-10, std: 0.0001}
    postcondition:
      m15: [0.4129065769420999, 0.649455838365313]
  teabag_hand_distance:
    pre: {mean: 0.4490796684878284, std: 0.0335345805545019}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 6.603152368323994e-11, std: 0.0001}
    postcondition:
      m15: [0.34744464300292044, 0.5507146941047995]
  cup_kettle_distance:
    pre: {mean: 0.2568104094823821, std: 0.04010074571916139}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 2.1914506371184025e-09, std: 0.0001}
    postcondition:
      m15: [0.1352751200185225, 0.3783457033291431]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.24827169424144335, std: 0.04128723757224873}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 2.2599426345455823e-09, std: 0.0001}
    postcondition:
      m15: [0.12314046813032153, 0.37340292487245047]
  cup_hand_distance:
    pre: {mean: 0.23440507601153024, std: 0.0352747701320653}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.12749601168989394, 0.34131414033316654]
  kettle_hand_distance:
    pre: {mean: 0.3248086262233114, std: 0.04022014091920381}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 9.687996183060932e-09, std: 0.0001}
    postcondition:
      m15: [0.20291149942552855, 0.44670577239708664]
