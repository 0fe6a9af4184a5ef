format: skilligent.affordance/1
name: aff41
action: m00
actions: [m00]
action_prior: [1.0]
cluster:
  pattern: -00+00+00+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 5
  primitives: {m00: 5}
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
    pre: {mean: 0.48812573029664297, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m00: {weight: 1.0, bias: -0.46038591387583105, std: 0.002472717351181521}
    postcondition:
      m00: [0.020311923047113475, 0.035167709794510164]
  teabag_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  teabag_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  cup_distance:
    pre: {mean: 0.3540540259809208, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m00: {weight: 1.0, bias: 0.010906956001215561, std: 0.0015947032180664686}
    postcondition:
      m00: [0.35727322145632906, 0.3726487425079436]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  cup_weight:
    pre: [0.6, 0.1, 0.1, 0.1, 0.1]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m00:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m00: 0}
  kettle_distance:
    pre: {mean: 0.35202946379693606, std: 0.0003984213207681605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m00: {weight: 1.0, bias: 0.16602383195602138, std: 0.0025132353104821608}
    postcondition:
      m00: [0.5107524020523977, 0.5253541894535174]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0}
  hand_distance:
    pre: {mean: 0.33323722713579657, std: 0.0018375466267085713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m00: {weight: 1.0, bias: 0.09049786500115028, std: 0.0018375466267085713}
    postcondition:
      m00: [0.41703276325447475, 0.4304374210194189]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  teabag_cup_distance:
    pre: {mean: 0.36812085938736744, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.3540618308038876e-05, std: 0.0001}
    postcondition:
      m00: [0.36780890454121484, 0.3684057329969038]
  teabag_kettle_distance:
    pre: {mean: 0.52396990144563, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.4603581487282469e-05, std: 0.0001}
    postcondition:
      m00: [0.5236568769408321, 0.5242537187874536]
  teabag_hand_distance:
    pre: {mean: 0.4350323998441407, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -9.33985581301755e-06, std: 0.0001}
    postcondition:
      m00: [0.4347246614857425, 0.43532145849091286]
  cup_kettle_distance:
    pre: {mean: 0.20589257939056166, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 1.409277561870148e-07, std: 0.0001}
    postcondition:
      m00: [0.2055943257318998, 0.20619111490473588]
  cup_hand_distance:
    pre: {mean: 0.24243186607884715, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.9251078490489792e-06, std: 0.0001}
    postcondition:
      m00: [0.24213154638458007, 0.24272833555741613]
  kettle_hand_distance:
    pre: {mean: 0.38661381539825823, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -6.176172364646959e-07, std: 0.0001}
    postcondition:
      m00: [0.3863148031946037, 0.3869115923674398]
