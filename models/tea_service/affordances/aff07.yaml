format: skilligent.affordance/1
name: aff07
action: m07
actions: [m07]
action_prior: [1.0]
cluster:
  pattern: +00+00-00+00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 50
  primitives: {m07: 50}
  fixed:
    m07: [kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.13869025650392025, std: 0.03150716476583422}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m07: {weight: 0.5394043901575549, bias: 0.2615881286829017, std: 0.032480376072084254}
    postcondition:
      m07: [0.22660470365708163, 0.4461918201693055]
  teabag_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_distance:
    pre: {mean: 0.11810335256147217, std: 0.005547611456962263}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m07: {weight: 1.0, bias: 0.2035007340604071, std: 0.0339550093350922}
    postcondition:
      m07: [0.22093233218142938, 0.4222758410623292]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_weight:
    pre: [0.9622641509433962, 0.018867924528301886, 0.018867924528301886]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m07:
      - [0.999607996863975, 0.00019600156801254413, 0.00019600156801254413]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m07: 0}
  kettle_distance:
    pre: {mean: 0.25784328213984137, std: 0.0420192244756698}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m07: {weight: 0.0, bias: 0.1345327731736159, std: 0.0156081467436948}
    postcondition:
      m07: [0.08741623008887654, 0.18164931625835523]
  kettle_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  kettle_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m07:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m07: 0}
  hand_distance:
    pre: {mean: 0.21160921831674875, std: 0.03295774433412567}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m07: {weight: 0.0, bias: 0.3487579942621085, std: 0.035316410690598384}
    postcondition:
      m07: [0.24298312693492524, 0.4545328615892918]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.03774804302693562, std: 0.004871574723807568}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 5.1183653850887456e-05, std: 0.00023039419165707324}
    postcondition:
      m07: [0.02344670251516711, 0.052151750846405893]
  teabag_kettle_distance:
    pre: {mean: 0.27080458938982993, std: 0.04136398716898636}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -3.5976217074549236e-05, std: 0.00022928819769778175}
    postcondition:
      m07: [0.14725597278286195, 0.39428125356264876]
  teabag_hand_distance:
    pre: {mean: 0.2683696094319624, std: 0.039640313826148875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -1.6192737140875436e-05, std: 0.0001594812525093277}
    postcondition:
      m07: [0.14995427182727222, 0.38675256156237087]
  cup_kettle_distance:
    pre: {mean: 0.2622250975672924, std: 0.042644002066531496}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -2.1395739598029096e-06, std: 0.0001}
    postcondition:
      m07: [0.13497226431541334, 0.3894736516712518]
  cup_hand_distance:
    pre: {mean: 0.2550123090624254, std: 0.03320047404536574}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 9.452822324818034e-07, std: 0.0001}
    postcondition:
      m07: [0.15594459267007252, 0.3540819160192431]
  kettle_hand_distance:
    pre: {mean: 0.35642715093858995, std: 0.034790031770363244}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 4.028253019816575e-08, std: 0.0001}
    postcondition:
      m07: [0.25261515884703445, 0.4602392235952061]
