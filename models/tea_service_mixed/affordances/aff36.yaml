format: skilligent.affordance/1
name: aff36
action: m17
actions: [m17]
action_prior: [1.0]
cluster:
  pattern: 00++00-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 19
  primitives: {m17: 19}
  fixed:
    m17: [teabag_distance, kettle_distance, teabag_cup_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.008448182728285833, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m17: {weight: 1.0, bias: 0.0017947300279031074, std: 0.0023698498505316553}
    postcondition:
      m17: [0.0016150300498250208, 0.01887079546255286]
  teabag_contact:
    pre: [0.047619047619047616, 0.9523809523809523]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0004997501249375312, 0.9995002498750624]
    postcondition: {m17: 1}
  teabag_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.04997501249375313, 0.9500249875062469]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1}
  cup_distance:
    pre: {mean: 0.25939510353890094, std: 0.05544188500027989}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m17: {weight: 0.9736034794179815, bias: 0.01774827791931533, std: 0.003193159679891479}
    postcondition:
      m17: [0.10627738031151077, 0.43431512622604274]
  cup_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  cup_weight:
    pre: [0.8333333333333334, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m17:
      - [0.9980039920159678, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m17: 0}
  kettle_distance:
    pre: {mean: 0.5039237451239265, std: 0.06599555346525758}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m17: {weight: 1.0, bias: -0.013951772251581595, std: 0.0014669500254923674}
    postcondition:
      m17: [0.28812951051323576, 0.691814435231454]
  kettle_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  kettle_weight:
    pre: [0.8695652173913043, 0.043478260869565216, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9985022466300547, 0.0004992511233150274, 0.0004992511233150274, 0.0004992511233150274]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0}
  hand_distance:
    pre: {mean: 0.4293191207371974, std: 0.04367140360540632}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m17: {weight: 1.0, bias: -0.044594669818641006, std: 0.008121266509443769}
    postcondition:
      m17: [0.23230764769628873, 0.537141254140824]
  hand_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  hand_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.2612473541451325, std: 0.05569426655873223}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.009467146191869745, std: 0.007144892336742263}
    postcondition:
      m17: [0.10678292273896853, 0.43464607793503607]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.2569339570177018, std: 0.05663748451743983}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.0014917099874635982, std: 0.005931133350711452}
    postcondition:
      m17: [0.090343701083026, 0.4205407929774504]
  teabag_kettle_distance:
    pre: {mean: 0.5059240938797399, std: 0.06619371052614924}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.013298799802961862, std: 0.005719954083095403}
    postcondition:
      m17: [0.2919476391545498, 0.6933029489990062]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.4933346107213625, std: 0.06787963531732885}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.001400190288003624, std: 0.006010559161503149}
    postcondition:
      m17: [0.2920185066636132, 0.6918503342031045]
  teabag_hand_distance:
    pre: {mean: 0.43330475910805955, std: 0.04359599078639623}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.0446749858587204, std: 0.008615238391523655}
    postcondition:
      m17: [0.23535837294361364, 0.5419011735550647]
  cup_kettle_distance:
    pre: {mean: 0.2579838147581074, std: 0.037680997106575714}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 7.828185015417389e-10, std: 0.0001}
    postcondition:
      m17: [0.1437821088067111, 0.37218552227514073]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.24949885267384442, std: 0.03879906218605749}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 9.694943400715884e-10, std: 0.0001}
    postcondition:
      m17: [0.13190859439185887, 0.36708911289481866]
  cup_hand_distance:
    pre: {mean: 0.2588653967517128, std: 0.03718555818833471}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m17: [0.1461652539078892, 0.37156553959553634]
  kettle_hand_distance:
    pre: {mean: 0.3337113169671638, std: 0.04273361979685034}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 1.9846204483902296e-08, std: 0.0001}
    postcondition:
      m17: [0.2041965086938439, 0.4632261649328926]
