format: skilligent.affordance/1
name: aff10
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: 0000000--000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 34
  primitives: {m11: 32, m10: 2}
  fixed:
    m11: [cup_distance, kettle_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.3908596394989585, std: 0.13516141722609254}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m11: {weight: 1.0, bias: -0.0021511397288392353, std: 0.0016902735538046332}
    postcondition:
      m11: [-0.022623156553722934, 0.8000401560939614]
  teabag_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.23557368718197813, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m11: {weight: 1.0, bias: -0.002259482150513391, std: 0.001571591942086076}
    postcondition:
      m11: [0.22812677223892494, 0.2385016378240045]
  cup_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.8918918918918919, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.9987893462469736, 0.00030266343825665866, 0.00030266343825665866, 0.00030266343825665866, 0.00030266343825665866]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.015152398118832714, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m11: {weight: 1.0, bias: -0.00040405095812751546, std: 0.0014329622323852975}
    postcondition:
      m11: [0.008860571092068094, 0.0206361232293423]
  kettle_contact:
    pre: [0.029411764705882353, 0.9705882352941176]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9697061496516207, 0.03029385034837928]
    postcondition: {m11: 0}
  kettle_weight:
    pre: [0.027777777777777776, 0.9166666666666666, 0.027777777777777776, 0.027777777777777776]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.969118982742961, 0.030275507114744176, 0.00030275507114744176, 0.00030275507114744176]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 0}
  hand_distance:
    pre: {mean: 0.290154807914554, std: 0.048405608179582026}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m11: {weight: 0.9939104314623428, bias: 0.003187085914876709, std: 0.0016327628702873399}
    postcondition:
      m11: [0.14566082622930354, 0.4374891262509051]
  hand_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9996970614965163, 0.0003029385034837928]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_cup_distance:
    pre: {mean: 0.1698778007706328, std: 0.1254571026579334}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -2.0658500307459745e-06, std: 0.0001}
    postcondition:
      m11: [-0.21034684008874646, 0.5500983099299506]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.15194184875798614, std: 0.1407073185166605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -1.948369183598708e-06, std: 0.0001}
    postcondition:
      m11: [-0.2745014497773688, 0.5783812505549739]
  teabag_kettle_distance:
    pre: {mean: 0.3781033085408586, std: 0.1358768830007146}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.005859005949949577, std: 0.0024533662656562104}
    postcondition:
      m11: [-0.030742169948204667, 0.7986667989298211]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3592434469638643, std: 0.14034840151541333}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.009136815670474321, std: 0.0021323474060855495}
    postcondition:
      m11: [-0.05652051010863185, 0.7932810353773092]
  teabag_hand_distance:
    pre: {mean: 0.3670465147143447, std: 0.09366673480898642}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -1.7157464479262627e-06, std: 0.0001}
    postcondition:
      m11: [0.08316612762216469, 0.6509234703136287]
  cup_kettle_distance:
    pre: {mean: 0.2226268910229146, std: 0.0006508041825467892}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.006009978373155198, std: 0.0020096427351948306}
    postcondition:
      m11: [0.2227341528564267, 0.23453958593571286]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2100085333381826, std: 0.0006317319197055716}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.009194384501788631, std: 0.0021142799683215164}
    postcondition:
      m11: [0.21304606793250774, 0.22535976774743466]
  cup_hand_distance:
    pre: {mean: 0.2577679833386419, std: 0.034982746257194}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -2.741146140801398e-09, std: 0.0001}
    postcondition:
      m11: [0.151743938480483, 0.36379202271450856]
  kettle_hand_distance:
    pre: {mean: 0.28728907160779893, std: 0.047089900552967315}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 0.008575277413058791, std: 0.0017237901787687878}
    postcondition:
      m11: [0.1525755269203376, 0.43915317112137786]
