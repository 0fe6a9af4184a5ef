format: skilligent.affordance/1
name: aff09
action: m09
actions: [m09]
action_prior: [1.0]
cluster:
  pattern: +00-00000+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 16
  primitives: {m09: 16}
  fixed:
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_kettle_distance, teabag_hand_distance,
      cup_kettle_distance, cup_hand_distance, kettle_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.4293598011257133, std: 0.035445609211029516}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m09: {weight: 1.0, bias: 0.07296448857783211, std: 0.02250684872343063}
    postcondition:
      m09: [0.33175216695682674, 0.672896412450264]
  teabag_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_distance:
    pre: {mean: 0.2981209661233353, std: 0.0030372451347876117}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m09: {weight: 1.0, bias: -0.0619462151248212, std: 0.0022668958728801164}
    postcondition:
      m09: [0.23080528529923744, 0.24154421669779075]
  cup_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_weight:
    pre: [0.85, 0.05, 0.05, 0.05]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.9982384028185552, 0.0005871990604815031, 0.0005871990604815031, 0.0005871990604815031]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 0}
  kettle_distance:
    pre: {mean: 0.015348612423577221, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m09: {weight: 1.0, bias: -0.00012742696455888994, std: 0.0011288154745483449}
    postcondition:
      m09: [0.011370776798128267, 0.019071594119908396]
  kettle_contact:
    pre: [0.05555555555555555, 0.9444444444444444]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0005878894767783657, 0.9994121105232215]
    postcondition: {m09: 1}
  kettle_weight:
    pre: [0.05, 0.85, 0.05, 0.05]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.0005871990604815031, 0.9982384028185552, 0.0005871990604815031, 0.0005871990604815031]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 1}
  hand_distance:
    pre: {mean: 0.2624949564689889, std: 0.019331593717055274}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m09: {weight: 0.7634810085218096, bias: 0.1134716246199799, std: 0.016613301174280126}
    postcondition:
      m09: [0.24717188087344227, 0.38059119656018175]
  hand_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  hand_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.26994211882489483, std: 0.059417018861192224}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -1.1862868853233788e-05, std: 0.0001}
    postcondition:
      m09: [0.09263095122245188, 0.4472295606896314]
  teabag_kettle_distance:
    pre: {mean: 0.4200896310717312, std: 0.036767968468957815}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.4899017260105027, std: 0.057354320089718566}
    postcondition:
      m09: [0.3187590195214688, 0.6610444324995366]
  teabag_hand_distance:
    pre: {mean: 0.4107420334101314, std: 0.03046981010780738}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -5.192899047389704e-06, std: 0.0001}
    postcondition:
      m09: [0.3198182667604169, 0.501655414261751]
  cup_kettle_distance:
    pre: {mean: 0.28332316288369336, std: 0.003112557306722145}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.2229373386421333, std: 0.0006385400104384403}
    postcondition:
      m09: [0.22098579847829758, 0.22488887880596903]
  cup_hand_distance:
    pre: {mean: 0.2627764895825839, std: 0.02334235529349023}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m09: [0.19312352587744525, 0.3324294532877226]
  kettle_hand_distance:
    pre: {mean: 0.25434523766069683, std: 0.02011739664522664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.30971806282593783, std: 0.02201420129870172}
    postcondition:
      m09: [0.24402752245736836, 0.3754086031945073]
