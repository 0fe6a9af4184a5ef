format: skilligent.affordance/1
name: aff54
action: m03
actions: [m03]
action_prior: [1.0]
cluster:
  pattern: 00+000-00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m03: 12}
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
    pre: {mean: 0.007853715553050306, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m03: {weight: 1.0, bias: 0.0021134363495764696, std: 0.002472717351181521}
    postcondition:
      m03: [0.001456150818258591, 0.018478152986994963]
  teabag_contact:
    pre: [0.07142857142857142, 0.9285714285714286]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0007686395080707148, 0.9992313604919293]
    postcondition: {m03: 1}
  teabag_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.07686395080707148, 0.9231360491929285]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1}
  cup_distance:
    pre: {mean: 0.3013163083671068, std: 0.042546111014196614}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m03: {weight: 0.9817662354958966, bias: 0.008048845097908708, std: 0.0015947032180664686}
    postcondition:
      m03: [0.17898513726371, 0.4287569084502978]
  cup_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_weight:
    pre: [0.7647058823529411, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.9969325153374233, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0}
  kettle_distance:
    pre: {mean: 0.5317368165087946, std: 0.03018307384932973}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m03: {weight: 1.0, bias: -0.01644414453236213, std: 0.0017020315408922447}
    postcondition:
      m03: [0.4212432886791149, 0.6093420552737501]
  kettle_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  kettle_weight:
    pre: [0.8125, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9976976208749041, 0.0007674597083653109, 0.0007674597083653109, 0.0007674597083653109]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0}
  hand_distance:
    pre: {mean: 0.44693561754683625, std: 0.024396487927934894}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m03: {weight: 1.0, bias: -0.03801398584143184, std: 0.005794643364741642}
    postcondition:
      m03: [0.3287671316378901, 0.4890761317729186]
  hand_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  hand_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  teabag_cup_distance:
    pre: {mean: 0.3018587256665929, std: 0.042462010980326176}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9327403570209051, bias: 0.022942607441393384, std: 0.00430657303648316}
    postcondition:
      m03: [0.18561881798380264, 0.4233780279952507]
  teabag_kettle_distance:
    pre: {mean: 0.5326371805353846, std: 0.030297828144244667}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.014873869746839971, std: 0.005787955363236847}
    postcondition:
      m03: [0.4226899500742864, 0.6128366715028026]
  teabag_hand_distance:
    pre: {mean: 0.4498713833930384, std: 0.024466921454257492}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.03735139492169933, std: 0.008421911663925408}
    postcondition:
      m03: [0.3235680687672424, 0.5014719081754356]
  cup_kettle_distance:
    pre: {mean: 0.247881827348589, std: 0.04005303856529517}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 8.825520242857396e-09, std: 0.0001}
    postcondition:
      m03: [0.12836536371021456, 0.3673983086380038]
  cup_hand_distance:
    pre: {mean: 0.26261386275050397, std: 0.024521178289446638}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9999999999999998, bias: 5.551115123125783e-17, std: 0.0001}
    postcondition:
      m03: [0.18944338576881614, 0.3357843397321918]
  kettle_hand_distance:
    pre: {mean: 0.3494214785640877, std: 0.03866714613081118}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 2.1589457143330233e-08, std: 0.0001}
    postcondition:
      m03: [0.23404041221889157, 0.46480258808819797]
