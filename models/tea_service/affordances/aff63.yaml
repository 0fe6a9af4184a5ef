format: skilligent.affordance/1
name: aff63
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+00+0-+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m13: 11}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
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
    pre: {mean: 0.17561009130835178, std: 0.030291666755209133}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m13: {weight: 1.0, bias: 0.031667208934140545, std: 0.00774277696729842}
    postcondition:
      m13: [0.09396056970633121, 0.32059403077865345]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16825279815474714, std: 0.0018395415807704448}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m13: {weight: 1.0, bias: 0.031153798896028605, std: 0.0015947032180664686}
    postcondition:
      m13: [0.19457336411702064, 0.20423982998453089]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.75, 0.0625, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9966777408637875, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.012853569452674114, std: 0.0009417596054066015}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m13: {weight: 1.0, bias: 0.002628662375726046, std: 0.0005850686926245265}
    postcondition:
      m13: [0.01378887558757528, 0.01717558806922504]
  kettle_contact:
    pre: [0.07692307692307693, 0.9230769230769231]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0008326394671107411, 0.9991673605328892]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.06666666666666667, 0.06666666666666667, 0.06666666666666667, 0.8]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0008312551953449709, 0.0008312551953449709, 0.915211970074813, 0.0831255195344971]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.19410292500605306, std: 0.03454828738556039}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m13: {weight: 1.0, bias: 0.03333451082683448, std: 0.013530499663943749}
    postcondition:
      m13: [0.1037802201100859, 0.3510946515556891]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_cup_distance:
    pre: {mean: 0.03702295516471963, std: 0.004777483426030783}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9974331665285033, bias: 0.00010328677070266687, std: 0.0001}
    postcondition:
      m13: [0.02280878445163985, 0.051253635898143704]
  teabag_kettle_distance:
    pre: {mean: 0.1638686694464494, std: 0.029030476941056288}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.03017773066545496, std: 0.009535656945134937}
    postcondition:
      m13: [0.08074540632597803, 0.3073473938978307]
  teabag_hand_distance:
    pre: {mean: 0.2664111078502413, std: 0.054654491317099964}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9997203534550582, bias: 6.703241946131386e-05, std: 0.0001}
    postcondition:
      m13: [0.10336273772877266, 0.4294445409189437]
  cup_kettle_distance:
    pre: {mean: 0.1563706110963651, std: 0.0023121923958196343}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0, bias: 0.1861844347430839, std: 0.0002457839004744334}
    postcondition:
      m13: [0.18533828889036938, 0.18703058059579844]
  cup_hand_distance:
    pre: {mean: 0.25935318299449417, std: 0.05049241106534644}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9998499781981222, bias: 2.884518348341994e-05, std: 0.0001}
    postcondition:
      m13: [0.10869878929075141, 0.40998744980153257]
  kettle_hand_distance:
    pre: {mean: 0.19397745265475, std: 0.03702687882579524}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.02590117867109891, std: 0.012584112933352298}
    postcondition:
      m13: [0.09104679947127617, 0.34871046318042154]
