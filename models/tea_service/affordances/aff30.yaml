format: skilligent.affordance/1
name: aff30
action: m21
actions: [m21]
action_prior: [1.0]
cluster:
  pattern: -00-00+---00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m21: 4}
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
    pre: {mean: 0.2688482775842953, std: 0.020450214705787718}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m21: {weight: 1.0, bias: -0.1195429964295156, std: 0.019287783964929067}
    postcondition:
      m21: [0.04241674520633845, 0.256193817103221]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_distance:
    pre: {mean: 0.2543744855508664, std: 0.005260936741617965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m21: {weight: 1.0, bias: -0.12777372786651697, std: 0.01174446920760614}
    postcondition:
      m21: [0.09998983536362618, 0.15321168000507265]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m21:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m21: 0}
  kettle_distance:
    pre: {mean: 0.03208599454386376, std: 0.0008301926914817649}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m21: {weight: 1.0, bias: 0.16779312859347223, std: 0.027092169532532618}
    postcondition:
      m21: [0.11857178314915102, 0.2811864631255209]
  kettle_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8003992015968063, 0.1996007984031936]
    postcondition: {m21: 0}
  kettle_weight:
    pre: [0.125, 0.625, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.7972166998011929, 0.1988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0}
  hand_distance:
    pre: {mean: 0.2813291367999911, std: 0.05868483555145235}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m21: {weight: 0.447098351202778, bias: 0.08142767363290021, std: 0.028214800124154404}
    postcondition:
      m21: [0.09197910735050192, 0.3224398263324521]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.03888694405503626, std: 0.004442646931208114}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 0.9999403081180015, bias: 1.5600435233718152e-06, std: 0.0001}
    postcondition:
      m21: [0.02562699762658422, 0.052145368100783414]
  teabag_kettle_distance:
    pre: {mean: 0.23787569134013564, std: 0.020575160571314755}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 0.7635379503791706, bias: 0.03284259640575555, std: 0.021863127137579902}
    postcondition:
      m21: [0.1341346101015251, 0.29480481833173683]
  teabag_hand_distance:
    pre: {mean: 0.2702101919354583, std: 0.028782794734993476}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 0.9995731260355573, bias: 0.00010886115161170412, std: 0.0001}
    postcondition:
      m21: [0.18435354821939753, 0.35605386656301385]
  cup_kettle_distance:
    pre: {mean: 0.22281354705517667, std: 0.005620189309743906}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -0.020627104684139273, std: 0.023319150761978682}
    postcondition:
      m21: [0.11623667714248224, 0.2881362075995925]
  cup_hand_distance:
    pre: {mean: 0.2537464166811835, std: 0.0376573850730486}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 3.554630439300821e-08, std: 0.0001}
    postcondition:
      m21: [0.1413783083634263, 0.36611459609154945]
  kettle_hand_distance:
    pre: {mean: 0.26345545139625826, std: 0.05720576425138798}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 0.01672062201823553, std: 0.016915377709264434}
    postcondition:
      m21: [0.0655380092824458, 0.4948141375465417]
