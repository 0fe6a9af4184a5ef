format: skilligent.affordance/1
name: aff25
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: 000000-+0000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m10: 9}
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
    pre: {mean: 0.2849526854158935, std: 0.0362586450806782}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m10: {weight: 1.0, bias: -0.0007467457679794633, std: 0.002472717351181521}
    postcondition:
      m10: [0.17545312925783385, 0.3929587500379943]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.27608035177737134, std: 0.03737159470776783}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m10: {weight: 1.0, bias: -0.0005775059008008164, std: 0.0015947032180664686}
    postcondition:
      m10: [0.16356548733669363, 0.38744020441644733]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.014611573389615128, std: 0.0003984213207681605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m10: {weight: 1.0, bias: -0.0026045943327059617, std: 0.0003984213207681605}
    postcondition:
      m10: [0.010355079130337404, 0.013658878983480931]
  kettle_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.0999000999000999, 0.9000999000999002]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.7692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 0}
  hand_distance:
    pre: {mean: 0.3455407013455465, std: 0.024640333337819002}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m10: {weight: 1.0, bias: 0.0004378400368326522, std: 0.0018375466267085713}
    postcondition:
      m10: [0.272185527431095, 0.4197715553336632]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.03880864700773944, std: 0.0038569010899914347}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9999595116526918, bias: 1.018103921884222e-06, std: 0.0001}
    postcondition:
      m10: [0.027295907058374456, 0.05032028056899099]
  teabag_kettle_distance:
    pre: {mean: 0.2806699900342229, std: 0.03659162635701822}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9840753270954478, bias: 0.003953846174517828, std: 0.0009949432911036955}
    postcondition:
      m10: [0.1726637644536539, 0.3876447523929896]
  teabag_hand_distance:
    pre: {mean: 0.25821056805167325, std: 0.04990173482110748}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9999430141088024, bias: 1.2797058447684541e-05, std: 0.0001}
    postcondition:
      m10: [0.10931275999365278, 0.407104541507915]
  cup_kettle_distance:
    pre: {mean: 0.27290655590846524, std: 0.03784630011116216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9833148305525975, bias: 0.004000121329199395, std: 0.0010139711646419648}
    postcondition:
      m10: [0.16126413972852754, 0.38344223048952236]
  cup_hand_distance:
    pre: {mean: 0.24481430165071, std: 0.033442282254139664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9999984190782795, bias: -1.0132071559840503e-07, std: 0.0001}
    postcondition:
      m10: [0.14502356505497832, 0.34460406154051654]
  kettle_hand_distance:
    pre: {mean: 0.34852122640652133, std: 0.025408884589931693}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.9937644934186988, bias: 0.0018011092517906052, std: 0.0007791716442463691}
    postcondition:
      m10: [0.27276611655553484, 0.42353214195912714]
