format: skilligent.affordance/1
name: aff40
action: m01
actions: [m01]
action_prior: [1.0]
cluster:
  pattern: -00-00-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 26
  primitives: {m01: 23, m15: 2, m05: 1}
  fixed:
    m01: [cup_distance, kettle_distance, hand_distance]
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
    pre: {mean: 0.46772291150727696, std: 0.13643046621295737}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m01: {weight: 1.0, bias: -0.07067981505017197, std: 0.023903632888519887}
    postcondition:
      m01: [-0.05028539357492445, 0.8443715864891342]
  teabag_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_distance:
    pre: {mean: 0.344706976275752, std: 0.043545932601463166}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m01: {weight: 1.0, bias: -0.08228973733498648, std: 0.018044456031677463}
    postcondition:
      m01: [0.11619878598594366, 0.4086356918955871]
  cup_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.9983361064891845, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0}
  kettle_distance:
    pre: {mean: 0.15635962011571203, std: 0.027921956233797}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m01: {weight: 0.0, bias: 0.018837127885537885, std: 0.007988375568384864}
    postcondition:
      m01: [-0.005548264959320891, 0.04322252073039666]
  kettle_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  kettle_weight:
    pre: [0.8888888888888888, 0.037037037037037035, 0.037037037037037035, 0.037037037037037035]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9987515605493131, 0.0004161464835622138, 0.0004161464835622138, 0.0004161464835622138]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0}
  hand_distance:
    pre: {mean: 0.38878273358119175, std: 0.037201960660238245}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m01: {weight: 1.0, bias: -0.026302989299878888, std: 0.014130927224236601}
    postcondition:
      m01: [0.24140391513262072, 0.4835555734300051]
  hand_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  hand_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_cup_distance:
    pre: {mean: 0.15834405145877392, std: 0.13640137812229663}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0009259941033672456, std: 0.004438398094466497}
    postcondition:
      m01: [-0.251111602035729, 0.5696516931600113]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.13968276435165333, std: 0.15056495818926008}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 5.230239540194413e-06, std: 0.0001}
    postcondition:
      m01: [-0.31658461689742307, 0.5959606060798099]
  teabag_kettle_distance:
    pre: {mean: 0.3917352435614488, std: 0.14854072887261668}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0002132667463087497, std: 0.0010944234018407943}
    postcondition:
      m01: [-0.05798033018460613, 0.8418773508001214]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.379115696613384, std: 0.1499978635660125}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -2.160170822053085e-05, std: 0.0001}
    postcondition:
      m01: [-0.07551851916649305, 0.8337067089768202]
  teabag_hand_distance:
    pre: {mean: 0.3423185390592743, std: 0.0974374135666634}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0006346518089557327, std: 0.003065616958545446}
    postcondition:
      m01: [0.05003318175004734, 0.6358731999864127]
  cup_kettle_distance:
    pre: {mean: 0.25703894471168814, std: 0.04797058064628231}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.0695804740766957e-06, std: 0.0001}
    postcondition:
      m01: [0.11165334406868141, 0.4024224061937468]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.24839431601279185, std: 0.04951687874547482}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.187620469521492e-06, std: 0.0001}
    postcondition:
      m01: [0.09832229814110943, 0.39846395864353523]
  cup_hand_distance:
    pre: {mean: 0.25135741849371185, std: 0.028714457256779662}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 2.9461603600091357e-07, std: 0.0001}
    postcondition:
      m01: [0.16433056421326525, 0.33838486200623047]
  kettle_hand_distance:
    pre: {mean: 0.3662033251845413, std: 0.03845217865027716}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.0463387620109126e-07, std: 0.0001}
    postcondition:
      m01: [0.24966426844336514, 0.4827421726579652]
