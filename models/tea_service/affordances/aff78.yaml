format: skilligent.affordance/1
name: aff78
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: -00+---00000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 4
  primitives: {m27: 4}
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
    pre: {mean: 0.014710213669645882, std: 0.002360865627561024}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -0.007200395679161573, std: 0.0004957891143015511}
    postcondition:
      m27: [0.002213669861599674, 0.012805966119368944]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.003987087998197178, std: 0.0019578031914222705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: 0.003817526007801215, std: 0.0021164583263602816}
    postcondition:
      m27: [0.007034627437977439, 0.008574600574019344]
  cup_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8003992015968063, 0.1996007984031936]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.1111111111111111, 0.1111111111111111, 0.4444444444444444, 0.2222222222222222, 0.1111111111111111]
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
      - [0.7450495049504952, 0.0024752475247524757, 0.24752475247524758, 0.0024752475247524757, 0.0024752475247524757]
      - [0.4950980392156863, 0.004901960784313725, 0.004901960784313725, 0.49019607843137253, 0.004901960784313725]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.270995174126874, std: 0.06113181276433887}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -0.0013784842730391947, std: 0.0008161185287593612}
    postcondition:
      m27: [0.15125041399779268, 0.3879829657098769]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.06804373664706403, std: 0.00033751686630429815}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {bias: -1.5318479682328856e-05, std: 0.00012276612017770986}
    postcondition:
      m27: [0.06746905586196557, 0.06858778047279783]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
