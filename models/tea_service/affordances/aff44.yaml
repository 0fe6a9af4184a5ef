format: skilligent.affordance/1
name: aff44
action: m05
actions: [m05]
action_prior: [1.0]
cluster:
  pattern: +--+00000000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m05: 4}
  fixed:
    m05: [cup_distance, teabag_cup_distance, teabag_hand_distance]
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
    pre: {mean: 0.014000300185520785, std: 0.002241168301703248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m05: {weight: 1.0, bias: 0.10285900180799903, std: 0.041958581328592724}
    postcondition:
      m05: [-0.008136467497136826, 0.24185507148417645]
  teabag_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8003992015968063, 0.1996007984031936]
    postcondition: {m05: 0}
  teabag_weight:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8003992015968063, 0.1996007984031936]
    postcondition: {m05: 0}
  cup_distance:
    pre: {mean: 0.07937357892777525, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m05: {weight: 1.0, bias: 0.014667601427224765, std: 0.005708064080709317}
    postcondition:
      m05: [0.07311686442082843, 0.11496549628917158]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m05:
      - [0.9960159362549802, 0.0019920318725099606, 0.0019920318725099606]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m05: 0}
  kettle_distance:
    pre: {mean: 0.2796439428656506, std: 0.03199728873656492}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m05: {weight: 1.0, bias: 0.0012091673296106137, std: 0.001689712434363246}
    postcondition:
      m05: [0.18491068830062912, 0.3767955320898933]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0}
  hand_distance:
    pre: {mean: 0.1824250391794581, std: 0.03752724169615536}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m05: {weight: 1.0, bias: -0.0033986894337237894, std: 0.002157632376174572}
    postcondition:
      m05: [0.06352210726454122, 0.2945305922269274]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  teabag_cup_distance:
    pre: {mean: 0.07319765442218083, std: 0.0009783561134432397}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.0, bias: 0.03889196228146516, std: 0.004546400882505533}
    postcondition:
      m05: [0.025319186443642575, 0.05246473811928774]
  teabag_kettle_distance:
    pre: {mean: 0.26801152831254305, std: 0.03348512657309006}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9954095003905614, bias: 0.029665048524534283, std: 0.006561897054193696}
    postcondition:
      m05: [0.19507720664198405, 0.39781533340008324]
  teabag_hand_distance:
    pre: {mean: 0.18441288534295208, std: 0.03825976244864371}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.0, bias: 0.23640753755885544, std: 0.013410722397888208}
    postcondition:
      m05: [0.1963884429410239, 0.27642663217668695]
  cup_kettle_distance:
    pre: {mean: 0.2872554145507143, std: 0.03081768976799464}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -3.422411031378525e-07, std: 0.0001}
    postcondition:
      m05: [0.1952934025438665, 0.37921674207535594]
  cup_hand_distance:
    pre: {mean: 0.2181532979343831, std: 0.0314948176999817}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -3.1940856612400204e-08, std: 0.0001}
    postcondition:
      m05: [0.12417536467715633, 0.3121311673098966]
  kettle_hand_distance:
    pre: {mean: 0.3547967247743759, std: 0.04542443748143267}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 3.0134529441228075e-08, std: 0.0001}
    postcondition:
      m05: [0.2192523921793954, 0.49034111763841515]
