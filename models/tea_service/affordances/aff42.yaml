format: skilligent.affordance/1
name: aff42
action: m01
actions: [m01]
action_prior: [1.0]
cluster:
  pattern: -00000+00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m01: 27}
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
    pre: {mean: 0.02795929160359578, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m01: {weight: 1.0, bias: -0.01757797205577349, std: 0.002472717351181521}
    postcondition:
      m01: [0.0011323064937702396, 0.01963033260187434]
  teabag_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_distance:
    pre: {mean: 0.29354094460110036, std: 0.052039212136352896}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m01: {weight: 0.99639511501367, bias: 0.002656299730759414, std: 0.0015947032180664686}
    postcondition:
      m01: [0.14034078130963426, 0.44993734466595403]
  cup_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  cup_weight:
    pre: [0.875, 0.03125, 0.03125, 0.03125, 0.03125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.998573466476462, 0.0003566333808844507, 0.0003566333808844507, 0.0003566333808844507, 0.0003566333808844507]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0}
  kettle_distance:
    pre: {mean: 0.5306332135350846, std: 0.04057443703549641}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m01: {weight: 0.9988171981528631, bias: 0.0036447298466864768, std: 0.0003984213207681605}
    postcondition:
      m01: [0.41271114631326444, 0.654589472560035]
  kettle_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  kettle_weight:
    pre: [0.9032258064516129, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.998929718159115, 0.0003567606136282554, 0.0003567606136282554, 0.0003567606136282554]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0}
  hand_distance:
    pre: {mean: 0.4454330045514751, std: 0.03003149313399055}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m01: {weight: 0.9886451725666129, bias: 0.011528314905325555, std: 0.0018375466267085713}
    postcondition:
      m01: [0.3630996072207773, 0.5407074018931898]
  hand_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  hand_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0}
  teabag_cup_distance:
    pre: {mean: 0.2973150135994921, std: 0.05116135178852877}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 2.4102673766311385e-10, std: 0.0001}
    postcondition:
      m01: [0.14465201800133512, 0.4499780096797027]
  teabag_kettle_distance:
    pre: {mean: 0.5360895960833959, std: 0.039771104737036884}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -2.9124998976345803e-09, std: 0.0001}
    postcondition:
      m01: [0.4174143883469798, 0.6547647979948122]
  teabag_hand_distance:
    pre: {mean: 0.45679417001653033, std: 0.028797113449535956}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 4.452755571667429e-10, std: 0.0001}
    postcondition:
      m01: [0.3708646229440554, 0.5427237179795563]
  cup_kettle_distance:
    pre: {mean: 0.2648127052699596, std: 0.04260425284508289}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 2.938442973511436e-09, std: 0.0001}
    postcondition:
      m01: [0.13768356518306382, 0.39194185123374137]
  cup_hand_distance:
    pre: {mean: 0.2518019993799077, std: 0.033365561823915584}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m01: [0.1522405220108432, 0.3513634767489722]
  kettle_hand_distance:
    pre: {mean: 0.3501297425684953, std: 0.035487057403511345}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.141379139350344e-08, std: 0.0001}
    postcondition:
      m01: [0.24423787202034453, 0.45602163594422895]
