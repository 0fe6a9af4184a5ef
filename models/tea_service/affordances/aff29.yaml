format: skilligent.affordance/1
name: aff29
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 0++000000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 22
  primitives: {m02: 22}
  fixed:
    m02: [teabag_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
    pre: {mean: 0.010144894916592213, std: 0.002241168301703248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m02: {weight: 1.0, bias: -0.0020413093512851757, std: 0.002241168301703248}
    postcondition:
      m02: [0.00046734485693014985, 0.015739826273683925]
  teabag_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.043459365493263805, 0.9565406345067362]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.043459365493263805, 0.9565406345067362]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  cup_distance:
    pre: {mean: 0.2882706157046318, std: 0.05554017841155465}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m02: {weight: 0.999117849014986, bias: 3.2081079664694756e-05, std: 0.001936690208596171}
    postcondition:
      m02: [0.12235099825624257, 0.45374579889716166]
  cup_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995654063450673, 0.00043459365493263795]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.92, 0.04, 0.04]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m02:
      - [0.9991311902693308, 0.0004344048653344917, 0.0004344048653344917]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.5332555441441683, std: 0.06183738405477816}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m02: {weight: 0.9950435619068391, bias: 0.00246635849693496, std: 0.001689712434363246}
    postcondition:
      m02: [0.3493902246554043, 0.7167674844420311]
  kettle_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995654063450673, 0.00043459365493263795]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.8846153846153846, 0.038461538461538464, 0.038461538461538464, 0.038461538461538464]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9986973512809377, 0.0004342162396873642, 0.0004342162396873642, 0.0004342162396873642]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.43025856255214967, std: 0.03839264349350992}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m02: {weight: 1.0, bias: -6.766032114927605e-05, std: 0.002157632376174572}
    postcondition:
      m02: [0.3151536209950451, 0.5452281834669556]
  hand_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995654063450673, 0.00043459365493263795]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9995654063450673, 0.00043459365493263795]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.2906965897414539, std: 0.05515758749576332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.002006338393612865, std: 0.0036463351891811357}
    postcondition:
      m02: [0.12496187329000372, 0.45241862940567834]
  teabag_kettle_distance:
    pre: {mean: 0.5360208803735934, std: 0.061532438191067865}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.002090885635423804, std: 0.0036833437748891393}
    postcondition:
      m02: [0.3520917307636665, 0.7157682587126727]
  teabag_hand_distance:
    pre: {mean: 0.43537089075361946, std: 0.03806275013205361}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0021345371721633285, std: 0.002877275366330354}
    postcondition:
      m02: [0.3200015977603826, 0.5464711094025293]
  cup_kettle_distance:
    pre: {mean: 0.27001641071946664, std: 0.049552443244279785}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 8.117714129684084e-09, std: 0.0001}
    postcondition:
      m02: [0.1221542944453759, 0.4178785432289856]
  cup_hand_distance:
    pre: {mean: 0.2463746999308765, std: 0.032484102326250444}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m02: [0.14944343785067568, 0.3433059620110773]
  kettle_hand_distance:
    pre: {mean: 0.37115760287681654, std: 0.03677154189581348}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 2.4387357037843185e-08, std: 0.0001}
    postcondition:
      m02: [0.26143292674404484, 0.4808823277843024]
