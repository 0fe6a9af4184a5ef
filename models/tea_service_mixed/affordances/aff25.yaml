format: skilligent.affordance/1
name: aff25
action: m00
actions: [m00]
action_prior: [1.0]
cluster:
  pattern: +00000-00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m00: 4, m01: 2, m21: 1}
  fixed:
    m00: [teabag_distance, cup_distance, kettle_distance, hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.46144719429640885, std: 0.028315310125287017}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m00: {weight: 1.0, bias: 0.09923619174315229, std: 0.02157140597247912}
    postcondition:
      m00: [0.41805627947973967, 0.7033104925993828]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  cup_distance:
    pre: {mean: 0.3488289137581863, std: 0.007558471679047351}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m00: {weight: 0.97021324983151, bias: 0.013873606865717203, std: 0.001571591942086076}
    postcondition:
      m00: [0.3287472711354175, 0.37587681070106777]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m00:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m00: 0}
  kettle_distance:
    pre: {mean: 0.3659995662220072, std: 0.02512772262058292}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m00: {weight: 0.0, bias: 0.17539920945155466, std: 0.015094483656732207}
    postcondition:
      m00: [0.1295590637608657, 0.2212393551422436]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0}
  hand_distance:
    pre: {mean: 0.3188583017195451, std: 0.02171250415465127}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m00: {weight: 0.0, bias: 0.3639962789574855, std: 0.013365294923424894}
    postcondition:
      m00: [0.32288947052944184, 0.40510308738552914]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  teabag_cup_distance:
    pre: {mean: 0.2571466915576033, std: 0.07231031122514076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1496353835814543e-05, std: 0.0001}
    postcondition:
      m00: [0.03798174015996464, 0.4762886502475702]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.25273121246024144, std: 0.07354707041125866}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1813799346664655e-05, std: 0.0001}
    postcondition:
      m00: [0.029817219232992603, 0.4756215780887969]
  teabag_kettle_distance:
    pre: {mean: 0.4987301605209845, std: 0.08748081634145}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2269478885190699e-05, std: 0.0001}
    postcondition:
      m00: [0.2335890891473344, 0.7638466929368644]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.48590781863159993, std: 0.08977029536271097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2782369664315896e-05, std: 0.0001}
    postcondition:
      m00: [0.213827043471229, 0.7579630290526422]
  teabag_hand_distance:
    pre: {mean: 0.4245670857774583, std: 0.06366465395232956}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.170476967106488e-06, std: 0.0001}
    postcondition:
      m00: [0.23161365696902886, 0.6175041736319535]
  cup_kettle_distance:
    pre: {mean: 0.2667945298852722, std: 0.04597217570768436}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 9.637479671253946e-08, std: 0.0001}
    postcondition:
      m00: [0.1274646353261344, 0.4061246171940034]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2585773895507162, std: 0.04728947105060532}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 2.3934463133645778e-08, std: 0.0001}
    postcondition:
      m00: [0.11525501858600418, 0.4018998083843546]
  cup_hand_distance:
    pre: {mean: 0.24801490284234973, std: 0.04267521743642924}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -2.0864268271275632e-06, std: 0.0001}
    postcondition:
      m00: [0.1186749445599756, 0.37735068827106966]
  kettle_hand_distance:
    pre: {mean: 0.36315463961788796, std: 0.02326223513363518}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.250197621323396e-07, std: 0.0001}
    postcondition:
      m00: [0.29265183302934006, 0.43365579616691174]
