format: skilligent.affordance/1
name: aff29
action: m01
actions: [m01, m22]
action_prior: [0.6923076923076923, 0.3076923076923077]
cluster:
  pattern: -00-00-00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 13
  primitives: {m01: 8, m22: 3, m14: 1, m05: 1}
  fixed:
    m01: [cup_distance, kettle_distance, hand_distance]
    m22: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_horizontal_distance,
      cup_hand_distance]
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
    pre: {mean: 0.37189186801862706, std: 0.1836860384176884}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m01: {weight: 1.0, bias: -0.060611625365735874, std: 0.02765909998677285}
      m22: {weight: 0.001126214562592543, bias: 0.04166994956576545, std: 0.0016902735538046332}
    postcondition:
      m01: [0.0668044395264139, 0.74363759849418]
      m22: [0.0365389265570504, 0.0470743794741987]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m22: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m22: 0}
  cup_distance:
    pre: {mean: 0.2620225139108945, std: 0.11922370936759309}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m01: {weight: 0.7256636563248261, bias: 0.023756563918464313, std: 0.022486123725583618}
      m22: {weight: 0.0, bias: 0.013362420209547763, std: 0.020946266215430942}
    postcondition:
      m01: [0.15496839604819057, 0.3692476060536031]
      m22: [-0.050476626107300686, 0.07720146652639621]
  cup_contact:
    pre: [0.8461538461538461, 0.15384615384615385]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9966777408637875, 0.003322259136212625]
      - [0.0049751243781094535, 0.9950248756218907]
    postcondition: {m01: 0, m22: 0}
  cup_weight:
    pre: [0.75, 0.0625, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.9955752212389382, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m22:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0, m22: 0}
  kettle_distance:
    pre: {mean: 0.1746503909967281, std: 0.04736532305561041}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m01: {weight: 0.07016287346361462, bias: 0.005891468260232463, std: 0.0060276438534108195}
      m22: {weight: 0.03816985940443454, bias: 0.21969539548243763, std: 0.0006983043430183387}
    postcondition:
      m01: [-0.0025972967252463966, 0.03524452616153506]
      m22: [0.2252094663211912, 0.23279998724867168]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m22: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m22:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0, m22: 0}
  hand_distance:
    pre: {mean: 0.32391213861083173, std: 0.03890101090453314}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m01: {weight: 1.0, bias: -0.0010229266715177723, std: 0.003405099538758013}
      m22: {weight: 0.7619464331011332, bias: 0.06547146254735324, std: 0.0016327628702873399}
    postcondition:
      m01: [0.246285281468626, 0.43239605044785107]
      m22: [0.23058265291057803, 0.3271136603745775]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m22: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m22: 0}
  teabag_cup_distance:
    pre: {mean: 0.12543950823613603, std: 0.10128211186474731}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -7.3309886377496275e-06, std: 0.0001}
      m22: {weight: 1.0, bias: -4.534928421247771e-05, std: 0.0001}
    postcondition:
      m01: [-0.15238700061676824, 0.4667252552456428]
      m22: [0.03871549920365383, 0.04280908500985202]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.10256041194984732, std: 0.11810729830294894}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -8.509940361702863e-06, std: 0.0001}
      m22: {weight: 1.0, bias: 0.004754735692812235, std: 0.008233992924749918}
    postcondition:
      m01: [-0.21921544945236393, 0.49922609753106084]
      m22: [-0.0176641429576109, 0.03254285408366148]
  teabag_kettle_distance:
    pre: {mean: 0.35819091827226707, std: 0.11894931622356965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.0448465591905015e-05, std: 0.0001}
      m22: {weight: 1.0, bias: -0.007343273998025183, std: 0.012716960025021644}
    postcondition:
      m01: [0.06253770903383193, 0.7397236706536576]
      m22: [0.2025795520103052, 0.27004789634047394]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3396860039586967, std: 0.12449488816355934}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.0989056855422591e-05, std: 0.0001}
      m22: {weight: 1.0, bias: -0.0067819729864175655, std: 0.01174442719171123}
    postcondition:
      m01: [0.030967753715284096, 0.7385318411880994]
      m22: [0.18152868171109054, 0.2438805399675984]
  teabag_hand_distance:
    pre: {mean: 0.3568825887621939, std: 0.07933578366545964}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -6.739002425329432e-06, std: 0.0001}
      m22: {weight: 1.0, bias: -0.0021556727249696186, std: 0.0037335472418154408}
    postcondition:
      m01: [0.11398069525687415, 0.6375710534020632]
      m22: [0.2602395869962847, 0.3484141140397635]
  cup_kettle_distance:
    pre: {mean: 0.25029528427794195, std: 0.03355356021846534}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.7215787149332806e-07, std: 0.0001}
      m22: {weight: 0.0, bias: 0.21723660991022378, std: 0.02049698604815362}
    postcondition:
      m01: [0.146542642341065, 0.3696086879669224]
      m22: [0.15511410864568514, 0.2793591111747624]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.24156576740596103, std: 0.03461527329505012}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.0064818425567501e-07, std: 0.0001}
      m22: {weight: 1.0, bias: -0.012394188440277306, std: 0.021467024290534844}
    postcondition:
      m01: [0.1345759072126873, 0.3646337193352102]
      m22: [0.14515581690923468, 0.2703129665165144]
  cup_hand_distance:
    pre: {mean: 0.2769939000722556, std: 0.023591839318014684}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -4.4132465779056496e-08, std: 0.0001}
      m22: {weight: 1.0, bias: -0.001211749574824302, std: 0.002096506937222266}
    postcondition:
      m01: [0.19390024775354772, 0.3575461643264234]
      m22: [0.22908043105418427, 0.32926066940630083]
  kettle_hand_distance:
    pre: {mean: 0.33864931950490235, std: 0.03101249445623892}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.3309412408984977e-07, std: 0.0001}
      m22: {weight: 1.0, bias: 1.6058582611814625e-09, std: 0.0001}
    postcondition:
      m01: [0.25192516733628445, 0.43471329631439726]
      m22: [0.21665822391684936, 0.4357335094270047]
