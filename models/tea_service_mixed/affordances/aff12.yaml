format: skilligent.affordance/1
name: aff12
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: -00-00+00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m13: 23, m04: 2, m22: 2}
  fixed:
    m13: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.2816983692936061, std: 0.05549078666488192}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m13: {weight: 0.34552491631534854, bias: 0.03288624502298115, std: 0.04823744539401815}
    postcondition:
      m13: [-0.02726722137684834, 0.28770732237549745]
  teabag_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.2572459925185917, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m13: {weight: 1.0, bias: -0.13441524328230967, std: 0.043299240910768436}
    postcondition:
      m13: [-0.009069478942615089, 0.254730977415179]
  cup_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9983361064891845, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.06942988603066513, std: 0.000706733719658707}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m13: {weight: 1.0, bias: 0.17121024951385203, std: 0.05278950723585316}
    postcondition:
      m13: [0.07975411066643329, 0.4015261604226011]
  kettle_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  kettle_weight:
    pre: [0.8888888888888888, 0.037037037037037035, 0.037037037037037035, 0.037037037037037035]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.9987515605493131, 0.0004161464835622138, 0.0004161464835622138, 0.0004161464835622138]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m13: 0}
  hand_distance:
    pre: {mean: 0.2816308047843531, std: 0.05358731739447254}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m13: {weight: 0.478865209484077, bias: 0.07669908172698386, std: 0.04216091670116001}
    postcondition:
      m13: [0.061812867624397055, 0.3613116844900275]
  hand_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_cup_distance:
    pre: {mean: 0.05063529842241637, std: 0.045993243866871585}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -8.504964787182678e-05, std: 0.00038823765260828007}
    postcondition:
      m13: [-0.08896936854179738, 0.19006986609088644]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.01866002935612109, std: 0.054126396483047824}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 3.453441895375131e-05, std: 0.00013167152941531338}
    postcondition:
      m13: [-0.14530116813636518, 0.18269029568651485]
  teabag_kettle_distance:
    pre: {mean: 0.2514184266120024, std: 0.05521238948557597}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -3.4887127182499187e-06, std: 0.0001}
    postcondition:
      m13: [0.08409080934483337, 0.4187390664537348]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.23575258778155067, std: 0.054571854979708255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.869922925176978e-05, std: 0.0001}
    postcondition:
      m13: [0.07033445381597098, 0.4011333232886267]
  teabag_hand_distance:
    pre: {mean: 0.26186242073754995, std: 0.049771882209233065}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 5.089033973662319e-05, std: 0.00025187338404409384}
    postcondition:
      m13: [0.11124303644281586, 0.41258358571175735]
  cup_kettle_distance:
    pre: {mean: 0.228494306920817, std: 0.002084307263401747}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 1.916719253957475e-06, std: 0.0001}
    postcondition:
      m13: [0.22216949914918446, 0.23482294813095742]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.21905315844349885, std: 0.002175431187926445}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 1.9262813565334027e-06, std: 0.0001}
    postcondition:
      m13: [0.21245245819377484, 0.22565771125593592]
  cup_hand_distance:
    pre: {mean: 0.24628406503892522, std: 0.031674823192387416}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -3.1867893353656185e-07, std: 0.0001}
    postcondition:
      m13: [0.15028462164460427, 0.342282871075379]
  kettle_hand_distance:
    pre: {mean: 0.2920291537368366, std: 0.053536543664402546}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -2.703815446415741e-08, std: 0.0001}
    postcondition:
      m13: [0.12977347301398737, 0.45428478038337694]
