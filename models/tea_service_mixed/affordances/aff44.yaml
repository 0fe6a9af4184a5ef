format: skilligent.affordance/1
name: aff44
action: m31
actions: [m00, m31]
action_prior: [0.16129032258064516, 0.8387096774193549]
cluster:
  pattern: +00+00-00+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 32
  primitives: {m31: 25, m00: 4, m21: 2, m01: 1}
  fixed:
    m31: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance]
    m00: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.19056109945052507, std: 0.1285763358985098}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m00: {weight: 1.0, bias: 0.15041892492566727, std: 0.015979511146819496}
      m31: {weight: 0.7573531149736369, bias: 0.22461192872456234, std: 0.04052631122980917}
    postcondition:
      m00: [0.5805731006815684, 0.7086128208660449]
      m31: [0.18354849907624637, 0.4807379378955423]
  teabag_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m31: 0}
  teabag_weight:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m31: 0}
  cup_distance:
    pre: {mean: 0.16127113517691963, std: 0.07962984410229924}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m00: {weight: 0.9084872295234074, bias: 0.07396695699664418, std: 0.006365414971716541}
      m31: {weight: 1.0, bias: 0.19297055339525268, std: 0.038136742610173156}
    postcondition:
      m00: [0.3666819313877984, 0.42366279678243185]
      m31: [0.18251689737981572, 0.4644338097654528]
  cup_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m31: 0}
  cup_weight:
    pre: [0.9090909090909091, 0.030303030303030304, 0.030303030303030304, 0.030303030303030304]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m31:
      - [0.9988474836726852, 0.00038417210910487895, 0.00038417210910487895, 0.00038417210910487895]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m31: 0}
  kettle_distance:
    pre: {mean: 0.2608143632391969, std: 0.05915475318217376}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m00: {weight: 0.0, bias: 0.17558887651071742, std: 0.025492166798364094}
      m31: {weight: 0.0, bias: 0.13287187926373337, std: 0.03219636410980964}
    postcondition:
      m00: [0.09937262441751969, 0.25180512860391513]
      m31: [0.03668164963585624, 0.2290621088916105]
  kettle_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m31: 0}
  kettle_weight:
    pre: [0.9090909090909091, 0.030303030303030304, 0.030303030303030304, 0.030303030303030304]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m31:
      - [0.9988474836726852, 0.00038417210910487895, 0.00038417210910487895, 0.00038417210910487895]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m31: 0}
  hand_distance:
    pre: {mean: 0.22845734397150333, std: 0.05431163543570144}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m00: {weight: 1.0, bias: 0.057609694243925216, std: 0.04199994240254798}
      m31: {weight: 0.31255838058938706, bias: 0.29733354699528436, std: 0.04878858874572421}
    postcondition:
      m00: [0.27237105674172135, 0.5281322796298361]
      m31: [0.21454360544133017, 0.5115154073100558]
  hand_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m31: 0}
  hand_weight:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m31: 0}
  teabag_cup_distance:
    pre: {mean: 0.07234008197590691, std: 0.09102503486389181}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.09838403597462e-05, std: 0.0001}
      m31: {weight: 1.0, bias: -0.00017069498870832202, std: 0.0015976887263070773}
    postcondition:
      m00: [0.2537082894089561, 0.33701653476704435]
      m31: [0.0199627793690992, 0.053005334140513005]
  teabag_kettle_distance:
    pre: {mean: 0.31469325632872963, std: 0.11967007129852227}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1943592651358914e-05, std: 0.0001}
      m31: {weight: 1.0, bias: -7.564033076042143e-05, std: 0.0002682381386423707}
    postcondition:
      m00: [0.4811413706778915, 0.6928138448931604]
      m31: [0.13047665225606075, 0.4116237653240544]
  teabag_hand_distance:
    pre: {mean: 0.28282709039305093, std: 0.07773579008162612}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.561562694950342e-06, std: 0.0001}
      m31: {weight: 1.0, bias: 2.771418706579376e-05, std: 0.0004337096211488957}
    postcondition:
      m00: [0.3264626536258646, 0.5690608619772298]
      m31: [0.1376672517998104, 0.3752605240896417]
  cup_kettle_distance:
    pre: {mean: 0.2726709349559106, std: 0.04792233437622277}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 8.102780518770558e-08, std: 0.0001}
      m31: {weight: 1.0, bias: -1.6700178271880083e-05, std: 0.0001}
    postcondition:
      m00: [0.23687076805203278, 0.4005098106827689]
      m31: [0.1261069117759291, 0.40447539029656915]
  cup_hand_distance:
    pre: {mean: 0.2455648631384508, std: 0.03094570494951434}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.938169992013461e-06, std: 0.0001}
      m31: {weight: 1.0, bias: 1.066633560359409e-05, std: 0.0001}
    postcondition:
      m00: [0.16129867314184748, 0.29946412583629073]
      m31: [0.15340901418438393, 0.34260013291712954]
  kettle_hand_distance:
    pre: {mean: 0.3681332123806764, std: 0.032519246373688575}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -5.639519139177818e-07, std: 0.0001}
      m31: {weight: 1.0, bias: 1.77881282481529e-08, std: 0.0001}
    postcondition:
      m00: [0.26532173375628126, 0.5115250396985677]
      m31: [0.2733314853432869, 0.4564419387387505]
