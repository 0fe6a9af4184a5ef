format: skilligent.affordance/1
name: aff61
action: m00
actions: [m00, m01]
action_prior: [0.5555555555555556, 0.4444444444444444]
cluster:
  pattern: +00+00-00+00000000
  bands: [0.004144843931664982, 0.5, 0.5, 0.00929652703655377, 0.5, 0.5, 0.004556808679064867, 0.5, 0.5,
    0.009797798241974708, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m00: 4, m01: 3}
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
    pre: {mean: 0.42061645508451206, std: 0.1309176496321384}
    sensor: {weight: 1.0, bias: 0.0, std: 0.000976949083680073}
    post:
      m00: {weight: 1.0, bias: 0.15041892492566727, std: 0.016024746505350088}
      m01: {weight: 0.8922648886726793, bias: 0.0920344660463619, std: 0.030372429329279967}
    postcondition:
      m00: [0.5806738552713935, 0.7085120662762199]
      m01: [-0.05898017315663501, 0.8186307698928779]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m01: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m01: 0}
  cup_distance:
    pre: {mean: 0.29806231723430265, std: 0.06976796223273488}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0021912124363437494}
    post:
      m00: {weight: 1.0, bias: 0.04161163516108242, std: 0.006252989565888026}
      m01: {weight: 0.0, bias: 0.2711355745039217, std: 0.018020863453992522}
    postcondition:
      m00: [0.3663907297081324, 0.42395399846209786]
      m01: [0.2165730539770789, 0.3256980950307644]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m01: 0}
  cup_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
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
      m01:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m01: 0}
  kettle_distance:
    pre: {mean: 0.2787853919294609, std: 0.13668931719167404}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0010740501058454936}
    post:
      m00: {weight: 0.0, bias: 0.17558887651071742, std: 0.02549453292024252}
      m01: {weight: 0.0, bias: 0.022188128777488866, std: 0.01365921913620069}
    postcondition:
      m00: [0.09937967164656356, 0.25179808137487125]
      m01: [-0.018821475270918993, 0.06319773282589672]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m01: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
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
      m01:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m01: 0}
  hand_distance:
    pre: {mean: 0.3070437471041136, std: 0.04587523499124287}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0023093631925326496}
    post:
      m00: {weight: 1.0, bias: 0.057609694243925216, std: 0.0419719212416026}
      m01: {weight: 0.7335769334535899, bias: 0.1329504057529137, std: 0.01650118320130879}
    postcondition:
      m00: [0.27228916727059405, 0.5282141691009634]
      m01: [0.25683443042861587, 0.3899093670706434]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m01: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m01: 0}
  teabag_cup_distance:
    pre: {mean: 0.22143426164919594, std: 0.12987804919107895}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.09838403597462e-05, std: 0.0001}
      m01: {weight: 0.9769669795546275, bias: 0.0066366016422349594, std: 0.005518425573514366}
    postcondition:
      m00: [0.2537082894089561, 0.33701653476704435]
      m01: [-0.332728736475272, 0.5860402828061262]
  teabag_kettle_distance:
    pre: {mean: 0.49284064586167553, std: 0.14708964331694147}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1943592651358914e-05, std: 0.0001}
      m01: {weight: 0.9705780082897945, bias: 0.015351264448610513, std: 0.006584637838981902}
    postcondition:
      m00: [0.4811413706778915, 0.6928138448931604]
      m01: [-0.05477484448403974, 0.7984810057803016]
  teabag_hand_distance:
    pre: {mean: 0.3943829487728581, std: 0.09059098762502625}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 0.9999787091023017, bias: 9.71869366969691e-07, std: 0.0001}
      m01: {weight: 0.9003211280692082, bias: 0.040780550682096184, std: 0.011504557901834534}
    postcondition:
      m00: [0.3264626536258646, 0.5690608619772298]
      m01: [0.07684695236024558, 0.5866813444235375]
  cup_kettle_distance:
    pre: {mean: 0.29481356806545944, std: 0.03843748742674146}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 0.9999998571457314, bias: 1.2655406181338869e-07, std: 0.0001}
      m01: {weight: 1.0, bias: 1.132856639629587e-05, std: 0.0001}
    postcondition:
      m00: [0.23687076805203278, 0.4005098106827689]
      m01: [0.1872285683051715, 0.3387501842275099]
  cup_hand_distance:
    pre: {mean: 0.2439190857839494, std: 0.02358604954711811}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.938169992013461e-06, std: 0.0001}
      m01: {weight: 1.0, bias: 1.1360318229144037e-05, std: 0.0001}
    postcondition:
      m00: [0.16129867314184748, 0.29946412583629073]
      m01: [0.2525322027925606, 0.27142401774483194]
  kettle_hand_distance:
    pre: {mean: 0.36281013421075875, std: 0.04453881516868545}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 0.9999991709698675, bias: -2.4193675460248976e-07, std: 0.0001}
      m01: {weight: 0.9999960982374418, bias: 1.153052554251725e-06, std: 0.0001}
    postcondition:
      m00: [0.26532173375628126, 0.5115250396985677]
      m01: [0.27391541658993745, 0.38340108265989503]
