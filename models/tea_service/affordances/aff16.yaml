format: skilligent.affordance/1
name: aff16
action: m21
actions: [m16, m21]
action_prior: [0.44285714285714284, 0.5571428571428572]
cluster:
  pattern: -00-00000+00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 68
  primitives: {m21: 38, m16: 30}
  fixed:
    m16: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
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
    pre: {mean: 0.22763675840053155, std: 0.09179782365285555}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m16: {weight: 0.4720587083651242, bias: 0.10255570991149257, std: 0.00514190773746088}
      m21: {weight: 0.19153912759093614, bias: 0.009854378917346756, std: 0.005065437237547305}
    postcondition:
      m16: [0.2118230978861304, 0.29978110833550387]
      m21: [0.01357623799820041, 0.0640002613451614]
  teabag_contact:
    pre: [0.9857142857142858, 0.014285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m21: 0}
  teabag_weight:
    pre: [0.9857142857142858, 0.014285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.20385345610329175, std: 0.08490796261999742}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m16: {weight: 1.0, bias: -0.056961064582328115, std: 0.00410288818068623}
      m21: {weight: 0.0070328057252860435, bias: 0.0007162785428216662, std: 0.001936690208596171}
    postcondition:
      m16: [0.22842073174568528, 0.2542472762315678]
      m21: [-0.004321511531973631, 0.007572671840546605]
  cup_contact:
    pre: [0.9857142857142858, 0.014285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m21: 0}
  cup_weight:
    pre: [0.971830985915493, 0.014084507042253521, 0.014084507042253521]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m16:
      - [0.9993552546744036, 0.00032237266279819466, 0.00032237266279819466]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m21:
      - [0.999487442337263, 0.000256278831368529, 0.000256278831368529]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m16: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.13332464617788506, std: 0.10569197543789469}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m16: {weight: 1.0, bias: -0.00011462204946768706, std: 0.001689712434363246}
      m21: {weight: 0.37317353429914, bias: 0.14277444103828807, std: 0.0021926301359701146}
    postcondition:
      m16: [0.00983308826407632, 0.020595830495062292]
      m21: [0.21602806537133346, 0.2385527838608794]
  kettle_contact:
    pre: [0.5571428571428572, 0.44285714285714284]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003224766204450177, 0.999677523379555]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1, m21: 0}
  kettle_weight:
    pre: [0.5416666666666666, 0.4305555555555556, 0.013888888888888888, 0.013888888888888888]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.00032226877215597806, 0.9990331936835319, 0.00032226877215597806, 0.00032226877215597806]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9992313604919294, 0.000256213169356905, 0.000256213169356905, 0.000256213169356905]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 1, m21: 0}
  hand_distance:
    pre: {mean: 0.2309488061719336, std: 0.037488965980630395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m16: {weight: 0.980913180615338, bias: 0.0603360753773166, std: 0.02086630895968391}
      m21: {weight: 0.9373095141504271, bias: 0.05583123404198292, std: 0.008933548610321666}
    postcondition:
      m16: [0.23079987800012136, 0.3966488388949294]
      m21: [0.15149132620134725, 0.3526056562567201]
  hand_contact:
    pre: [0.9857142857142858, 0.014285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m21: 0}
  hand_weight:
    pre: [0.9857142857142858, 0.014285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.03833199075429391, std: 0.004534655304038926}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 5.082805731026693e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.0005147597655620013, std: 0.004649305626284685}
    postcondition:
      m16: [0.024609251240154777, 0.052338188415102675]
      m21: [0.016598851835866433, 0.05881985287695983]
  teabag_kettle_distance:
    pre: {mean: 0.26930729092245675, std: 0.04157626285905925}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.0, bias: 0.2419447474536651, std: 0.013915045816198596}
      m21: {weight: 1.0, bias: 0.0025408491381807446, std: 0.006451035039381553}
    postcondition:
      m16: [0.20042085969343854, 0.28346863521389165]
      m21: [0.21459414306981367, 0.2651244309753387]
  teabag_hand_distance:
    pre: {mean: 0.27049476942835987, std: 0.0343349273711733}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -1.0094917977722847e-05, std: 0.0001}
      m21: {weight: 1.0, bias: 0.005250225876280094, std: 0.012818335729574163}
    postcondition:
      m16: [0.1924540781170161, 0.35849688574273664]
      m21: [0.17078527917019765, 0.3728244891977757]
  cup_kettle_distance:
    pre: {mean: 0.25230235669844026, std: 0.02803681331228494}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.0, bias: 0.22796459189590332, std: 0.0038940913503070023}
      m21: {weight: 1.0, bias: 3.2617861278442706e-05, std: 0.00013698748586804174}
    postcondition:
      m16: [0.2163371738887787, 0.23959200990302792]
      m21: [0.21765031070427088, 0.23780571430494785]
  cup_hand_distance:
    pre: {mean: 0.25558320799084905, std: 0.030290335531597677}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 5.181091518693022e-07, std: 0.0001}
      m21: {weight: 1.0, bias: 6.209521095260146e-05, std: 0.0002489570634910731}
    postcondition:
      m16: [0.18294544187637918, 0.3346214100118595]
      m21: [0.15226109641553393, 0.35397735233946154]
  kettle_hand_distance:
    pre: {mean: 0.27163130631090465, std: 0.04290953850938813}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 0.9653600121394358, bias: 0.06768362948362053, std: 0.01990986945213488}
      m21: {weight: 1.0, bias: -2.2268214271075292e-08, std: 0.0001}
    postcondition:
      m16: [0.2287191478210292, 0.39019632380666436]
      m21: [0.14214572018659635, 0.43456152068578924]
