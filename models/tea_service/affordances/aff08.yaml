format: skilligent.affordance/1
name: aff08
action: m08
actions: [m08]
action_prior: [1.0]
cluster:
  pattern: +00+00-00+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 50
  primitives: {m08: 50}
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
    pre: {mean: 0.13940873900451375, std: 0.03176326059411398}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m08: {weight: 0.47287104751220127, bias: 0.27173305465088915, std: 0.03264658604106966}
    postcondition:
      m08: [0.22991775623895405, 0.4453930659536631]
  teabag_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_distance:
    pre: {mean: 0.11888075770675269, std: 0.005477503538069142}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m08: {weight: 0.46389419291330075, bias: 0.26770772188125536, std: 0.03437792033510296}
    postcondition:
      m08: [0.21977423351139067, 0.4259373965497114]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  cup_weight:
    pre: [0.9272727272727272, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m08:
      - [0.999216300940439, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m08: 0}
  kettle_distance:
    pre: {mean: 0.2572191201489766, std: 0.04205669259237685}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m08: {weight: 0.0, bias: 0.13457116807884476, std: 0.016011830798019402}
    postcondition:
      m08: [0.08676315842891502, 0.1823791777287745]
  kettle_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  kettle_weight:
    pre: [0.9444444444444444, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m08:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m08: 0}
  hand_distance:
    pre: {mean: 0.21167776397888904, std: 0.033068379819273866}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m08: {weight: 0.0, bias: 0.35028785143342184, std: 0.036572421945605095}
    postcondition:
      m08: [0.24088257594200038, 0.4596931269248433]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m08: 0}
  teabag_cup_distance:
    pre: {mean: 0.03775960000345891, std: 0.004818780440591186}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 0.9851698885026898, bias: 0.000600539097153024, std: 0.00021015963343177924}
    postcondition:
      m08: [0.023614270028022574, 0.051986050016911034]
  teabag_kettle_distance:
    pre: {mean: 0.27089745313944186, std: 0.040734605980901104}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -5.4150070844773964e-05, std: 0.0001995536947978802}
    postcondition:
      m08: [0.14921795050909484, 0.3924686556280993]
  teabag_hand_distance:
    pre: {mean: 0.2683503033559923, std: 0.03932974795249993}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -3.058714205840141e-05, std: 0.00010753661344129931}
    postcondition:
      m08: [0.1509235283440426, 0.3857159040838252]
  cup_kettle_distance:
    pre: {mean: 0.26222986352932526, std: 0.04264443183211057}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: -2.460347421304743e-06, std: 0.0001}
    postcondition:
      m08: [0.13497425013140257, 0.38948055623240535]
  cup_hand_distance:
    pre: {mean: 0.255011700851335, std: 0.03320029858267505}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 1.2338513526632955e-06, std: 0.0001}
    postcondition:
      m08: [0.15594386536631566, 0.35408200403905965]
  kettle_hand_distance:
    pre: {mean: 0.3564271529540926, std: 0.0347900306759712}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m08: {weight: 1.0, bias: 4.162817505926064e-08, std: 0.0001}
    postcondition:
      m08: [0.2526151693687934, 0.46023921979574217]
