format: skilligent.affordance/1
name: aff07
action: m07
actions: [m07]
action_prior: [1.0]
cluster:
  pattern: 00000000-000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 43
  primitives: {m07: 43}
  fixed:
    m07: [teabag_distance, cup_distance, kettle_distance, hand_distance, cup_kettle_distance]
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
    pre: {mean: 0.283667519025231, std: 0.07975274061264309}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m07: {weight: 0.995325475153323, bias: 0.003141907258243672, std: 0.0015498882480697656}
    postcondition:
      m07: [0.04854404620906405, 0.5224227846261279]
  teabag_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_weight:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_distance:
    pre: {mean: 0.1994524260835946, std: 0.0017112388178434773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m07: {weight: 1.0, bias: 0.002248776205357321, std: 0.0017112388178434773}
    postcondition:
      m07: [0.19541319726804782, 0.207989207309856]
  cup_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  cup_weight:
    pre: [0.9361702127659575, 0.02127659574468085, 0.02127659574468085, 0.02127659574468085]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m07:
      - [0.99931864637747, 0.00022711787417669773, 0.00022711787417669773, 0.00022711787417669773]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m07: 0}
  kettle_distance:
    pre: {mean: 0.015488761441290829, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m07: {weight: 1.0, bias: -1.633794879701466e-05, std: 0.0011288154745483449}
    postcondition:
      m07: [0.011910684373018282, 0.01903416261196935]
  kettle_contact:
    pre: [0.022222222222222223, 0.9777777777777777]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00022722108611679165, 0.9997727789138833]
    postcondition: {m07: 1}
  kettle_weight:
    pre: [0.02127659574468085, 0.02127659574468085, 0.9361702127659575, 0.02127659574468085]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m07:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00022711787417669773, 0.9768339768339769, 0.022711787417669774, 0.00022711787417669773]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m07: 1}
  hand_distance:
    pre: {mean: 0.22148298949157458, std: 0.02813955004621373}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m07: {weight: 0.9827542415093496, bias: 0.005084746973994162, std: 0.0017263166711147682}
    postcondition:
      m07: [0.1400427569588813, 0.3054534316791384]
  hand_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  hand_weight:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m07:
      - [0.9997727789138833, 0.00022722108611679165]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.15537883419402418, std: 0.1238172983770949}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -6.980404429493951e-06, std: 0.0001}
    postcondition:
      m07: [-0.2140868657747513, 0.5248305733539407]
  teabag_kettle_distance:
    pre: {mean: 0.27564377656542494, std: 0.08474363061043202}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 0.0018249200359726008, std: 0.0012522273602166485}
    postcondition:
      m07: [0.02575019008279228, 0.5291872031200027]
  teabag_hand_distance:
    pre: {mean: 0.3468294406114174, std: 0.09521838824463359}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -1.0746584527852585e-05, std: 0.0001}
    postcondition:
      m07: [0.06268265151357888, 0.6309547365402003]
  cup_kettle_distance:
    pre: {mean: 0.1861984909300317, std: 0.00031179541614764056}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 0.00228716717703487, std: 0.0012478437511886876}
    postcondition:
      m07: [0.18470020530559694, 0.1922711109085362]
  cup_hand_distance:
    pre: {mean: 0.2571944171338623, std: 0.031267136499786394}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: -8.679217530856187e-06, std: 0.0001}
    postcondition:
      m07: [0.16389071569421926, 0.3504807601384436]
  kettle_hand_distance:
    pre: {mean: 0.217356156368356, std: 0.028370942783635767}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m07: {weight: 1.0, bias: 0.0011599304527872693, std: 0.0007802896053826714}
    postcondition:
      m07: [0.1352590173886699, 0.30177315625361667]
