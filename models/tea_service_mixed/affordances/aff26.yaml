format: skilligent.affordance/1
name: aff26
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 0000000+0000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 16
  primitives: {m02: 16}
  fixed:
    m02: [cup_distance, kettle_distance, hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.35274857388364955, std: 0.13906619955839325}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m02: {weight: 1.0, bias: -0.0004888143224588293, std: 0.0015498882480697656}
    postcondition:
      m02: [-0.06320388568054752, 0.7677234048029289]
  teabag_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.25479208621687444, std: 0.0359487066211169}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m02: {weight: 1.0, bias: -0.0005007968074652487, std: 0.0017112388178434773}
    postcondition:
      m02: [0.1462678014960953, 0.362314777322723]
  cup_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.85, 0.05, 0.05, 0.05]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9982384028185552, 0.0005871990604815031, 0.0005871990604815031, 0.0005871990604815031]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.014160039453493277, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m02: {weight: 1.0, bias: -0.0021491309983793037, std: 0.0011288154745483449}
    postcondition:
      m02: [0.008500434114686442, 0.015521382795541508]
  kettle_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.05878894767783657, 0.9412110523221634]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  kettle_weight:
    pre: [0.85, 0.05, 0.05, 0.05]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9982384028185552, 0.0005871990604815031, 0.0005871990604815031, 0.0005871990604815031]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.3573205544563142, std: 0.02747012126576558}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m02: {weight: 1.0, bias: 0.0003894163621690899, std: 0.0017263166711147682}
    postcondition:
      m02: [0.27519653238624436, 0.4402234092507223]
  hand_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.12443349073633811, std: 0.12197918751640875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -6.322050260295503e-07, std: 0.0001}
    postcondition:
      m02: [-0.23953652935731073, 0.4884022464199349]
  teabag_kettle_distance:
    pre: {mean: 0.3487268884274747, std: 0.14006786358636406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -2.474602045905022e-06, std: 0.000723969767169138}
    postcondition:
      m02: [-0.06849592740315963, 0.7659447550540173]
  teabag_hand_distance:
    pre: {mean: 0.3220572966849092, std: 0.09311640013889055}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -2.2335216622922788e-06, std: 0.0001}
    postcondition:
      m02: [0.04420220593007457, 0.599907920396419]
  cup_kettle_distance:
    pre: {mean: 0.25086027285238577, std: 0.036749099151874236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -3.156079607255502e-06, std: 0.0007474480713103959}
    postcondition:
      m02: [0.1412977334905689, 0.3604165000549882]
  cup_hand_distance:
    pre: {mean: 0.25281415748492714, std: 0.03399432694840536}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 1.234691463843779e-07, std: 0.0001}
    postcondition:
      m02: [0.15137664362945724, 0.35425191827868985]
  kettle_hand_distance:
    pre: {mean: 0.3602495440719733, std: 0.027385758110412422}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -8.89279719337617e-05, std: 0.0003528968792836031}
    postcondition:
      m02: [0.27830628738020036, 0.4420149448198788]
