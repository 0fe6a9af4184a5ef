format: skilligent.affordance/1
name: aff58
action: m15
actions: [m15]
action_prior: [1.0]
cluster:
  pattern: '-00000000000000000'
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 22
  primitives: {m15: 20, m28: 1, m05: 1}
  fixed:
    m15: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance]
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
    pre: {mean: 0.02773598332879453, std: 0.0015498882480697656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m15: {weight: 1.0, bias: -0.015041840576684961, std: 0.0031160204798210103}
    postcondition:
      m15: [0.0013504709980379694, 0.02403781450618117]
  teabag_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_distance:
    pre: {mean: 0.30365609741950417, std: 0.034309488701427776}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m15: {weight: 0.9986191247741764, bias: 0.0016480745443138809, std: 0.0017112388178434773}
    postcondition:
      m15: [0.20250766326634487, 0.4072620582970975]
  cup_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_weight:
    pre: [0.875, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m15:
      - [0.998573466476462, 0.00047551117451260095, 0.00047551117451260095, 0.00047551117451260095]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m15: 0}
  kettle_distance:
    pre: {mean: 0.5328867566307768, std: 0.02993394968481475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m15: {weight: 1.0, bias: 0.002520881937606545, std: 0.0011288154745483449}
    postcondition:
      m15: [0.4458958704315597, 0.6249194067052073]
  kettle_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  kettle_weight:
    pre: [0.875, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m15:
      - [0.998573466476462, 0.00047551117451260095, 0.00047551117451260095, 0.00047551117451260095]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m15: 0}
  hand_distance:
    pre: {mean: 0.44201940350663704, std: 0.029582681538173818}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m15: {weight: 1.0, bias: 0.005393320221352952, std: 0.0017263166711147682}
    postcondition:
      m15: [0.35844891071487694, 0.5363765367411032]
  hand_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  hand_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_cup_distance:
    pre: {mean: 0.306361840677709, std: 0.03359072357126667}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 2.045610902889905e-11, std: 0.0001}
    postcondition:
      m15: [0.20612849584676873, 0.4065951855495614]
  teabag_kettle_distance:
    pre: {mean: 0.5373241486483858, std: 0.029284113333277097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -2.765542017613143e-09, std: 0.0001}
    postcondition:
      m15: [0.4499414183957476, 0.6247068733699401]
  teabag_hand_distance:
    pre: {mean: 0.45264526017139495, std: 0.02833740912414099}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 5.560409077620676e-11, std: 0.0001}
    postcondition:
      m15: [0.36808743902581, 0.5372030814281883]
  cup_kettle_distance:
    pre: {mean: 0.24814529519982265, std: 0.03671695536068381}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -3.468797069028362e-10, std: 0.0001}
    postcondition:
      m15: [0.13858347526708228, 0.35770711443880365]
  cup_hand_distance:
    pre: {mean: 0.24516023806315462, std: 0.033407095018861487}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.1454748284447301, 0.34484564768157916]
  kettle_hand_distance:
    pre: {mean: 0.32982602703634223, std: 0.04221784441184616}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 4.691686122937355e-09, std: 0.0001}
    postcondition:
      m15: [0.203849910703832, 0.4558021527522247]
