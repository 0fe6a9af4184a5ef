format: skilligent.affordance/1
name: aff07
action: m07
actions: [m07]
action_prior: [1.0]
cluster:
  pattern: 00000000-000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 43
  primitives: {m07: 43}
  fixed:
    m07: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.28375613956850537, std: 0.07961051835062233}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m07: {weight: 0.9960850431869469, bias: 0.0029959067443778285, std: 0.0016902735538046332}
    postcondition:
      m07: [0.04522454659434727, 0.5260577599677205]
  teabag_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_weight:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_distance:
    pre: {mean: 0.19943182310267488, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m07: {weight: 1.0, bias: 0.0022705438373011168, std: 0.001571591942086076}
    postcondition:
      m07: [0.19560945164485086, 0.20779528223510127]
  cup_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_weight:
    pre: [0.9166666666666666, 0.020833333333333332, 0.020833333333333332, 0.020833333333333332, 0.020833333333333332]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m07:
      - [0.9990917347865579, 0.00022706630336058134, 0.00022706630336058134, 0.00022706630336058134, 0.00022706630336058134]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m07: 0}
  kettle_distance:
    pre: {mean: 0.01547764158666646, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m07: {weight: 1.0, bias: -1.490568960844816e-05, std: 0.0006798201127340255}
    postcondition:
      m07: [0.013061499293022118, 0.017863972501093905]
  kettle_contact:
    pre: [0.022222222222222223, 0.9777777777777777]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00022722108611679165, 0.9997727789138833]
    postcondition: {m07: 1}
  kettle_weight:
    pre: [0.02127659574468085, 0.02127659574468085, 0.9361702127659575, 0.02127659574468085]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m07:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00022711787417669773, 0.9768339768339769, 0.022711787417669774, 0.00022711787417669773]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m07: 1}
  hand_distance:
    pre: {mean: 0.2216381902257616, std: 0.028298990781045686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m07: {weight: 0.9829639627812082, bias: 0.005010596041878664, std: 0.0016327628702873399}
    postcondition:
      m07: [0.13840021617688142, 0.3073456834428157]
  hand_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  hand_weight:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.15547699957414157, std: 0.12372144732114085}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -1.057860278425761e-05, std: 0.0001}
    postcondition:
      m07: [-0.21950708704679167, 0.5304399289895062]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.13637902861399046, std: 0.13858690709756882}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -4.410897347336608e-06, std: 0.0001}
    postcondition:
      m07: [-0.2836322206093521, 0.5563814560426384]
  teabag_kettle_distance:
    pre: {mean: 0.2757936764423568, std: 0.0846422599751345}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 0.001885671501097614, std: 0.0012309835061034811}
    postcondition:
      m07: [0.022149751592996536, 0.5332089442939123]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.1357836985617183, std: 0.13220186191893354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -9.21248582437967e-06, std: 0.0004347070520733975}
    postcondition:
      m07: [-0.2645642842768471, 0.5361132564286348]
  teabag_hand_distance:
    pre: {mean: 0.3470555597452583, std: 0.09482067378112102}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -2.366606622897227e-05, std: 0.0001329729594119459}
    postcondition:
      m07: [0.05960176226527275, 0.6344620250927857]
  cup_kettle_distance:
    pre: {mean: 0.1862310272531877, std: 0.00029876429930041207}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 0.0023043423552399672, std: 0.0012851376769802475}
    postcondition:
      m07: [0.1845818695686621, 0.1924888696481932]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.008180079272417538, std: 0.003929000317069084}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -4.49356035555077e-05, std: 0.0004749798542277828}
    postcondition:
      m07: [-0.004105791368154775, 0.020376078705878833]
  cup_hand_distance:
    pre: {mean: 0.25719483857101494, std: 0.03126422534683185}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -1.6292069002206197e-05, std: 0.0001}
    postcondition:
      m07: [0.16243489842382736, 0.3519221945801981]
  kettle_hand_distance:
    pre: {mean: 0.21752844571882493, std: 0.028510881700699382}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 0.0011330203056205024, std: 0.0007373192428993409}
    postcondition:
      m07: [0.13362757306245254, 0.3036953589864381]
