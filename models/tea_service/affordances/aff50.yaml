format: skilligent.affordance/1
name: aff50
action: m05
actions: [m05]
action_prior: [1.0]
cluster:
  pattern: 000-00000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m05: 6}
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
    pre: {mean: 0.014398596651170903, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m05: {weight: 1.0, bias: -0.00284282462170722, std: 0.002472717351181521}
    postcondition:
      m05: [0.0019614396388460825, 0.02115010442008129]
  teabag_contact:
    pre: [0.125, 0.875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m05: 1}
  teabag_weight:
    pre: [0.125, 0.875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
    postcondition: {m05: 1}
  cup_distance:
    pre: {mean: 0.09516289259725057, std: 0.005492642898051236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m05: {weight: 0.8732835137129887, bias: 0.0024089684464088956, std: 0.0015947032180664686}
    postcondition:
      m05: [0.06943177971724702, 0.10159452762040823]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m05:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m05: 0}
  kettle_distance:
    pre: {mean: 0.23661058485878403, std: 0.030796769759379478}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m05: {weight: 0.9981404511100579, bias: -0.0006804528196876167, std: 0.0003984213207681605}
    postcondition:
      m05: [0.14375138506059215, 0.32722890111675534]
  kettle_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  kettle_weight:
    pre: [0.7, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0}
  hand_distance:
    pre: {mean: 0.21903385767074116, std: 0.039236604189122025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m05: {weight: 1.0, bias: 0.0029012413378230275, std: 0.0018375466267085713}
    postcondition:
      m05: [0.10386375835648921, 0.3400064396606391]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0}
  teabag_cup_distance:
    pre: {mean: 0.08871235687794993, std: 0.005469087574665519}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.8537394378887494, bias: 0.003018681149355928, std: 0.0016804458198713809}
    postcondition:
      m05: [0.06394246818701535, 0.09356936950123068]
  teabag_kettle_distance:
    pre: {mean: 0.22453924040800455, std: 0.029860808799194248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.002563000058716791, std: 0.002627037299527884}
    postcondition:
      m05: [0.13722272570475452, 0.3169817552286882]
  teabag_hand_distance:
    pre: {mean: 0.2199529321184348, std: 0.03886968447688236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.0037488092525536456, std: 0.0013387292233849777}
    postcondition:
      m05: [0.10728391710277396, 0.34011956563920304]
  cup_kettle_distance:
    pre: {mean: 0.2443155655362178, std: 0.029559363833559355}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9999996843440029, bias: 1.2562229427988866e-07, std: 0.0001}
    postcondition:
      m05: [0.15611159568518312, 0.33251963239249427]
  cup_hand_distance:
    pre: {mean: 0.2611622250664413, std: 0.03864007112676328}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 1.049968956223779e-08, std: 0.0001}
    postcondition:
      m05: [0.1458619604242391, 0.37646251070802245]
  kettle_hand_distance:
    pre: {mean: 0.3496602567958298, std: 0.028181994731615027}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9999992966876562, bias: 1.6402864770152328e-07, std: 0.0001}
    postcondition:
      m05: [0.2655661580186963, 0.43375419178950925]
