format: skilligent.affordance/1
name: aff57
action: m11
actions: [m07, m11]
action_prior: [0.3157894736842105, 0.6842105263157895]
cluster:
  pattern: +00+00000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 18
  primitives: {m11: 12, m07: 5, m20: 1}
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
    pre: {mean: 0.23307575270839778, std: 0.10310668335666968}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m07: {weight: 0.9537258484013457, bias: 0.036688000120839934, std: 0.002472717351181521}
      m11: {weight: 0.8721920595972475, bias: 0.10038885374493021, std: 0.01937386657520152}
    postcondition:
      m07: [0.008412251452249567, 0.25476872778464194]
      m11: [0.19160612273610714, 0.5128264945510983]
  teabag_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0, m11: 0}
  teabag_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0, m11: 0}
  cup_distance:
    pre: {mean: 0.2241266965508068, std: 0.10208741610680652}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m07: {weight: 1.0, bias: 0.03207965573764887, std: 0.002942244139357247}
      m11: {weight: 0.8047769281737138, bias: 0.11342880063458671, std: 0.008302219503460561}
    postcondition:
      m07: [0.09923286042717103, 0.14028831553194096]
      m11: [0.20215034125723527, 0.4769582513080578]
  cup_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0, m11: 0}
  cup_weight:
    pre: [0.8181818181818182, 0.045454545454545456, 0.045454545454545456, 0.045454545454545456, 0.045454545454545456]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m07:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m11:
      - [0.9969325153374233, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m07: 0, m11: 0}
  kettle_distance:
    pre: {mean: 0.09317060662280935, std: 0.13189331668690285}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m07: {weight: 1.0, bias: -0.0005916702373800376, std: 0.0008329354188672405}
      m11: {weight: 1.0, bias: 0.0005756456741882054, std: 0.0003984213207681605}
    postcondition:
      m07: [0.18203358492834865, 0.39606487596125906]
      m11: [0.008205049214918485, 0.01556221032959788]
  kettle_contact:
    pre: [0.3157894736842105, 0.6842105263157895]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0007686395080707148, 0.9992313604919293]
    postcondition: {m07: 0, m11: 1}
  kettle_weight:
    pre: [0.2857142857142857, 0.047619047619047616, 0.047619047619047616, 0.6190476190476191]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m07:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m11:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0007674597083653109, 0.0007674597083653109, 0.0007674597083653109, 0.9976976208749041]
    postcondition: {m07: 0, m11: 3}
  hand_distance:
    pre: {mean: 0.3147408121024015, std: 0.09756792792205053}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m07: {weight: 1.0, bias: -0.0033651180773930367, std: 0.0018375466267085713}
      m11: {weight: 0.9514010288008965, bias: 0.017030906548635177, std: 0.002842507011691731}
    postcondition:
      m07: [0.07356521547864033, 0.2816550565909409]
      m11: [0.2456522604124175, 0.4933529254729112]
  hand_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0, m11: 0}
  hand_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0, m11: 0}
  teabag_cup_distance:
    pre: {mean: 0.03739911244456547, std: 0.004923338127735311}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9896925853155492, bias: 0.0004116864476340812, std: 0.0001}
      m11: {weight: 0.9942405203542373, bias: 0.00023339713383312288, std: 0.0001}
    postcondition:
      m07: [0.0229850171321428, 0.05214567191293596]
      m11: [0.022115988844011874, 0.052601000385233854]
  teabag_kettle_distance:
    pre: {mean: 0.2896629826794518, std: 0.05271624782323402}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -5.4245217900728006e-05, std: 0.0001}
      m11: {weight: 0.8791210512829205, bias: 0.09433246957755802, std: 0.020777315613490086}
    postcondition:
      m07: [0.1825972377260643, 0.4207778746480897]
      m11: [0.1801127588028116, 0.5090008788739164]
  teabag_hand_distance:
    pre: {mean: 0.24704013437155267, std: 0.03530131129124406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 1.239011921682076e-05, std: 0.0001}
      m11: {weight: 1.0, bias: -1.5790342454513145e-05, std: 0.0001}
    postcondition:
      m07: [0.13590905201604195, 0.3260341089276698]
      m11: [0.14703463498093094, 0.36041483975969346]
  cup_kettle_distance:
    pre: {mean: 0.2828575502315036, std: 0.050730408113089}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -2.663085291620959e-07, std: 0.0001}
      m11: {weight: 0.813304001141479, bias: 0.10657129630403077, std: 0.009327806494488597}
    postcondition:
      m07: [0.19729467756387276, 0.394682167257267]
      m11: [0.19136855511165518, 0.47297271931620377]
  cup_hand_distance:
    pre: {mean: 0.23509484103175668, std: 0.032664318699145906}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -3.836174457599873e-06, std: 0.0001}
      m11: {weight: 1.0, bias: 4.89578703527042e-06, std: 0.0001}
    postcondition:
      m07: [0.13767382924026106, 0.30273129232200147]
      m11: [0.14093291095705224, 0.3416735994106715]
  kettle_hand_distance:
    pre: {mean: 0.36778453252633886, std: 0.041854631932436145}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 0.9999996916548113, bias: 1.482639832794952e-07, std: 0.0001}
      m11: {weight: 0.9424562905815282, bias: 0.016413836539492615, std: 0.004409303144462783}
    postcondition:
      m07: [0.23872613352252364, 0.47670692052973956]
      m11: [0.24355418332511258, 0.4904224246837132]
