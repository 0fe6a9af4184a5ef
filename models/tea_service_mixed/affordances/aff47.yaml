format: skilligent.affordance/1
name: aff47
action: m03
actions: [m03]
action_prior: [1.0]
cluster:
  pattern: +00+0000+000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 18
  primitives: {m03: 18}
  fixed:
    m03: [cup_distance, kettle_distance, hand_distance, cup_hand_distance]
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
    pre: {mean: 0.39171018750379816, std: 0.1613201345113867}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m03: {weight: 0.9218719866274067, bias: 0.08072177532765541, std: 0.008940412080278463}
    postcondition:
      m03: [-0.0027828789415799138, 0.8864397270695314]
  teabag_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  teabag_weight:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_distance:
    pre: {mean: 0.2427184315781999, std: 0.036303960395170566}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m03: {weight: 0.8905720109119034, bias: 0.08784840943307493, std: 0.007345745363344653}
    postcondition:
      m03: [0.20480990343837874, 0.4032033988197325]
  cup_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  cup_weight:
    pre: [0.8636363636363636, 0.045454545454545456, 0.045454545454545456, 0.045454545454545456]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9984235417761427, 0.0005254860746190225, 0.0005254860746190225, 0.0005254860746190225]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0}
  kettle_distance:
    pre: {mean: 0.011915121119861125, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m03: {weight: 1.0, bias: 0.0007332560450536242, std: 0.0011288154745483449}
    postcondition:
      m03: [0.007580856065309273, 0.017715898264520222]
  kettle_contact:
    pre: [0.05, 0.95]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0005260389268805891, 0.9994739610731194]
    postcondition: {m03: 1}
  kettle_weight:
    pre: [0.6818181818181818, 0.18181818181818182, 0.09090909090909091, 0.045454545454545456]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.06653359946773121, 0.0006653359946773121, 0.0006653359946773121, 0.9321357285429142]
      - [0.002481389578163772, 0.2481389578163772, 0.002481389578163772, 0.7468982630272953]
      - [0.004926108374384236, 0.004926108374384236, 0.4926108374384236, 0.49753694581280783]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 3}
  hand_distance:
    pre: {mean: 0.3513679857211055, std: 0.0359124122680928}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m03: {weight: 0.9480727694427002, bias: 0.01841762803045665, std: 0.0033655613370894024}
    postcondition:
      m03: [0.24918917935423152, 0.45389091533890485]
  hand_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  hand_weight:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0}
  teabag_cup_distance:
    pre: {mean: 0.1741784110844905, std: 0.14388401368931097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -4.967310900011572e-06, std: 0.0001}
    postcondition:
      m03: [-0.2551507433134382, 0.6034976308606192]
  teabag_kettle_distance:
    pre: {mean: 0.3885268108619604, std: 0.1621531160589918}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.047775831500978264, std: 0.014361976216791816}
    postcondition:
      m03: [-0.01541019432150964, 0.8880154790473869]
  teabag_hand_distance:
    pre: {mean: 0.3501940537682876, std: 0.09976309746676211}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -2.743172360744e-06, std: 0.0001}
    postcondition:
      m03: [0.05251219022880166, 0.6478704309630521]
  cup_kettle_distance:
    pre: {mean: 0.2390828690707898, std: 0.03675871220556805}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9355950014785218, bias: 0.07335118067432553, std: 0.00787318728737364}
    postcondition:
      m03: [0.191758588471726, 0.4023132473604747]
  cup_hand_distance:
    pre: {mean: 0.2532905800298821, std: 0.02841511796925226}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 2.1101330351103176e-07, std: 0.0001}
    postcondition:
      m03: [0.1685006622702082, 0.33808091981616306]
  kettle_hand_distance:
    pre: {mean: 0.35366159894945554, std: 0.03546139848225144}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0032048913956304634, std: 0.005467391015502487}
    postcondition:
      m03: [0.2469045676647229, 0.45400884744292713]
