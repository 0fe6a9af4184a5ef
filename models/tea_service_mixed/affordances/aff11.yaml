format: skilligent.affordance/1
name: aff11
action: m12
actions: [m12, m21]
action_prior: [0.7407407407407407, 0.25925925925925924]
cluster:
  pattern: +00+00+00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m12: 19, m21: 6, m26: 1, m03: 1}
  fixed:
    m12: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance,
      cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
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
    pre: {mean: 0.31554131786123335, std: 0.144752476848561}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m12: {weight: 0.9617169911582807, bias: 0.03482303948591231, std: 0.004053153278989509}
      m21: {weight: 1.0, bias: 0.05074615110905814, std: 0.030094890420591894}
    postcondition:
      m12: [0.0773095165185051, 0.7152078656365619]
      m21: [0.08298495818316094, 0.2678041040182049]
  teabag_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.19754187740031412, std: 0.06564030686728757}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m12: {weight: 1.0, bias: 0.022696891808933167, std: 0.001571591942086076}
      m21: {weight: 1.0, bias: 0.05192585298037936, std: 0.029783208503510458}
    postcondition:
      m12: [0.24890721109605973, 0.263811709604132]
      m21: [0.04279027294801846, 0.2273808105879941]
  cup_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_weight:
    pre: [0.8666666666666667, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m12:
      - [0.9980039920159678, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839, 0.0004990019960079839]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m21:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m12: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.06498282758743933, std: 0.09000400928140469}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m12: {weight: 0.2966984130994261, bias: 0.062907506796232, std: 0.0033576526746340583}
      m21: {weight: 0.5289071185773726, bias: 0.1211016846148889, std: 0.012430452826693961}
    postcondition:
      m12: [0.056263309013756826, 0.07877249508046506]
      m21: [0.19690350770964016, 0.27966385582013603]
  kettle_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  kettle_weight:
    pre: [0.896551724137931, 0.034482758620689655, 0.034482758620689655, 0.034482758620689655]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.9985022466300547, 0.0004992511233150274, 0.0004992511233150274, 0.0004992511233150274]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 0, m21: 0}
  hand_distance:
    pre: {mean: 0.2761594634636699, std: 0.04335010627879626}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m12: {weight: 1.0, bias: -0.011331378492541816, std: 0.0023725600278253797}
      m21: {weight: 1.0, bias: -0.02668849953611932, std: 0.01882412503920914}
    postcondition:
      m12: [0.15933899566710813, 0.3990403063423947]
      m21: [0.10289487607849028, 0.305090466896996]
  hand_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  hand_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.12756186999312769, std: 0.09732417807745954}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -1.5175467873736411e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.0004316094392695427, std: 0.0005472181090836803}
    postcondition:
      m12: [-0.1388682205239812, 0.44831167496894764]
      m21: [0.04076338291185641, 0.041475097946954684]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.10585951558053283, std: 0.11326730092033803}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.0388976285585017e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 0.00013889086033410018, std: 0.0001666766928698237}
    postcondition:
      m12: [-0.19964841914808124, 0.47648353240173297]
      m21: [0.0002618016091409862, 0.005521171627756113]
  teabag_kettle_distance:
    pre: {mean: 0.3410794146908727, std: 0.10950662890963134}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -5.91084380177485e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -5.465009619959327e-05, std: 0.0002129169523713204}
    postcondition:
      m12: [0.035521846237793975, 0.7050862472377385]
      m21: [0.21784781549745824, 0.27907494205081795]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3235376452778539, std: 0.1128266060145371}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -7.87831199007184e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 0.00014173787238206761, std: 0.00017373835430187362}
    postcondition:
      m12: [0.01405678798975668, 0.6955341826858652]
      m21: [0.19101720419885118, 0.25832534574595556]
  teabag_hand_distance:
    pre: {mean: 0.35758896255356853, std: 0.07914104395753689}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.0018279072865997e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00023624914180381262, std: 0.0004723951310171948}
    postcondition:
      m12: [0.1349809342534266, 0.6201069846077258]
      m21: [0.21423475178930235, 0.37407634990309896]
  cup_kettle_distance:
    pre: {mean: 0.22902167802063322, std: 0.005407549672108232}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.7159110753595174e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 2.6940910155537345e-07, std: 0.0001}
    postcondition:
      m12: [0.22095256900477192, 0.2353158445531728]
      m21: [0.20034269797226925, 0.26330464731424186]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2195998406394697, std: 0.005622014661118637}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -4.1216624294316885e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 2.0827522095404985e-07, std: 0.0001}
    postcondition:
      m12: [0.21118249887210497, 0.22617204399538912]
      m21: [0.1897957212138114, 0.25522121105642676]
  cup_hand_distance:
    pre: {mean: 0.27948787415356685, std: 0.022724623917428424}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -6.016765945120695e-10, std: 0.0001}
      m21: {weight: 1.0, bias: 8.360860006643526e-08, std: 0.0001}
    postcondition:
      m12: [0.21980405101190392, 0.34634603771936545]
      m21: [0.1875944734354898, 0.34866269360179597]
  kettle_hand_distance:
    pre: {mean: 0.2951171651865064, std: 0.0395675776133054}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -4.0231034126446045e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 5.8612183597335964e-08, std: 0.0001}
    postcondition:
      m12: [0.18394998032975537, 0.4077706532739722]
      m21: [0.13826614594693135, 0.4472361950982382]
