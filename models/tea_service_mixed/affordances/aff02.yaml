format: skilligent.affordance/1
name: aff02
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 0000000++000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 19
  primitives: {m02: 19}
  fixed:
    m02: [cup_distance, kettle_distance, hand_distance]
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
    pre: {mean: 0.36989486727335236, std: 0.12483268470212056}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m02: {weight: 1.0, bias: -0.00044644015333043867, std: 0.0016902735538046332}
    postcondition:
      m02: [-0.009386907648468668, 0.7482837618885123]
  teabag_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.2746764481441291, std: 0.0411647682031953}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m02: {weight: 1.0, bias: -0.0003968346223671251, std: 0.001571591942086076}
    postcondition:
      m02: [0.14924666202825743, 0.3993125650152666]
  cup_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.8333333333333334, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9980039920159678, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.014034343384631854, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m02: {weight: 1.0, bias: -0.0020360307289703735, std: 0.0006798201127340255}
    postcondition:
      m02: [0.009763364236043143, 0.014233261075279818]
  kettle_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.04997501249375313, 0.9500249875062469]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  kettle_weight:
    pre: [0.8695652173913043, 0.043478260869565216, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.04992511233150275, 0.05042436345481778, 0.10034947578632052, 0.7993010484273589]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 3}
  hand_distance:
    pre: {mean: 0.3583853632181339, std: 0.031069170715730482}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m02: {weight: 1.0, bias: 0.00032126041156777267, std: 0.0016327628702873399}
    postcondition:
      m02: [0.2644055080730846, 0.45300773918631887]
  hand_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.12410214264478824, std: 0.12332135820239906}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -2.1242924846730896e-06, std: 0.0001}
    postcondition:
      m02: [-0.24965008583092868, 0.4978501225355358]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.10032946185967605, std: 0.1380340993698816}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -7.997799335415365e-07, std: 0.0001}
    postcondition:
      m02: [-0.3180087503650373, 0.5186660745245223]
  teabag_kettle_distance:
    pre: {mean: 0.3669249194311018, std: 0.12564382827617077}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 7.003282063995277e-05, std: 0.001373818329806683}
    postcondition:
      m02: [-0.013532793609027038, 0.7475226981125107]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.35314650179020074, std: 0.1274874584266316}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -8.314319131687213e-05, std: 0.0014408642384720607}
    postcondition:
      m02: [-0.03307832887203882, 0.7392050460698065]
  teabag_hand_distance:
    pre: {mean: 0.31697632424175776, std: 0.09079355918344924}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -3.6474104962100205e-06, std: 0.0001}
    postcondition:
      m02: [0.04179957398415263, 0.5921457796783705]
  cup_kettle_distance:
    pre: {mean: 0.2719859168088543, std: 0.04238007735361121}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 6.450349291892143e-05, std: 0.001404088332967353}
    postcondition:
      m02: [0.14398242804469571, 0.40011841255885083]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2639062202547075, std: 0.0436654582984216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -7.208283510734548e-05, std: 0.0014421121150489937}
    postcondition:
      m02: [0.1318799292212534, 0.3957883456179469]
  cup_hand_distance:
    pre: {mean: 0.24591222982128655, std: 0.03320721230282974}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -8.840775661106707e-08, std: 0.0001}
    postcondition:
      m02: [0.1452690919679398, 0.34655519085912023]
  kettle_hand_distance:
    pre: {mean: 0.3621793897349526, std: 0.030685205191590532}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.00017125233451862517, std: 0.0008319386099831982}
    postcondition:
      m02: [0.26928740280126173, 0.4547288719996063]
