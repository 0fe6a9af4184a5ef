format: skilligent.affordance/1
name: aff49
action: m16
actions: [m16]
action_prior: [1.0]
cluster:
  pattern: 0++000000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m16: 4}
  fixed:
    m16: [teabag_distance, hand_distance, teabag_hand_distance]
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
    pre: {mean: 0.011058943918783664, std: 0.0019409824245433444}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m16: {weight: 1.0, bias: -0.00328319043027467, std: 0.0016902735538046332}
    postcondition:
      m16: [0.00262287037354683, 0.012928636603471155]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.1996007984031936, 0.8003992015968063]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.1996007984031936, 0.8003992015968063]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1}
  cup_distance:
    pre: {mean: 0.2986506237051729, std: 0.06402637466324276}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m16: {weight: 0.9984399642510319, bias: 0.0009630260591987141, std: 0.001571591942086076}
    postcondition:
      m16: [0.10533653387394531, 0.4929589543559347]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m16:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m16: 0}
  kettle_distance:
    pre: {mean: 0.5307398386935135, std: 0.0734277267253012}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m16: {weight: 1.0, bias: 0.0006733986538653286, std: 0.0006798201127340255}
    postcondition:
      m16: [0.30814988923119024, 0.7546765854635673]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 0}
  hand_distance:
    pre: {mean: 0.4585149446663792, std: 0.023908271853848743}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m16: {weight: 1.0, bias: 0.001288516284731006, std: 0.0016327628702873399}
    postcondition:
      m16: [0.38478680201640303, 0.5348201198858175]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.30044304024192275, std: 0.06323491656602395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 8.528467347272695e-06, std: 0.0013474971301161468}
    postcondition:
      m16: [0.10625403401599698, 0.4946491034025431]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.29675877629972885, std: 0.0641168477846793}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 4.0258035266499403e-05, std: 0.0013521740665792524}
    postcondition:
      m16: [0.0999388810898402, 0.4936591875801506]
  teabag_kettle_distance:
    pre: {mean: 0.5328844697544237, std: 0.07316014993199516}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -6.424600985086015e-06, std: 0.0013432701395570486}
    postcondition:
      m16: [0.3103215942456142, 0.7554344960612631]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5210037677001027, std: 0.07496032713597899}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 3.808253415001073e-05, std: 0.0013630774771896555}
    postcondition:
      m16: [0.29302992736395006, 0.7490537731045552]
  teabag_hand_distance:
    pre: {mean: 0.4639824630303015, std: 0.02426804146953715}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0001344318194473476, std: 0.000993758209416378}
    postcondition:
      m16: [0.39246320008770624, 0.535232862334002]
  cup_kettle_distance:
    pre: {mean: 0.2484505540195221, std: 0.05557782032991875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 5.50838105684015e-09, std: 0.0001}
    postcondition:
      m16: [0.08000835604970102, 0.4168927630061053]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23949539648539064, std: 0.05728700239974778}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 5.59434113617252e-09, std: 0.0001}
    postcondition:
      m16: [0.0658731205799025, 0.41311768357956113]
  cup_hand_distance:
    pre: {mean: 0.26694910880856176, std: 0.037710520782017705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m16: [0.15265794683535575, 0.3812402707817678]
  kettle_hand_distance:
    pre: {mean: 0.3410254232635411, std: 0.052149905960327966}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 1.747811276264777e-08, std: 0.0001}
    postcondition:
      m16: [0.1829723263341441, 0.49907855514916377]
