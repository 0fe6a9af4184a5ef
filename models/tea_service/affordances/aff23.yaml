format: skilligent.affordance/1
name: aff23
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: 0000--000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 37
  primitives: {m27: 37}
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
    pre: {mean: 0.03737226242931978, std: 0.011078609957089463}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m27: {weight: 1.0, bias: 0.00266099137239423, std: 0.005216148100222374}
    postcondition:
      m27: [-0.010165345993788807, 0.09023185359721685]
  teabag_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.007417270410899058, std: 0.0032515285179328278}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m27: {weight: 1.0, bias: 0.00046460729007929237, std: 0.002929263498544803}
    postcondition:
      m27: [0.0029826450865628133, 0.012781110315393888]
  cup_contact:
    pre: [0.02564102564102564, 0.9743589743589743]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9736911339121284, 0.026308866087871613]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.023809523809523808, 0.023809523809523808, 0.8333333333333334, 0.07142857142857142, 0.047619047619047616]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m27:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.9706050228310504, 0.00028538812785388137, 0.028538812785388133, 0.00028538812785388137, 0.00028538812785388137]
      - [0.6611842105263159, 0.0032894736842105274, 0.0032894736842105274, 0.3289473684210527, 0.0032894736842105274]
      - [0.4950980392156863, 0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.49019607843137253]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.30680295409797476, std: 0.04605006651433966}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m27: {weight: 0.997902295702467, bias: -0.00033740543291421054, std: 0.0003984213207681605}
    postcondition:
      m27: [0.1686900203083815, 0.4429539132711253]
  kettle_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.926829268292683, 0.024390243902439025, 0.024390243902439025, 0.024390243902439025]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9992111490928216, 0.0002629503023928478, 0.0002629503023928478, 0.0002629503023928478]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.0679275576859021, std: 0.0018375466267085713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m27: {weight: 1.0, bias: 6.366446500665824e-05, std: 0.0018375466267085713}
    postcondition:
      m27: [0.062411690472878166, 0.07357075382893935]
  hand_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997369113391213, 0.00026308866087871614]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.03556743078864035, std: 0.010327888617730829}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -2.246350129440634e-05, std: 0.0001}
    postcondition:
      m27: [0.004695183903977201, 0.0663947506707147]
  teabag_kettle_distance:
    pre: {mean: 0.2942257506103248, std: 0.04910800894056669}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.9427993421577094, bias: 0.015317531397823197, std: 0.003865710249043687}
    postcondition:
      m27: [0.15407830718938803, 0.4313484438488033]
  teabag_hand_distance:
    pre: {mean: 0.039735563367115076, std: 0.023368550650304198}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.007152029008046308, std: 0.0013302113569810376}
    postcondition:
      m27: [-0.037814414912237075, 0.1029814836303746]
  cup_kettle_distance:
    pre: {mean: 0.30441268203395966, std: 0.0484962799900966}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.9468973684583755, bias: 0.01411706657536233, std: 0.003919522184793837}
    postcondition:
      m27: [0.1648399821991088, 0.43988928603824096]
  cup_hand_distance:
    pre: {mean: 0.06706583037118469, std: 0.00048465921703356475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.02782570119967571, bias: 0.058393032388109126, std: 0.0001}
    postcondition:
      m27: [0.05974248858853874, 0.06077588370091294]
  kettle_hand_distance:
    pre: {mean: 0.28432219959335286, std: 0.04861581432423632}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -2.6941319715685904e-09, std: 0.0001}
    postcondition:
      m27: [0.13925493026733082, 0.42938946353111096]
