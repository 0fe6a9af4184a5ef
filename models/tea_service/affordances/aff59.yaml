format: skilligent.affordance/1
name: aff59
action: m14
actions: [m14]
action_prior: [1.0]
cluster:
  pattern: +00+0000-000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 4
  primitives: {m14: 4}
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
    pre: {mean: 0.22229043186206043, std: 0.03610727277038324}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {bias: 0.0009828659500336068, std: 0.0001965823941563234}
    postcondition:
      m14: [0.15286104510051202, 0.29368555052367606]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_distance:
    pre: {mean: 0.19965326489586385, std: 0.0004374709320994385}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {bias: 0.000997996294263316, std: 0.00018843228653307186}
    postcondition:
      m14: [0.19940889610560336, 0.20189362627465096]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m14:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m14: 0}
  kettle_distance:
    pre: {mean: 0.015723158023875992, std: 0.000268635227823335}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {bias: -1.071399836725202e-05, std: 0.0001}
    postcondition:
      m14: [0.015143083095519214, 0.016281804955498264]
  kettle_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m14: 1}
  kettle_weight:
    pre: [0.125, 0.125, 0.625, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m14:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.001988071570576541, 0.7972166998011929, 0.1988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m14: 1}
  hand_distance:
    pre: {mean: 0.2208649498123998, std: 0.028570121040750535}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {bias: 0.00029009293535252334, std: 0.0001}
    postcondition:
      m14: [0.16525498750037493, 0.2770550979951297]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
