format: skilligent.affordance/1
name: aff24
action: m28
actions: [m28]
action_prior: [1.0]
cluster:
  pattern: +00+00+00+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 49
  primitives: {m28: 49}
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
    pre: {mean: 0.040889531492075464, std: 0.015542725423251948}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m28: {weight: 1.0, bias: 0.03665771860235231, std: 0.007793222612159635}
    postcondition:
      m28: [0.009889143909455153, 0.1452053562794004]
  teabag_contact:
    pre: [0.9803921568627451, 0.0196078431372549]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9998000399920016, 0.00019996000799840034]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_weight:
    pre: [0.9803921568627451, 0.0196078431372549]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9998000399920016, 0.00019996000799840034]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_distance:
    pre: {mean: 0.008029233500863492, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m28: {weight: 1.0, bias: 0.039597132891933624, std: 0.0015947032180664686}
    postcondition:
      m28: [0.038212289989058096, 0.05704044279653611]
  cup_contact:
    pre: [0.9803921568627451, 0.0196078431372549]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9998000399920016, 0.00019996000799840034]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_weight:
    pre: [0.9259259259259259, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517, 0.018518518518518517]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m28:
      - [0.9992006394884094, 0.00019984012789768188, 0.00019984012789768188, 0.00019984012789768188, 0.00019984012789768188]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m28: 0}
  kettle_distance:
    pre: {mean: 0.30664088435747683, std: 0.042309647401289625}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m28: {weight: 0.9553454919826093, bias: 0.03458196674481029, std: 0.002107321190452984}
    postcondition:
      m28: [0.20674236664666693, 0.44831753989990586]
  kettle_contact:
    pre: [0.9803921568627451, 0.0196078431372549]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9998000399920016, 0.00019996000799840034]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  kettle_weight:
    pre: [0.9433962264150944, 0.018867924528301886, 0.018867924528301886, 0.018867924528301886]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.9994003597841297, 0.00019988007195682593, 0.00019988007195682593, 0.00019988007195682593]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  hand_distance:
    pre: {mean: 0.06809179302895779, std: 0.0018375466267085713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m28: {weight: 1.0, bias: 0.03945976482920684, std: 0.0018375466267085713}
    postcondition:
      m28: [0.10112182187067618, 0.11398129384565305]
  hand_contact:
    pre: [0.9803921568627451, 0.0196078431372549]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9998000399920016, 0.00019996000799840034]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  hand_weight:
    pre: [0.9803921568627451, 0.0196078431372549]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9998000399920016, 0.00019996000799840034]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_cup_distance:
    pre: {mean: 0.03610256159357932, std: 0.009659650265328622}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 0.9948107659600839, bias: 0.00028144106046656584, std: 0.0006159751411219638}
    postcondition:
      m28: [0.007460410585183312, 0.06493290543980934]
  teabag_kettle_distance:
    pre: {mean: 0.29303949356454406, std: 0.04305847105263731}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 0.9766034529368987, bias: 0.005041288606430421, std: 0.01265757583693833}
    postcondition:
      m28: [0.16018475743307317, 0.42226458230381536]
  teabag_hand_distance:
    pre: {mean: 0.032362398080139645, std: 0.02380115512858344}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 0.8699664928295606, bias: 0.0030802853521796647, std: 0.007604559232827601}
    postcondition:
      m28: [-0.03458816261884773, 0.09705713723787343]
  cup_kettle_distance:
    pre: {mean: 0.3031712142000817, std: 0.042434607273974995}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.000726655279085174, std: 0.005206389829823651}
    postcondition:
      m28: [0.17389046479132025, 0.4309986530506728]
  cup_hand_distance:
    pre: {mean: 0.06039368051572272, std: 0.0007436981924271166}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 7.722664814625064e-05, std: 0.00023341345587471607}
    postcondition:
      m28: [0.05750488052658337, 0.0634369338011546]
  kettle_hand_distance:
    pre: {mean: 0.2837479656557469, std: 0.04508710738591867}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 0.9999999889488438, bias: 3.004446647252392e-09, std: 0.0001}
    postcondition:
      m28: [0.14921014849057646, 0.4182857825583245]
