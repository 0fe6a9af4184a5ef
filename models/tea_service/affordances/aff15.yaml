format: skilligent.affordance/1
name: aff15
action: m15
actions: [m15]
action_prior: [1.0]
cluster:
  pattern: +00+00000+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 52
  primitives: {m15: 50, m11: 2}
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
    pre: {mean: 0.2237484780470449, std: 0.032812902517574224}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m15: {weight: 0.9717076437425776, bias: 0.10141224274684556, std: 0.004499291948250468}
    postcondition:
      m15: [0.2221810518083063, 0.4154796464735486]
  teabag_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_distance:
    pre: {mean: 0.20353628376065266, std: 0.004699533003357484}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m15: {weight: 1.0, bias: 0.09509502917521177, std: 0.00500144325252587}
    postcondition:
      m15: [0.2927152477465696, 0.30454737812515914]
  cup_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_weight:
    pre: [0.9272727272727272, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m15:
      - [0.999216300940439, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m15: 0}
  kettle_distance:
    pre: {mean: 0.015407822199436837, std: 0.0005378374036262514}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m15: {weight: 1.0, bias: -2.680873938195962e-05, std: 0.0003984213207681605}
    postcondition:
      m15: [0.013429848661507374, 0.017332178258602386]
  kettle_contact:
    pre: [0.019230769230769232, 0.9807692307692307]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
    postcondition: {m15: 1}
  kettle_weight:
    pre: [0.018518518518518517, 0.9444444444444444, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m15:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.00019596315892612192, 0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m15: 1}
  hand_distance:
    pre: {mean: 0.22210395339785952, std: 0.0297599983730365}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m15: {weight: 0.7825845069963474, bias: 0.09014399675659387, std: 0.007204712347469091}
    postcondition:
      m15: [0.19080240819965363, 0.33711581105714117]
  hand_contact:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  hand_weight:
    pre: [0.9807692307692307, 0.019230769230769232]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_cup_distance:
    pre: {mean: 0.037810033639181756, std: 0.0046055986625769575}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -2.768947156501285e-05, std: 0.00021996314819608317}
    postcondition:
      m15: [0.02391549060895324, 0.05164919772628023]
  teabag_kettle_distance:
    pre: {mean: 0.21057734897548055, std: 0.032886124450060075}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 0.971103100963095, bias: 0.09951434118318764, std: 0.005070624733133449}
    postcondition:
      m15: [0.20751728718287732, 0.400496028348852]
  teabag_hand_distance:
    pre: {mean: 0.26817585375699876, std: 0.03934287391647077}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -9.836993661247184e-05, std: 0.00041686385196140427}
    postcondition:
      m15: [0.1505773206214561, 0.3855776470193164]
  cup_kettle_distance:
    pre: {mean: 0.1903254557077252, std: 0.004719944856062603}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 0.0, bias: 0.2837967341020381, std: 0.0011708643434937198}
    postcondition:
      m15: [0.28027754557947987, 0.2873159226245963]
  cup_hand_distance:
    pre: {mean: 0.25502794565489545, std: 0.0331892988027855}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -9.183487378353616e-06, std: 0.0001}
    postcondition:
      m15: [0.15594202741890895, 0.3540954969161253]
  kettle_hand_distance:
    pre: {mean: 0.21741434374054439, std: 0.030327964491561984}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 0.7847465038785383, bias: 0.08436587797612573, std: 0.007555381112664942}
    postcondition:
      m15: [0.18047000449795633, 0.329492043741173]
