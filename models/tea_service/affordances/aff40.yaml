format: skilligent.affordance/1
name: aff40
action: m14
actions: [m13, m14]
action_prior: [0.46153846153846156, 0.5384615384615384]
cluster:
  pattern: +00+0000-000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m14: 6, m13: 5}
  fixed:
    m14: [cup_distance, kettle_distance, teabag_cup_distance, cup_kettle_distance]
    m13: [cup_distance, kettle_distance, hand_distance, teabag_cup_distance, cup_kettle_distance, cup_hand_distance,
      kettle_hand_distance]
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
    pre: {mean: 0.21105046861695884, std: 0.033125187789758107}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m13: {weight: 1.0, bias: 0.036758430705724356, std: 0.005722595707404328}
      m14: {weight: 0.9718853777723871, bias: 0.021622808494534716, std: 0.003476179486410622}
    postcondition:
      m13: [0.13868412138420172, 0.31314086966088006]
      m14: [0.1582109530896526, 0.3307363838730116]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  cup_distance:
    pre: {mean: 0.1853332853563862, std: 0.0172808016176938}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m13: {weight: 1.0, bias: 0.032200755862150154, std: 0.0022022144271231676}
      m14: {weight: 1.0, bias: 0.015166032093753687, std: 0.0037434417761266423}
    postcondition:
      m13: [0.1936978883479509, 0.20544224098061084]
      m14: [0.200798060492668, 0.230140535331371]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m13:
      - [0.9966777408637875, 0.0016611295681063125, 0.0016611295681063125]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m14:
      - [0.9971509971509972, 0.0014245014245014246, 0.0014245014245014246]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m13: 0, m14: 0}
  kettle_distance:
    pre: {mean: 0.014549282045352989, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m13: {weight: 1.0, bias: 0.0019311897892005936, std: 0.001689712434363246}
      m14: {weight: 1.0, bias: -3.1799464396973023e-05, std: 0.001689712434363246}
    postcondition:
      m13: [0.01010706478243406, 0.020552081211696806]
      m14: [0.010101254822653026, 0.02085187506840591]
  kettle_contact:
    pre: [0.07692307692307693, 0.9230769230769231]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
      m14:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m13: 1, m14: 1}
  kettle_weight:
    pre: [0.06666666666666667, 0.06666666666666667, 0.4666666666666667, 0.4]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0016583747927031512, 0.0016583747927031512, 0.8308457711442787, 0.1658374792703151]
      m14:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.001422475106685633, 0.8549075391180655, 0.1422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m13: 2, m14: 1}
  hand_distance:
    pre: {mean: 0.20103091291016684, std: 0.016662177536759828}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m13: {weight: 1.0, bias: -0.004832295128896014, std: 0.0023695383659385416}
      m14: {weight: 0.9939774769198928, bias: 0.007461041939824442, std: 0.002157632376174572}
    postcondition:
      m13: [0.195293703029579, 0.21980890675924647]
      m14: [0.14449916337147015, 0.2512561275479098]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  teabag_cup_distance:
    pre: {mean: 0.03821795499398788, std: 0.00532897027143848}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -3.0744985783236896e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -7.254054782222102e-07, std: 0.0001}
    postcondition:
      m13: [0.01667600229370064, 0.05683520743786957]
      m14: [0.02693808560302907, 0.051882382144689446]
  teabag_kettle_distance:
    pre: {mean: 0.19791463374162976, std: 0.0333322334204243}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.03663258483031911, std: 0.005302708907134505}
      m14: {weight: 1.0, bias: 0.015015482478145584, std: 0.004198632056788774}
    postcondition:
      m13: [0.12538867926603617, 0.30010396577986864]
      m14: [0.1448268616511922, 0.317368197536686]
  teabag_hand_distance:
    pre: {mean: 0.2593615179730107, std: 0.035804300377568835}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 1.0647510975525521e-05, std: 0.0001}
      m14: {weight: 1.0, bias: 5.974436275609414e-06, std: 0.0001}
    postcondition:
      m13: [0.22822864696021505, 0.3406807241335469]
      m14: [0.1383701284785849, 0.3385606562351632]
  cup_kettle_distance:
    pre: {mean: 0.17225450156638458, std: 0.017108129489448943}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0, bias: 0.18636462007535776, std: 0.0003849558039719712}
      m14: {weight: 0.0, bias: 0.2020577114488286, std: 0.0044562046073460685}
    postcondition:
      m13: [0.1851408712760945, 0.18758836887462102]
      m14: [0.18875394366606948, 0.2153614792315877]
  cup_hand_distance:
    pre: {mean: 0.24076591161081876, std: 0.027656180640340967}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.3568331965418957e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -3.899844874903173e-07, std: 0.0001}
    postcondition:
      m13: [0.2649510132817129, 0.265551145788294]
      m14: [0.15844891870379357, 0.28227124995323366]
  kettle_hand_distance:
    pre: {mean: 0.199087388303336, std: 0.02009062745139916}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0, bias: 0.20502925590278012, std: 0.0030497400884241972}
      m14: {weight: 1.0, bias: 0.005425446343213176, std: 0.0011308083057706055}
    postcondition:
      m13: [0.19591921757044561, 0.21413929423511463]
      m14: [0.13383384779858198, 0.250010346358491]
