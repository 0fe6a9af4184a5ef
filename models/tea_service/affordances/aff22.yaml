format: skilligent.affordance/1
name: aff22
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: +00----00000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 20
  primitives: {m27: 20}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0001}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0001}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0001}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0001}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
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
cpds:
  teabag_distance:
    pre: {mean: 0.04352879018358529, std: 0.0015992711255240432}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: 0.005000293158815233, std: 0.000674919969550451}
    postcondition:
      m27: [0.045635704394545736, 0.051422462290255315]
  teabag_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.010167329619427415, std: 0.0011963931969805246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -0.002411593542521998, std: 0.001204136647380134}
    postcondition:
      m27: [0.006835715439917072, 0.008675756713893762]
  cup_contact:
    pre: [0.045454545454545456, 0.9545454545454546]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9524036173250833, 0.04759638267491671]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.04, 0.04, 0.84, 0.04, 0.04]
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
      - [0.9510456273764256, 0.00047528517110266154, 0.04752851711026616, 0.00047528517110266154, 0.00047528517110266154]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.29962752412121224, std: 0.042685517480041325}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -0.001305354743578234, std: 0.00036460699429954327}
    postcondition:
      m27: [0.21465782308274634, 0.3819865156725217]
  kettle_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.875, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.998573466476462, 0.00047551117451260095, 0.00047551117451260095, 0.00047551117451260095]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.06792142946066179, std: 0.0003866743965243007}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -2.0870881128614433e-05, std: 0.00010631234809706728}
    postcondition:
      m27: [0.06702714179389956, 0.06877397536516679]
  hand_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
