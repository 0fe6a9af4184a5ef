format: skilligent.affordance/1
name: aff26
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 0000000+0000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 14
  primitives: {m02: 14}
  fixed:
    m02: [cup_distance, kettle_distance, hand_distance]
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
    pre: {mean: 0.37649756164257253, std: 0.14829164896319377}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m02: {weight: 1.0, bias: -0.0005876183817778495, std: 0.0016902735538046332}
    postcondition:
      m02: [-0.07426452926453836, 0.8260844157861278]
  teabag_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.24724188841652944, std: 0.03790627899782855}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m02: {weight: 1.0, bias: -0.0005461467579592641, std: 0.001571591942086076}
    postcondition:
      m02: [0.1311851662511359, 0.36220631706600437]
  cup_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.7894736842105263, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842, 0.05263157894736842]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9973404255319149, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.01421370047219352, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m02: {weight: 1.0, bias: -0.0021567113301778807, std: 0.0006798201127340255}
    postcondition:
      m02: [0.009902725179671744, 0.014211253104359535]
  kettle_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.06662225183211193, 0.9333777481678881]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  kettle_weight:
    pre: [0.8333333333333334, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.36177036118417794, std: 0.029447804640791574}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m02: {weight: 1.0, bias: 0.00047449445904112645, std: 0.0016327628702873399}
    postcondition:
      m02: [0.27284549117086065, 0.45164422011557737]
  hand_contact:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9375, 0.0625]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.15105144418126587, std: 0.1225598187303306}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -3.0366237625722596e-06, std: 0.0001}
    postcondition:
      m02: [-0.22039343408313541, 0.522490249198142]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.13024988283721378, std: 0.13906073827050347}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -2.593229879162998e-06, std: 0.0001}
    postcondition:
      m02: [-0.2912028417951271, 0.5516974210097964]
  teabag_kettle_distance:
    pre: {mean: 0.37199014424792937, std: 0.1498030496399688}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0002539426796932353, std: 0.0005957062558751187}
    postcondition:
      m02: [-0.08186121641344096, 0.8253336195499132]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.35500593456998253, std: 0.15448219073956812}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0003175425618801337, std: 0.0005916161657676792}
    postcondition:
      m02: [-0.11315115674414078, 0.8225279407603456]
  teabag_hand_distance:
    pre: {mean: 0.3603144329411457, std: 0.08481098644981955}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -1.3155145831912827e-06, std: 0.0001}
    postcondition:
      m02: [0.10327636802770085, 0.617349866825424]
  cup_kettle_distance:
    pre: {mean: 0.24323250878017239, std: 0.038802819559983236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0002523063768097974, std: 0.0005714281908724546}
    postcondition:
      m02: [0.12538917201792188, 0.36057123278880343]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23417465909258903, std: 0.040156876117193395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.00030596607530378184, std: 0.000567739094905203}
    postcondition:
      m02: [0.11218676231610132, 0.3555506237184692]
  cup_hand_distance:
    pre: {mean: 0.2656403499007311, std: 0.031559006905672565}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -4.6070619085553895e-09, std: 0.0001}
    postcondition:
      m02: [0.16999273152404856, 0.3612879590632899]
  kettle_hand_distance:
    pre: {mean: 0.36510993173961825, std: 0.028788085333328755}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.00021115022756280316, std: 0.0003059204598057893}
    postcondition:
      m02: [0.27781284477699153, 0.4519847182471193]
