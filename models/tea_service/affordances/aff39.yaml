format: skilligent.affordance/1
name: aff39
action: m18
actions: [m18]
action_prior: [1.0]
cluster:
  pattern: -00-00+--000
  bands: [0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5, 0.5, 0.0004242640687119286, 0.5,
    0.5, 0.0004242640687119286, 0.5, 0.5]
  count: 7
  primitives: {m18: 7}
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
    pre: {mean: 0.2397752012428626, std: 0.015032009521654796}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: -0.0013478482850000045, std: 0.0008924348891393983}
    postcondition:
      m18: [0.2089009044789446, 0.26795380143678066]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_distance:
    pre: {mean: 0.23627913612783996, std: 0.0005747555759937228}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: -0.001063411342625684, std: 0.00037368658347750397}
    postcondition:
      m18: [0.23451216613062795, 0.2359192834398006]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m18:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m18: 0}
  kettle_distance:
    pre: {mean: 0.015443252910993632, std: 0.0006556407973767104}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: 0.005081594975794158, std: 0.0008840404565673455}
    postcondition:
      m18: [0.01934393909331119, 0.021705756680264393]
  kettle_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8751560549313359, 0.12484394506866417]
    postcondition: {m18: 0}
  kettle_weight:
    pre: [0.09090909090909091, 0.7272727272727273, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.8729763387297634, 0.12453300124533002, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0}
  hand_distance:
    pre: {mean: 0.2897131576063619, std: 0.043927449378217756}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {bias: 0.00013320156245701296, std: 0.00016806297217554926}
    postcondition:
      m18: [0.20408737349732228, 0.3756053448403154]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0}
