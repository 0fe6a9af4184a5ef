format: skilligent.affordance/1
name: aff78
action: m16
actions: [m16]
action_prior: [1.0]
cluster:
  pattern: -+0000000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 5
  primitives: {m16: 5}
  fixed:
    m16: [teabag_distance, kettle_distance, hand_distance, teabag_cup_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.01873387669003711, std: 0.0024948857290313284}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m16: {weight: 1.0, bias: -0.01096526595678613, std: 0.002181204466136405}
    postcondition:
      m16: [0.0023328640184037555, 0.013204357448098204]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.1663893510815308, 0.8336106489184693]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_distance:
    pre: {mean: 0.2862661175289016, std: 0.05089618067968433}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m16: {weight: 0.9987279281487831, bias: 0.0018445336564228477, std: 0.001571591942086076}
    postcondition:
      m16: [0.13361151922545086, 0.44188148100506663]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_weight:
    pre: [0.6, 0.1, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m16:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m16: 0}
  kettle_distance:
    pre: {mean: 0.530547763625245, std: 0.06007471321671508}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m16: {weight: 1.0, bias: 0.0022280127913892334, std: 0.0006798201127340255}
    postcondition:
      m16: [0.3500116199505246, 0.7155399328827439]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 0}
  hand_distance:
    pre: {mean: 0.4139913008378522, std: 0.03304242079382788}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m16: {weight: 0.9744268449732737, bias: 0.015389595049639604, std: 0.0016327628702873399}
    postcondition:
      m16: [0.32105222472088735, 0.5165354396220113]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.28997547860527645, std: 0.05024213787139482}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0004534064198831123, std: 0.0025559555446456445}
    postcondition:
      m16: [0.1338163209616243, 0.44522782340916245]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.286185924172102, std: 0.05107348197613925}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0004945345440151905, std: 0.0025556955481544647}
    postcondition:
      m16: [0.12744671362275506, 0.4439360656334185]
  teabag_kettle_distance:
    pre: {mean: 0.534913105306186, std: 0.05910829328818327}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.00040449255347815296, std: 0.002585956053280112}
    postcondition:
      m16: [0.35158512339552256, 0.717432102109893]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5231428424044655, std: 0.060494471268611856}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.00045865878714783647, std: 0.002599832393641466}
    postcondition:
      m16: [0.33553021701305735, 0.709838150221578]
  teabag_hand_distance:
    pre: {mean: 0.4231980678637564, std: 0.03155676979468859}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -0.0002782563461653509, std: 0.0019861633947175234}
    postcondition:
      m16: [0.32324022681557096, 0.522599396219611]
  cup_kettle_distance:
    pre: {mean: 0.26221488124325915, std: 0.043277637826656716}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 6.212469000344001e-09, std: 0.0001}
    postcondition:
      m16: [0.13105127503359176, 0.3933784998778644]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.25385690887257545, std: 0.04453531712572969}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 6.355027787341427e-09, std: 0.0001}
    postcondition:
      m16: [0.11888161378623932, 0.38883221666896717]
  cup_hand_distance:
    pre: {mean: 0.23001126429653368, std: 0.02998223739756767}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m16: [0.13914241148745138, 0.320880117105616]
  kettle_hand_distance:
    pre: {mean: 0.34137303113403417, std: 0.05097009879599634}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 2.4305760493170682e-08, std: 0.0001}
    postcondition:
      m16: [0.18689566553475534, 0.4958504453448339]
