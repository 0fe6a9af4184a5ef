format: skilligent.affordance/1
name: aff09
action: m09
actions: [m09]
action_prior: [1.0]
cluster:
  pattern: +00-00000+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 16
  primitives: {m09: 16}
  fixed:
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_kettle_horizontal_distance,
      teabag_hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance, cup_hand_distance, kettle_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0016902735538046332}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001571591942086076}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0006798201127340255}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0016327628702873399}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_cup_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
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
- [a, Y_teabag_cup_horizontal_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_kettle_horizontal_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_kettle_horizontal_distance]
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
- [Z_teabag_cup_horizontal_distance, S_teabag_cup_horizontal_distance]
- [S_teabag_cup_horizontal_distance, Y_teabag_cup_horizontal_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_kettle_horizontal_distance, S_teabag_kettle_horizontal_distance]
- [S_teabag_kettle_horizontal_distance, Y_teabag_kettle_horizontal_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_kettle_horizontal_distance, S_cup_kettle_horizontal_distance]
- [S_cup_kettle_horizontal_distance, Y_cup_kettle_horizontal_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.42946099841618623, std: 0.03552217362666985}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m09: {weight: 1.0, bias: 0.0728316918351152, std: 0.022422217238780084}
    postcondition:
      m09: [0.32913125621952666, 0.6754541242830762]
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
    pre: {mean: 0.2980800587169762, std: 0.0030222093641776577}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m09: {weight: 1.0, bias: -0.061949228398899235, std: 0.0023761590378242933}
    postcondition:
      m09: [0.23111184205087612, 0.2411498185852777]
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
    pre: [0.8095238095238095, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m09:
      - [0.997652582159624, 0.0005868544600938965, 0.0005868544600938965, 0.0005868544600938965, 0.0005868544600938965]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m09: 0}
  kettle_distance:
    pre: {mean: 0.015372955310162723, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m09: {weight: 1.0, bias: -0.00022729651745706872, std: 0.0006798201127340255}
    postcondition:
      m09: [0.012310770822670687, 0.01798054676274062]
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
    pre: {mean: 0.2624640608273286, std: 0.019304264380927475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m09: {weight: 0.765559103530133, bias: 0.1129558761673186, std: 0.01660890873816714}
    postcondition:
      m09: [0.2461457969084509, 0.3816294576578822]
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
    pre: {mean: 0.2699420960368041, std: 0.059417004798017994}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -1.1863202125806521e-05, std: 0.0001}
    postcondition:
      m09: [0.0898506227653108, 0.4500098429040457]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.26578111063467696, std: 0.06042306223369526}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -1.2075231760730679e-05, std: 0.0001}
    postcondition:
      m09: [0.0826399894296787, 0.4488980813761538]
  teabag_kettle_distance:
    pre: {mean: 0.42018347938643824, std: 0.036733971711221884}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 0.06981988636227386, std: 0.021457595125128893}
    postcondition:
      m09: [0.31605769805510825, 0.6639490334423161]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2567780836710127, std: 0.062272224868289525}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.4744560146057422, std: 0.059293680423030355}
    postcondition:
      m09: [0.29475181160518527, 0.6541602176062992]
  teabag_hand_distance:
    pre: {mean: 0.4107420221812189, std: 0.030469802401416498}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -5.192371275407337e-06, std: 0.0001}
    postcondition:
      m09: [0.3183925412630915, 0.5030811183567956]
  cup_kettle_distance:
    pre: {mean: 0.28326332805993665, std: 0.0030953072000546064}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.22301971793734032, std: 0.0006149251646685459}
    postcondition:
      m09: [0.22110738873736538, 0.22493204713731527]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.011345225323646565, std: 0.0048492083768617}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.20981393319028607, std: 0.0002693366692695605}
    postcondition:
      m09: [0.20889195935123592, 0.21073590702933623]
  cup_hand_distance:
    pre: {mean: 0.2627764895825839, std: 0.02334235529349023}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m09: [0.1920312451329939, 0.33352173403217394]
  kettle_hand_distance:
    pre: {mean: 0.254283857945999, std: 0.020066395944394716}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.30979525315225215, std: 0.02195127307010985}
    postcondition:
      m09: [0.24326528490660443, 0.37632522139789987]
