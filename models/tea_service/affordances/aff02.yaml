format: skilligent.affordance/1
name: aff02
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: -+0000000+00
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 7
  primitives: {m02: 7}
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
    pre: {mean: 0.00979576251351376, std: 0.0005429289537788404}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: -0.002081398559002961, std: 0.0003799911987210682}
    postcondition:
      m02: [0.0072951067060024076, 0.008133621203019192]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.12484394506866417, 0.8751560549313359]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.24477921257653137, std: 0.05734264485059097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.00018871511168059137, std: 0.0001}
    postcondition:
      m02: [0.13244003614614996, 0.3574958192302739]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.493135337763613, std: 0.067290522417809}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.000276878836626439, std: 0.0001}
    postcondition:
      m02: [0.3613888894351016, 0.6254355437653772]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 0}
  hand_distance:
    pre: {mean: 0.4311611093618709, std: 0.056250225999119226}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {bias: 0.0008721052537683833, std: 0.00010705194970847666}
    postcondition:
      m02: [0.3217825811655627, 0.5422838480657158]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
