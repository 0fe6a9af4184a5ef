format: skilligent.affordance/1
name: aff67
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: -00+0000-+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 8
  primitives: {m06: 8}
  fixed:
    m06: [teabag_distance, cup_distance, kettle_distance, teabag_cup_horizontal_distance, teabag_kettle_distance,
      teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.4167473176760362, std: 0.04734749635881441}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m06: {weight: 0.7788393157345536, bias: 0.03145190244917099, std: 0.003230516395419884}
    postcondition:
      m06: [0.2436075615068243, 0.4684546348575469]
  teabag_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.16830017104380535, std: 0.0025197309556036344}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m06: {weight: 1.0, bias: 0.03100544281807183, std: 0.00235365227593361}
    postcondition:
      m06: [0.1943847762353194, 0.20422645148843493]
  cup_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.6923076923076923, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9955752212389382, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.013159694432778372, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m06: {weight: 1.0, bias: 0.00231525005848875, std: 0.0006798201127340255}
    postcondition:
      m06: [0.013055682684862834, 0.017894206297671408]
  kettle_contact:
    pre: [0.1, 0.9]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
    postcondition: {m06: 1}
  kettle_weight:
    pre: [0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.75]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.001107419712070875, 0.001107419712070875, 0.8870431893687708, 0.1107419712070875]
    postcondition: {m06: 2}
  hand_distance:
    pre: {mean: 0.19032520273455328, std: 0.03519228078559709}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m06: {weight: 1.0, bias: 0.03498451983367726, std: 0.011853431196670164}
    postcondition:
      m06: [0.10085883240958779, 0.3497606127268732]
  hand_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_cup_distance:
    pre: {mean: 0.2745052953702535, std: 0.052466425057582464}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.8884807149125576e-05, std: 0.0001}
    postcondition:
      m06: [0.11547301332902554, 0.43349980779718317]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.2704857397223882, std: 0.053271846270152544}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.9187591240310553e-05, std: 0.0001}
    postcondition:
      m06: [0.10901176422659872, 0.43192134003569704]
  teabag_kettle_distance:
    pre: {mean: 0.40644120755702473, std: 0.0478299053464227}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.3531790093014977, std: 0.038375450948020966}
    postcondition:
      m06: [0.23687222937824395, 0.4694857892247515]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3726372059297864, std: 0.052472123408117965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.2642995406730869, std: 0.051823820071951854}
    postcondition:
      m06: [0.10723446387831814, 0.4213646174678557]
  teabag_hand_distance:
    pre: {mean: 0.48027982596801666, std: 0.005245449056724434}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.2048988478140232e-05, std: 0.0001}
    postcondition:
      m06: [0.4643701486995055, 0.4961654052595716]
  cup_kettle_distance:
    pre: {mean: 0.15573687292123065, std: 0.0029171697184732902}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.18618300713270813, std: 0.000339899090762031}
    postcondition:
      m06: [0.1850672529068798, 0.18729876135853646]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.10496432164519734, std: 0.0039511441362938965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.007664821624541339, std: 0.0038908934349666927}
    postcondition:
      m06: [-0.00413524905099555, 0.01946489230007823]
  cup_hand_distance:
    pre: {mean: 0.25494029808597085, std: 0.04885372076056414}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m06: [0.10687709284760488, 0.4030035033243368]
  kettle_hand_distance:
    pre: {mean: 0.1922121209291053, std: 0.03602481430699153}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.02700024983767037, std: 0.01109581918106817}
    postcondition:
      m06: [0.09406979072801677, 0.3443549508055346]
