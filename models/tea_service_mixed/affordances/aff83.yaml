format: skilligent.affordance/1
name: aff83
action: m14
actions: [m14]
action_prior: [1.0]
cluster:
  pattern: -00000+00+00000000
  bands: [0.004144843931664982, 0.5, 0.5, 0.00929652703655377, 0.5, 0.5, 0.004556808679064867, 0.5, 0.5,
    0.009797798241974708, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 5
  primitives: {m14: 3, m13: 1, m21: 1}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.000976949083680073}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0021912124363437494}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0010740501058454936}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0023093631925326496}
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
    pre: {mean: 0.14847497035915522, std: 0.004416150452736175}
    sensor: {weight: 1.0, bias: 0.0, std: 0.000976949083680073}
    post:
      m14: {weight: 0.10952756994231269, bias: 0.011827985676465341, std: 0.000976949083680073}
    postcondition:
      m14: [0.0245558166967346, 0.03162436005758644]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_distance:
    pre: {mean: 0.3157877095225521, std: 0.02103193369384955}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0021912124363437494}
    post:
      m14: {weight: 0.6895617091656354, bias: 0.10056058314934553, std: 0.0021912124363437494}
    postcondition:
      m14: [0.27454833121026356, 0.3620830605121719]
  cup_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m14:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m14: 0}
  kettle_distance:
    pre: {mean: 0.519687164194956, std: 0.018905879686737393}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0010740501058454936}
    post:
      m14: {weight: 0.5020045658560844, bias: 0.2804532160969375, std: 0.0010740501058454936}
    postcondition:
      m14: [0.512608691361917, 0.570068399317295]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m14:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m14: 0}
  hand_distance:
    pre: {mean: 0.38947460571847925, std: 0.03335573101361149}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0023093631925326496}
    post:
      m14: {weight: 0.6160608456088109, bias: 0.20354229570871793, std: 0.0023093631925326496}
    postcondition:
      m14: [0.38174951461888273, 0.505215186682722]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_cup_distance:
    pre: {mean: 0.31900448618413924, std: 0.01593550116962114}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -3.5687084736224506e-06, std: 0.0001}
    postcondition:
      m14: [0.2714463664923287, 0.36655546845900255]
  teabag_kettle_distance:
    pre: {mean: 0.5442749518218115, std: 0.010673996671379265}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -3.641092617375404e-06, std: 0.0001}
    postcondition:
      m14: [0.5124161684738863, 0.5761264529845019]
  teabag_hand_distance:
    pre: {mean: 0.4520035292099396, std: 0.021175655227187357}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -2.8756082321631147e-06, std: 0.0001}
    postcondition:
      m14: [0.3888115949590532, 0.5151897122443617]
  cup_kettle_distance:
    pre: {mean: 0.22951587669544649, std: 0.0016938284603525374}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -9.382258821707031e-09, std: 0.0001}
    postcondition:
      m14: [0.22445277351742565, 0.23457896110894966]
  cup_hand_distance:
    pre: {mean: 0.24803895856871505, std: 0.04665836109106906}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m14: [0.10881261519655624, 0.38726530194087383]
  kettle_hand_distance:
    pre: {mean: 0.30130437372393143, std: 0.05998667227318715}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.999999525007187, bias: 1.4895036188714941e-07, std: 0.0001}
    postcondition:
      m14: [0.12230723322629322, 0.48030152588746944]
