format: skilligent.affordance/1
name: aff38
action: m09
actions: [m09]
action_prior: [1.0]
cluster:
  pattern: -00-00-00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 23
  primitives: {m09: 23}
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
    pre: {mean: 0.33299931513627246, std: 0.03875452513154168}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m09: {weight: 1.0, bias: -0.06026068186401254, std: 0.017620591875535503}
    postcondition:
      m09: [0.13782309904696036, 0.40765416749755956]
  teabag_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_distance:
    pre: {mean: 0.3165496581897958, std: 0.034472810022707}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m09: {weight: 1.0, bias: -0.05409813927393188, std: 0.015004338365533186}
    postcondition:
      m09: [0.12731842846664007, 0.39758460936508777]
  cup_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571, 0.03571428571428571]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m09:
      - [0.9983361064891845, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686, 0.00041597337770382686]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m09: 0}
  kettle_distance:
    pre: {mean: 0.12958044939395114, std: 0.012753475418556358}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m09: {weight: 0.05391604955334425, bias: 0.009215642982651227, std: 0.004233946281440748}
    postcondition:
      m09: [0.0032927585245106847, 0.029111459302129543]
  kettle_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  kettle_weight:
    pre: [0.8888888888888888, 0.037037037037037035, 0.037037037037037035, 0.037037037037037035]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.9987515605493131, 0.0004161464835622138, 0.0004161464835622138, 0.0004161464835622138]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 0}
  hand_distance:
    pre: {mean: 0.35699329763436416, std: 0.0336883683035662}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m09: {weight: 1.0, bias: 0.0010658214353828415, std: 0.0036229488072318313}
    postcondition:
      m09: [0.2545721419775243, 0.4615460961619694]
  hand_contact:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  hand_weight:
    pre: [0.96, 0.04]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9995835068721366, 0.0004164931278633902]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.038203929192937906, std: 0.004142569022646706}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9565614427327879, bias: 0.0017452733297081237, std: 0.0003419611046035268}
    postcondition:
      m09: [0.026413983429352778, 0.050165374483779376]
  teabag_kettle_distance:
    pre: {mean: 0.26791104177682423, std: 0.0469114851179666}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -3.851798272020351e-05, std: 0.00010352050742467693}
    postcondition:
      m09: [0.12779911216959497, 0.4079459354186129]
  teabag_hand_distance:
    pre: {mean: 0.26519683836666086, std: 0.029459222255684894}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9998574550486672, bias: 2.3934276428332732e-06, std: 0.00015740039273689095}
    postcondition:
      m09: [0.17726696735257638, 0.35305589129519377]
  cup_kettle_distance:
    pre: {mean: 0.25894307061379823, std: 0.047199252978782996}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -4.860770070761032e-06, std: 0.0001}
    postcondition:
      m09: [0.11809086482109654, 0.3997855548663585]
  cup_hand_distance:
    pre: {mean: 0.25023695799062246, std: 0.029170879158853982}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 2.493329226036077e-06, std: 0.0001}
    postcondition:
      m09: [0.16318177750662402, 0.3372971251330731]
  kettle_hand_distance:
    pre: {mean: 0.3619383158979489, std: 0.03506759866503164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.999999979145925, bias: -1.3225935390360138e-07, std: 0.0001}
    postcondition:
      m09: [0.2572979368138585, 0.4665784153675536]
