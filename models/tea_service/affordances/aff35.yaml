format: skilligent.affordance/1
name: aff35
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 00000++00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m25: 12}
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
    pre: {mean: 0.03928720605739917, std: 0.008037646971012913}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m25: {weight: 1.0, bias: 0.00012144021648322183, std: 0.002472717351181521}
    postcondition:
      m25: [0.013907348762449236, 0.06490994378531556]
  teabag_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.001406317114614005, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m25: {weight: 1.0, bias: 0.0022235184599425657, std: 0.0015947032180664686}
    postcondition:
      m25: [-0.003562900321712885, 0.010822571470826027]
  cup_contact:
    pre: [0.07142857142857142, 0.9285714285714286]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0007686395080707148, 0.9992313604919293]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.7647058823529411, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m25:
      - [0.07668711656441718, 0.0007668711656441718, 0.9210122699386504, 0.0007668711656441718, 0.0007668711656441718]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m25: 2}
  kettle_distance:
    pre: {mean: 0.22031169248525248, std: 0.017041964123426227}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m25: {weight: 0.0, bias: 0.3537642102369618, std: 0.03196586890166535}
    postcondition:
      m25: [0.25836497108450346, 0.44916344938942016]
  kettle_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.8125, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9976976208749041, 0.0007674597083653109, 0.0007674597083653109, 0.0007674597083653109]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.25289789223018294, std: 0.03325116116339769}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m25: {weight: 0.0, bias: 0.12574699028290862, std: 0.0018375466267085713}
    postcondition:
      m25: [0.11928384850394232, 0.1322101320618749]
  hand_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03822215294994543, std: 0.007396430644056557}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -5.020960751903232e-05, std: 0.00016394274175031507}
    postcondition:
      m25: [0.015592276116466786, 0.060751610568386016]
  teabag_kettle_distance:
    pre: {mean: 0.23447511676827404, std: 0.015847798850138317}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.1290644466139802, bias: 0.3032677123991571, std: 0.028173463035449396}
    postcondition:
      m25: [0.24923970985114247, 0.4178205173280633]
  teabag_hand_distance:
    pre: {mean: 0.2747403966266461, std: 0.038386723027597776}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.08942501442423317, std: 0.016692582491828943}
    postcondition:
      m25: [0.039613464379416576, 0.13923656446904978]
  cup_kettle_distance:
    pre: {mean: 0.2207104920280557, std: 0.01689121645949528}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.35158031048256727, std: 0.03199908701927075}
    postcondition:
      m25: [0.25609583460873236, 0.4470647863564022]
  cup_hand_distance:
    pre: {mean: 0.25386142034842324, std: 0.03337811476462352}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.12452867856608159, std: 0.001099174011658696}
    postcondition:
      m25: [0.12122176708128414, 0.12783559005087902]
  kettle_hand_distance:
    pre: {mean: 0.30377294183771997, std: 0.035522036808428616}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 4.012405617713025e-08, std: 0.0001}
    postcondition:
      m25: [0.19777670643544537, 0.40976925748810694]
