format: skilligent.affordance/1
name: aff06
action: m06
actions: [m06, m10]
action_prior: [0.7419354838709677, 0.25806451612903225]
cluster:
  pattern: +00+00000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 60
  primitives: {m06: 45, m10: 15}
  fixed:
    m06: [cup_distance, teabag_cup_distance]
    m10: [kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.14823656168751226, std: 0.0820837624921877}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m06: {weight: 0.994048842848653, bias: 0.030780481871656, std: 0.0028976575506422775}
      m10: {weight: 0.874158405060772, bias: 0.09335682638805452, std: 0.018662088855353243}
    postcondition:
      m06: [0.03912694877404854, 0.23437272317926716]
      m10: [0.1838082809655352, 0.4804317737256946]
  teabag_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  teabag_weight:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  cup_distance:
    pre: {mean: 0.13274604436575718, std: 0.08188638553514489}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m06: {weight: 1.0, bias: 0.029795564852983868, std: 0.0023113505891649492}
      m10: {weight: 0.8459989673185785, bias: 0.09705063409720177, std: 0.008441283111723994}
    postcondition:
      m06: [0.10025312002949846, 0.13632401872073735]
      m10: [0.18140414499802202, 0.4619313121449734]
  cup_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  cup_weight:
    pre: [0.9682539682539683, 0.015873015873015872, 0.015873015873015872]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m06:
      - [0.9995654063450674, 0.000217296827466319, 0.000217296827466319]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m10:
      - [0.9987515605493131, 0.0006242197253433207, 0.0006242197253433207]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m06: 0, m10: 0}
  kettle_distance:
    pre: {mean: 0.1930510678212623, std: 0.11259468552051091}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m06: {weight: 0.9653606917958376, bias: 0.012171366007831873, std: 0.001689712434363246}
      m10: {weight: 1.0, bias: 0.001751930179326956, std: 0.001689712434363246}
    postcondition:
      m06: [0.1277778543978234, 0.38618937979868706]
      m10: [0.006646317709156675, 0.019686100633700243]
  kettle_contact:
    pre: [0.7419354838709677, 0.25806451612903225]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0006246096189881324, 0.9993753903810118]
    postcondition: {m06: 0, m10: 1}
  kettle_weight:
    pre: [0.71875, 0.015625, 0.015625, 0.25]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9993482511405606, 0.00021724961981316537, 0.00021724961981316537, 0.00021724961981316537]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m10:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0006238303181534623, 0.0006238303181534623, 0.0006238303181534623, 0.9981285090455395]
    postcondition: {m06: 0, m10: 3}
  hand_distance:
    pre: {mean: 0.2539439282245208, std: 0.07335479780353411}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m06: {weight: 0.9703336382691734, bias: 0.0013678627266100832, std: 0.002157632376174572}
      m10: {weight: 0.9764350476272706, bias: 0.00705371259374377, std: 0.002718218663912657}
    postcondition:
      m06: [0.11092522305539787, 0.31227304532443556]
      m10: [0.2695434068668837, 0.45892286046035946]
  hand_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  hand_weight:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.037238477921336784, std: 0.004900145847249192}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.00031713729290366204, std: 0.0021625723514158346}
      m10: {weight: 1.0, bias: 1.601975473043161e-05, std: 0.0001}
    postcondition:
      m06: [0.022565913470802133, 0.052464418235500486]
      m10: [0.022978973957535405, 0.051772717561133864]
  teabag_kettle_distance:
    pre: {mean: 0.26927397897333055, std: 0.04463459529777322}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 6.59981450797135e-05, std: 0.0005139861260793105}
      m10: {weight: 0.869198666896272, bias: 0.09149363489990843, std: 0.01862564733949737}
    postcondition:
      m06: [0.14376338474973455, 0.39440843469101844]
      m10: [0.1770485211451776, 0.4753689260236231]
  teabag_hand_distance:
    pre: {mean: 0.2620899107497757, std: 0.03922921524876788}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 7.898049475168601e-05, std: 0.0009510225261581262}
      m10: {weight: 1.0, bias: -1.0079440522938373e-05, std: 0.0001}
    postcondition:
      m06: [0.14663008015723167, 0.3852218510569251]
      m10: [0.14438511303026824, 0.3572321034129311]
  cup_kettle_distance:
    pre: {mean: 0.26145499575312564, std: 0.046298902627917984}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.340999592598492e-06, std: 0.0001}
      m10: {weight: 0.8547785351003732, bias: 0.09121620901652035, std: 0.009319404497404161}
    postcondition:
      m06: [0.13096370552934117, 0.39103448457861417]
      m10: [0.17200542718774003, 0.45973051461897185]
  cup_hand_distance:
    pre: {mean: 0.2509380782874299, std: 0.0330103518275263}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -4.941883631469511e-07, std: 0.0001}
      m10: {weight: 1.0, bias: 2.4547187117918146e-06, std: 0.0001}
    postcondition:
      m06: [0.1542677721422292, 0.3538176304982652]
      m10: [0.14945133381442685, 0.3337990288707742]
  kettle_hand_distance:
    pre: {mean: 0.3593725687080855, std: 0.03415723643406564}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 1.0507385101505346e-08, std: 0.0001}
      m10: {weight: 1.0, bias: -0.004830634936739068, std: 0.0053190296556822735}
    postcondition:
      m06: [0.2532569918428294, 0.45964403399929826]
      m10: [0.26881080475667407, 0.45780546055245996]
