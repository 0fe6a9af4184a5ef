format: skilligent.affordance/1
name: aff36
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 0++000000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 12
  primitives: {m02: 12}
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
    pre: {mean: 0.009878767831031322, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m02: {weight: 1.0, bias: -0.0015546691011909307, std: 0.002472717351181521}
    postcondition:
      m02: [-0.0004689287951282761, 0.01711712625480906]
  teabag_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.07686395080707148, 0.9231360491929285]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.07686395080707148, 0.9231360491929285]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  cup_distance:
    pre: {mean: 0.27440763826248055, std: 0.062270172786389806}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m02: {weight: 0.9990928377301631, bias: 0.00044084927942860075, std: 0.0015947032180664686}
    postcondition:
      m02: [0.08889183856962662, 0.46030727200221816]
  cup_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.7647058823529411, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9969325153374233, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.5099545298469114, std: 0.05895879158556097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m02: {weight: 0.999033112583687, bias: 0.000784458226884092, std: 0.0003984213207681605}
    postcondition:
      m02: [0.3344755258901572, 0.686016313021832]
  kettle_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.8125, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9976976208749041, 0.0007674597083653109, 0.0007674597083653109, 0.0007674597083653109]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.43012553485696964, std: 0.04336274506896366}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m02: {weight: 0.9950992733071397, bias: 0.002840241534895163, std: 0.0018375466267085713}
    postcondition:
      m02: [0.3019730057058929, 0.5597426916979279]
  hand_contact:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9285714285714286, 0.07142857142857142]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.2768014858572365, std: 0.062167465194964695}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9726973691547012, bias: 0.005477639965440251, std: 0.00373353333543849}
    postcondition:
      m02: [0.09393803568687104, 0.4555053983869018]
  teabag_kettle_distance:
    pre: {mean: 0.512794394758222, std: 0.05905814192283723}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9630213378391466, bias: 0.016800761839158445, std: 0.0035791094989889244}
    postcondition:
      m02: [0.34058678546413634, 0.6806786263671373]
  teabag_hand_distance:
    pre: {mean: 0.43500805995960873, std: 0.04305909351705098}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9815292315149758, bias: 0.006415431647374487, std: 0.003012417731289783}
    postcondition:
      m02: [0.306955142378302, 0.5598219745063975]
  cup_kettle_distance:
    pre: {mean: 0.25583505335380147, std: 0.04423145652816957}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9999999990962847, bias: 2.186712325102924e-09, std: 0.0001}
    postcondition:
      m02: [0.12385044634473213, 0.3878196642738913]
  cup_hand_distance:
    pre: {mean: 0.2618744203559426, std: 0.026832654663688112}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m02: [0.1818066754203606, 0.3419421652915246]
  kettle_hand_distance:
    pre: {mean: 0.36155709400042174, std: 0.03359830568592915}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 0.9999999045657547, bias: 5.2704567423308056e-08, std: 0.0001}
    postcondition:
      m02: [0.2613011524118574, 0.4618130719882643]
