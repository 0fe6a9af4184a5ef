format: skilligent.affordance/1
name: aff56
action: m13
actions: [m13, m14]
action_prior: [0.7142857142857143, 0.2857142857142857]
cluster:
  pattern: +00+0000-+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m13: 9, m14: 3}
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
    pre: {mean: 0.1852424524182028, std: 0.03565145200039933}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m13: {weight: 1.0, bias: 0.03256410421085227, std: 0.009401884083846823}
      m14: {weight: 1.0, bias: 0.01874980172630823, std: 0.002856261746294213}
    postcondition:
      m13: [0.09442141094012764, 0.3206756500972522]
      m14: [0.09742541529757598, 0.37210724965363706]
  teabag_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  teabag_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  cup_distance:
    pre: {mean: 0.17508570305205984, std: 0.014983079549611783}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m13: {weight: 1.0, bias: 0.03270694371048696, std: 0.002855411384251403}
      m14: {weight: 1.0, bias: 0.018731446693614057, std: 0.0034069357587568658}
    postcondition:
      m13: [0.19474084085006602, 0.20452552865512555]
      m14: [0.20601323378855452, 0.23057783776249924]
  cup_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  cup_weight:
    pre: [0.7647058823529411, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m14:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0, m14: 0}
  kettle_distance:
    pre: {mean: 0.014615718168231, std: 0.000572241523669442}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m13: {weight: 1.0, bias: 0.0010413727193259621, std: 0.0003984213207681605}
      m14: {weight: 1.0, bias: -6.0056795248762555e-05, std: 0.0003984213207681605}
    postcondition:
      m13: [0.01377413235400541, 0.017187409265105136]
      m14: [0.013041792725486554, 0.017127450488488065]
  kettle_contact:
    pre: [0.07142857142857142, 0.9285714285714286]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m14:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m13: 1, m14: 1}
  kettle_weight:
    pre: [0.0625, 0.0625, 0.25, 0.625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0009970089730807579, 0.0009970089730807579, 0.8983050847457628, 0.09970089730807578]
      m14:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.7468982630272953, 0.2481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m13: 2, m14: 1}
  hand_distance:
    pre: {mean: 0.18407671355923236, std: 0.02747943499312257}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m13: {weight: 1.0, bias: 0.03914262148125786, std: 0.01686521111238721}
      m14: {weight: 0.9784318300663616, bias: 0.012545579742499832, std: 0.0018375466267085713}
    postcondition:
      m13: [0.10395572485896314, 0.34235127046059566]
      m14: [0.13570660910832033, 0.24998408615077555]
  hand_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  hand_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0}
  teabag_cup_distance:
    pre: {mean: 0.03692575030911988, std: 0.004386920588123609}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 1.1727588344967608e-05, std: 0.0001}
      m14: {weight: 1.0, bias: 2.9776542567287272e-08, std: 0.0001}
    postcondition:
      m13: [0.023423651159583028, 0.04958407788169242]
      m14: [0.023023418747855632, 0.05342982168443193]
  teabag_kettle_distance:
    pre: {mean: 0.1713924685014945, std: 0.0360443186142406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.03351516707582826, std: 0.009614076286503338}
      m14: {weight: 1.0, bias: 0.018610866615032806, std: 0.0038396123844750894}
    postcondition:
      m13: [0.0811400965006078, 0.30753670916528564]
      m14: [0.0841953454929901, 0.3592267212063208]
  teabag_hand_distance:
    pre: {mean: 0.23852356929844898, std: 0.04137649835531401}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9997794737451117, bias: 4.454612047445782e-05, std: 0.0001}
      m14: {weight: 0.9999973274745575, bias: 2.8017287417858583e-07, std: 0.0001}
    postcondition:
      m13: [0.11549075206989595, 0.3680845611908255]
      m14: [0.09345686769502656, 0.3639524267683977]
  cup_kettle_distance:
    pre: {mean: 0.16114054783722667, std: 0.015554624022326756}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0010161050238594595, bias: 0.18623869273957516, std: 0.00032721605406711924}
      m14: {weight: 1.0, bias: 0.018609685036666056, std: 0.003837234753303736}
    postcondition:
      m13: [0.18533009016424512, 0.18745754102418294]
      m14: [0.19385953735946865, 0.21649905051406193]
  cup_hand_distance:
    pre: {mean: 0.23237135500806128, std: 0.027175360473524857}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 3.7851578070050945e-07, std: 0.0001}
      m14: {weight: 1.0, bias: -5.814156128769454e-08, std: 0.0001}
    postcondition:
      m13: [0.15365067531007068, 0.3206241483457001]
      m14: [0.14990787075341447, 0.286240653155325]
  kettle_hand_distance:
    pre: {mean: 0.18244951526848094, std: 0.02831860102184258}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.03178407336736945, std: 0.015118484685457035}
      m14: {weight: 0.9706431613853084, bias: 0.01270049618999757, std: 0.0009469235944990119}
    postcondition:
      m13: [0.09565626456978465, 0.3347645094561773]
      m14: [0.12031886498649097, 0.2535801399914507]
