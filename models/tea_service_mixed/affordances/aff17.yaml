format: skilligent.affordance/1
name: aff17
action: m20
actions: [m20]
action_prior: [1.0]
cluster:
  pattern: +--000000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 50
  primitives: {m20: 50}
  fixed:
    m20: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.01271864497175578, std: 0.0017635590371697905}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m20: {weight: 1.0, bias: 0.09050037044154054, std: 0.03441074222019244}
    postcondition:
      m20: [-0.001278230164266897, 0.20771626099085955]
  teabag_contact:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.98039600078416, 0.019603999215840034]
    postcondition: {m20: 0}
  teabag_weight:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.98039600078416, 0.019603999215840034]
    postcondition: {m20: 0}
  cup_distance:
    pre: {mean: 0.08566206719779135, std: 0.005499486136382186}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m20: {weight: 0.9940497830795862, bias: 0.0015394937521702482, std: 0.001571591942086076}
    postcondition:
      m20: [0.06937940117666436, 0.10400430495990301]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  cup_weight:
    pre: [0.9272727272727272, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m20:
      - [0.999216300940439, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m20: 0}
  kettle_distance:
    pre: {mean: 0.23881762076271693, std: 0.0389894461027023}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m20: {weight: 0.9981838705853892, bias: 0.0005237404805653118, std: 0.0006798201127340255}
    postcondition:
      m20: [0.12093683551253635, 0.3568784395624389]
  kettle_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  kettle_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m20:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m20: 0}
  hand_distance:
    pre: {mean: 0.21843827226183699, std: 0.03358772739052201}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m20: {weight: 0.9957346529446004, bias: 0.0006761606789524332, std: 0.0016327628702873399}
    postcondition:
      m20: [0.11669877469101671, 0.31966666110780495]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m20:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m20: 0}
  teabag_cup_distance:
    pre: {mean: 0.07891514483219432, std: 0.005345223579660359}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -0.04189190263610203, std: 0.0077389946762119665}
    postcondition:
      m20: [0.02091118560559009, 0.05313529878659451]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.010318255940015534, std: 0.0034166546797662683}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -0.008036756263938597, std: 0.0035704397651899152}
    postcondition:
      m20: [-0.0009444067364243643, 0.005507406088578236]
  teabag_kettle_distance:
    pre: {mean: 0.22858995564774984, std: 0.03968862261278504}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 0.025506128192086773, std: 0.012025612720205397}
    postcondition:
      m20: [0.1420325152872688, 0.36615965239240444]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2281407600859915, std: 0.03972288979374378}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 0.00986654941821046, std: 0.004078727048538111}
    postcondition:
      m20: [0.11957873387249589, 0.356435885135908]
  teabag_hand_distance:
    pre: {mean: 0.21957751283878457, std: 0.03356334676387009}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 0.04663180171016265, std: 0.02088913754957048}
    postcondition:
      m20: [0.1368769698072273, 0.3955416592906672]
  cup_kettle_distance:
    pre: {mean: 0.2465672213849066, std: 0.03779070218911048}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 3.1458714760840835e-05, std: 0.0001}
    postcondition:
      m20: [0.1320191949159255, 0.3611781652834094]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23765532305447884, std: 0.03899159511330189}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 3.192774006404775e-05, std: 0.0001}
    postcondition:
      m20: [0.11946753816840604, 0.3559069634206796]
  cup_hand_distance:
    pre: {mean: 0.25501583242772297, std: 0.03320676849509967}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: 3.2473678295198985e-05, std: 0.00013054535755621782}
    postcondition:
      m20: [0.15437537197674917, 0.35572124023528723]
  kettle_hand_distance:
    pre: {mean: 0.32832799758942977, std: 0.052044190000057104}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m20: {weight: 1.0, bias: -1.1606855471191223e-09, std: 0.0001}
    postcondition:
      m20: [0.17059534095491974, 0.4860606519025687]
