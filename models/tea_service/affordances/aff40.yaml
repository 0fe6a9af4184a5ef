format: skilligent.affordance/1
name: aff40
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: 0000000++000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m10: 4}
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
    pre: {mean: 0.28764607632664196, std: 0.031341248937889664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m10: {weight: 0.9911414392681477, bias: 0.002290592942572056, std: 0.002472717351181521}
    postcondition:
      m10: [0.19439356820698256, 0.3803835098586082]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.2826552308330469, std: 0.04126702588240411}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m10: {weight: 0.9952654555928958, bias: 0.0010823393164406322, std: 0.0015947032180664686}
    postcondition:
      m10: [0.1597456143904133, 0.40505303842400314]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.013201967681619176, std: 0.0006050145031044583}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m10: {weight: 1.0, bias: -0.001117788617796666, std: 0.0003984213207681605}
    postcondition:
      m10: [0.010555061505205366, 0.013613296622439654]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.1996007984031936, 0.8003992015968063]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.1988071570576541, 0.001988071570576541, 0.001988071570576541, 0.7972166998011929]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.3588553963549238, std: 0.051183267971787474}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m10: {weight: 0.9916640062414706, bias: 0.0029068791223166718, std: 0.0018375466267085713}
    postcondition:
      m10: [0.20721452498300755, 0.5103271932830151]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.03558274324380343, std: 0.006670876594086306}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.997289802364724, bias: 0.00010823627356863676, std: 0.0001}
    postcondition:
      m10: [0.015740662410748042, 0.0554484240908041]
  teabag_kettle_distance:
    pre: {mean: 0.28470841153728044, std: 0.03189662359861807}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9728338693524341, bias: 0.007036786520472994, std: 0.00037085136650316625}
    postcondition:
      m10: [0.1914110125858343, 0.37661053172110714]
  teabag_hand_distance:
    pre: {mean: 0.2738253384662578, std: 0.06092537069035507}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -2.4795036354066657e-05, std: 0.0001}
    postcondition:
      m10: [0.09188082156773092, 0.45572026529207654]
  cup_kettle_distance:
    pre: {mean: 0.2799439937628318, std: 0.040841653446571646}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9825764397854497, bias: 0.004198643304559407, std: 0.000383974515923735}
    postcondition:
      m10: [0.15951290507075155, 0.39901712699997416]
  cup_hand_distance:
    pre: {mean: 0.26748602455719594, std: 0.03963157785561495}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -2.2785925896107173e-08, std: 0.0001}
    postcondition:
      m10: [0.14922702733998802, 0.385744976202552]
  kettle_hand_distance:
    pre: {mean: 0.3622042670007497, std: 0.04878395244574162}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9867541711087434, bias: 0.004007451727537026, std: 0.0005901146200340586}
    postcondition:
      m10: [0.21776211502033002, 0.5050659309474934]
