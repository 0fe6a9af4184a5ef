format: skilligent.affordance/1
name: aff24
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: -+0000+00+00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 11
  primitives: {m02: 11}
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
    pre: {mean: 0.009858805092016271, std: 0.0008045442135058879}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: -0.0022360805809694896, std: 0.000810676692717193}
    postcondition:
      m02: [0.006955757679141043, 0.008289691342952515]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.08326394671107411, 0.9167360532889259]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.29073995645126977, std: 0.05194380172993919}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.000356121118494749, std: 0.0001}
    postcondition:
      m02: [0.189334445652644, 0.3928577094868849]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.75, 0.0625, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9966777408637875, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.5261613088514572, std: 0.05780972396587083}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.0004905888174596644, std: 0.0001}
    postcondition:
      m02: [0.41331019665641244, 0.639993598681421]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.42537656876862395, std: 0.034676819192510755}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.000956547693241918, std: 0.00023844381459309943}
    postcondition:
      m02: [0.35844713294892744, 0.49421909997480434]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
