format: skilligent.affordance/1
name: aff52
action: m11
actions: [m11]
action_prior: [1.0]
cluster:
  pattern: +00+0000+000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m11: 10, m20: 1}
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
    pre: {mean: 0.28017457046911576, std: 0.04758835077911075}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m11: {weight: 0.8102431050511614, bias: 0.12409779039315286, std: 0.01811055274105373}
    postcondition:
      m11: [0.223564982301447, 0.47864962635140224]
  teabag_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_distance:
    pre: {mean: 0.26822453310153604, std: 0.05025377588679953}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m11: {weight: 0.7924417726429924, bias: 0.11620956132305267, std: 0.011487635188736946}
    postcondition:
      m11: [0.2049033832613188, 0.4526203883394269]
  cup_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  cup_weight:
    pre: [0.7333333333333333, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m11:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m11: 0}
  kettle_distance:
    pre: {mean: 0.012021669019912418, std: 0.0003984213207681605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m11: {weight: 1.0, bias: 0.00015148236018600012, std: 0.0003984213207681605}
    postcondition:
      m11: [0.010200339320020029, 0.014145963440176807]
  kettle_contact:
    pre: [0.08333333333333333, 0.9166666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0009082652134423252, 0.9990917347865577]
    postcondition: {m11: 1}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.21428571428571427, 0.07142857142857142]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.12453300124533002, 0.0012453300124533003, 0.0012453300124533003, 0.8729763387297634]
      - [0.004926108374384236, 0.4926108374384236, 0.004926108374384236, 0.49753694581280783]
      - [0.003300330033003301, 0.003300330033003301, 0.33003300330033003, 0.6633663366336633]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 3}
  hand_distance:
    pre: {mean: 0.34977814016289227, std: 0.04116844211968291}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m11: {weight: 1.0, bias: 0.0017655792690269901, std: 0.0024454442616075748}
    postcondition:
      m11: [0.22790068730147833, 0.47518675156236007]
  hand_contact:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  hand_weight:
    pre: [0.9166666666666666, 0.08333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0}
  teabag_cup_distance:
    pre: {mean: 0.039921010894091155, std: 0.002901748465433357}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.9999561691521714, bias: 1.430490278142571e-06, std: 0.0001}
    postcondition:
      m11: [0.031257268729247396, 0.04858411449598387]
  teabag_kettle_distance:
    pre: {mean: 0.27501506783352025, std: 0.04807212751754146}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.8126020219693975, bias: 0.12000119085081033, std: 0.0182067471453245}
    postcondition:
      m11: [0.21487600262672915, 0.4720819794620307]
  teabag_hand_distance:
    pre: {mean: 0.25181221133261744, std: 0.03156483434467861}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.9999581099858796, bias: 1.1779604328415738e-05, std: 0.0001}
    postcondition:
      m11: [0.15762915375991238, 0.3459977312798026]
  cup_kettle_distance:
    pre: {mean: 0.26434190254977524, std: 0.050592570745644154}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.8048314703516463, bias: 0.10904378211422643, std: 0.011158797427907558}
    postcondition:
      m11: [0.19581205637236726, 0.44777687206545996]
  cup_hand_distance:
    pre: {mean: 0.23255252864668732, std: 0.023701132557007232}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.9999864772946948, bias: 2.422402503482468e-06, std: 0.0001}
    postcondition:
      m11: [0.1618292365158262, 0.30327437610392977]
  kettle_hand_distance:
    pre: {mean: 0.35125529999370275, std: 0.04076779502623143}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: -0.001861391574775051, std: 0.002713586211713555}
    postcondition:
      m11: [0.22690331096010852, 0.4718845058777468]
