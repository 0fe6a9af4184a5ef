format: skilligent.affordance/1
name: aff35
action: m16
actions: [m16]
action_prior: [1.0]
cluster:
  pattern: 0+0000000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 23
  primitives: {m16: 23}
  fixed:
    m16: [teabag_distance, kettle_distance, hand_distance, teabag_kettle_distance, teabag_kettle_horizontal_distance,
      teabag_hand_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.010697222349024506, std: 0.0022302277618124803}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m16: {weight: 1.0, bias: -0.0023959601558082217, std: 0.0016902735538046332}
    postcondition:
      m16: [0.0015155434892932113, 0.01508698089713936]
  teabag_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.04164931278633903, 0.958350687213661]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1}
  teabag_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_distance:
    pre: {mean: 0.2807522394073854, std: 0.05820436227050055}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m16: {weight: 0.9998767961125428, bias: 0.0005517243544190265, std: 0.001571591942086076}
    postcondition:
      m16: [0.10481882238283544, 0.45771992560615893]
  cup_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m16:
      - [0.9983361064891845, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m16: 0}
  kettle_distance:
    pre: {mean: 0.5075719155390969, std: 0.051142714755937256}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m16: {weight: 1.0, bias: 0.0007278300879981009, std: 0.0006798201127340255}
    postcondition:
      m16: [0.353014651481043, 0.6635848397731472]
  kettle_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  kettle_weight:
    pre: [0.8888888888888888, 0.037037037037037035, 0.037037037037037035, 0.037037037037037035]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.9987515605493131, 0.0004161464835622138, 0.0004161464835622138, 0.0004161464835622138]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 0}
  hand_distance:
    pre: {mean: 0.44077763093630556, std: 0.03990204154764658}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m16: {weight: 0.9905949111222957, bias: 0.0055189021649930834, std: 0.0016327628702873399}
    postcondition:
      m16: [0.32220550392332253, 0.562096456690755]
  hand_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  hand_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.28198764484380506, std: 0.05720626885435356}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0005801114334452727, std: 0.003647335109331488}
    postcondition:
      m16: [0.10603995310751263, 0.45909555944698804]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.27803248744847175, std: 0.05810344645579145}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.000554422795268017, std: 0.0036793565951697546}
    postcondition:
      m16: [0.09925796564476672, 0.4579158548427128]
  teabag_kettle_distance:
    pre: {mean: 0.5092040931302266, std: 0.05019405125225189}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0006043359794432963, std: 0.003638932977283927}
    postcondition:
      m16: [0.35379478015796634, 0.6658220780613735]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.4968266544778238, std: 0.05154142089072382}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.000578202088051432, std: 0.0037036767378123853}
    postcondition:
      m16: [0.3371914315714015, 0.6576182815603488]
  teabag_hand_distance:
    pre: {mean: 0.44520616458753276, std: 0.03923362638365424}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.00047995476233466864, std: 0.0025801012388210515}
    postcondition:
      m16: [0.32687873497161746, 0.5644935037281175]
  cup_kettle_distance:
    pre: {mean: 0.2410614274540375, std: 0.03037171189561271}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 3.011293521301091e-10, std: 0.0001}
    postcondition:
      m16: [0.14901218492686313, 0.3331106705834705]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.232000357869328, std: 0.031412057767149754}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 6.988188276838607e-10, std: 0.0001}
    postcondition:
      m16: [0.13679811563174807, 0.3272026015045456]
  cup_hand_distance:
    pre: {mean: 0.2618137975646411, std: 0.03531961743909611}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m16: [0.1547688132892604, 0.36885878184002185]
  kettle_hand_distance:
    pre: {mean: 0.32823304860003133, std: 0.04494080794933333}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 1.4855606589073266e-08, std: 0.0001}
    postcondition:
      m16: [0.19202884513319546, 0.46443728177808036]
