format: skilligent.affordance/1
name: aff02
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 0+0000000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 29
  primitives: {m02: 29}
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
    pre: {mean: 0.010194318626253121, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m02: {weight: 1.0, bias: -0.002236895404323912, std: 0.002472717351181521}
    postcondition:
      m02: [-2.89216800981075e-05, 0.01594376812395652]
  teabag_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.03332222592469177, 0.9666777740753082]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.27691820890584173, std: 0.05894391508782674}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m02: {weight: 0.9994001220428566, bias: 0.0005799497423026696, std: 0.0015947032180664686}
    postcondition:
      m02: [0.10148603939552739, 0.4531780436418529]
  cup_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.8823529411764706, 0.029411764705882353, 0.029411764705882353, 0.029411764705882353, 0.029411764705882353]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9986684420772302, 0.00033288948069241003, 0.00033288948069241003, 0.00033288948069241003, 0.00033288948069241003]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.5107034225685567, std: 0.05071941142044449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m02: {weight: 1.0, bias: 0.0005412192772323681, std: 0.0003984213207681605}
    postcondition:
      m02: [0.35973362127206676, 0.6627556624195112]
  kettle_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.9090909090909091, 0.030303030303030304, 0.030303030303030304, 0.030303030303030304]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9990009990009988, 0.00033300033300033295, 0.00033300033300033295, 0.00033300033300033295]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.4382603785972364, std: 0.039375398327893836}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m02: {weight: 0.9989482250734031, bias: 0.0015570687074261086, std: 0.0018375466267085713}
    postcondition:
      m02: [0.3218473094272125, 0.5568656826270536]
  hand_contact:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.967741935483871, 0.03225806451612903]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9996667777407531, 0.0003332222592469177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.27875268233237693, std: 0.05872673950371621}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0005547070059275756, std: 0.0026199865386494006}
    postcondition:
      m02: [0.10194931228495199, 0.45444663836794685]
  teabag_kettle_distance:
    pre: {mean: 0.5128072048622593, std: 0.050378823740751}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0005650492893180804, std: 0.00263440248548669}
    postcondition:
      m02: [0.36050317398030307, 0.6639811371655793]
  teabag_hand_distance:
    pre: {mean: 0.44307380367093974, std: 0.03949403476701977}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9968716534095299, bias: 0.0010598223110314415, std: 0.001790769336372003}
    postcondition:
      m02: [0.3251459250193729, 0.5603491500984882]
  cup_kettle_distance:
    pre: {mean: 0.2536252344789814, std: 0.0375322777895487}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 1.8302663656685854e-09, std: 0.0001}
    postcondition:
      m02: [0.14163055117117912, 0.3656199214473164]
  cup_hand_distance:
    pre: {mean: 0.2617115121363813, std: 0.033342901010355606}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m02: [0.16221765310431735, 0.3612053711684452]
  kettle_hand_distance:
    pre: {mean: 0.3504079141324664, std: 0.031679489387140526}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9999999105434656, bias: 5.0992927709882754e-08, std: 0.0001}
    postcondition:
      m02: [0.2558775899418122, 0.44493827761642046]
