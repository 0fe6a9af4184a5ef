format: skilligent.affordance/1
name: aff70
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: 000000-++000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 7
  primitives: {m10: 7}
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
    pre: {mean: 0.29304933584192855, std: 0.05147427401135206}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.00012161173928806493, std: 0.00020800651814652043}
    postcondition:
      m10: [0.19213210539166978, 0.3937233428136113]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.2831364434314949, std: 0.05596108829451504}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -9.739655300967733e-05, std: 0.00011907873320423465}
    postcondition:
      m10: [0.17337545227107587, 0.3927026414858945]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m10:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.013406500214270556, std: 0.0007281383388203104}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: -0.0017537312599148042, std: 0.0012101275291662252}
    postcondition:
      m10: [0.010203947041036386, 0.01310159086767512]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.12484394506866417, 0.8751560549313359]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.12453300124533002, 0.12577833125778332, 0.12577833125778332, 0.6239103362391034]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.3790104523511428, std: 0.04622708460064405}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {bias: 0.0001443240102396873, std: 0.00015492081972151578}
    postcondition:
      m10: [0.28855568887861205, 0.46975386384415285]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
