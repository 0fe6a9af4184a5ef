format: skilligent.affordance/1
name: aff48
action: m20
actions: [m20]
action_prior: [1.0]
cluster:
  pattern: -00-00+00000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m20: 4}
  fixed:
    m20: [cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance, cup_kettle_distance]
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
    pre: {mean: 0.26939109924025834, std: 0.021290289662098318}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m20: {weight: 1.0, bias: -0.1205692154313888, std: 0.022948755803509437}
    postcondition:
      m20: [0.01774499485658304, 0.2798987727611561]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_distance:
    pre: {mean: 0.255346366645675, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m20: {weight: 1.0, bias: -0.12890879571637015, std: 0.008126788847713607}
    postcondition:
      m20: [0.09731860801596065, 0.15555653384264917]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m20:
      - [0.9960159362549802, 0.0019920318725099606, 0.0019920318725099606]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m20: 0}
  kettle_distance:
    pre: {mean: 0.06518130842433824, std: 0.004110416474621858}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m20: {weight: 1.0, bias: 0.1606590321918511, std: 0.001689712434363246}
    postcondition:
      m20: [0.21735152594337717, 0.23432915528900147]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m20:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m20: 0}
  hand_distance:
    pre: {mean: 0.23404894620933206, std: 0.023568234887895195}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m20: {weight: 1.0, bias: -0.0061003466791295854, std: 0.002157632376174572}
    postcondition:
      m20: [0.15652676470171176, 0.29937043435869315]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_cup_distance:
    pre: {mean: 0.03864303770259445, std: 0.004203501656479105}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -1.2401722726887443e-07, std: 0.0001}
    postcondition:
      m20: [0.026095631414372905, 0.051190195956361484]
  teabag_kettle_distance:
    pre: {mean: 0.2395857451123513, std: 0.011507154736815564}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -1.0426487913099691e-05, std: 0.0001}
    postcondition:
      m20: [0.2052605374483807, 0.2738900998004957]
  teabag_hand_distance:
    pre: {mean: 0.26480157521851794, std: 0.035353721016328395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -1.091261589246384e-05, std: 0.0001}
    postcondition:
      m20: [0.15931772443344067, 0.37026360077181025]
  cup_kettle_distance:
    pre: {mean: 0.23001241987387455, std: 0.0007149473802825351}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 4.712080246133121e-08, std: 0.0001}
    postcondition:
      m20: [0.2278580705903822, 0.23216686339897186]
  cup_hand_distance:
    pre: {mean: 0.25489418703477806, std: 0.017651838658085416}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -8.419580272561733e-08, std: 0.0001}
    postcondition:
      m20: [0.20222100938403487, 0.3075671962939158]
  kettle_hand_distance:
    pre: {mean: 0.2409526068257587, std: 0.021635968442723825}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 3.5274162341059068e-09, std: 0.0001}
    postcondition:
      m20: [0.176391354867939, 0.3055138658384109]
