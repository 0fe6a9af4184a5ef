format: skilligent.affordance/1
name: aff23
action: m28
actions: [m28]
action_prior: [1.0]
cluster:
  pattern: 0000--000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 34
  primitives: {m28: 34}
  fixed:
    m28: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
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
    pre: {mean: 0.04213016092330338, std: 0.003148032612828139}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m28: {weight: 1.0, bias: 0.005254035741436743, std: 0.0015498882480697656}
    postcondition:
      m28: [0.03715917460781859, 0.05760921872166165]
  teabag_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_weight:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_distance:
    pre: {mean: 0.00794526304309121, std: 0.003634699671556137}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m28: {weight: 1.0, bias: -0.00038063154048954926, std: 0.0032893861118950493}
    postcondition:
      m28: [0.002136035748002337, 0.01299322725720099]
  cup_contact:
    pre: [0.027777777777777776, 0.9722222222222222]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9714367323621822, 0.028563267637817767]
    postcondition: {m28: 0}
  cup_weight:
    pre: [0.02631578947368421, 0.02631578947368421, 0.9210526315789473, 0.02631578947368421]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.9708821010562376, 0.0002854695974878676, 0.02854695974878676, 0.0002854695974878676]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  kettle_distance:
    pre: {mean: 0.31257160080367646, std: 0.04299896353542699}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m28: {weight: 0.9974729197066833, bias: -0.001056290324396764, std: 0.0011288154745483449}
    postcondition:
      m28: [0.18268994532338803, 0.4387608885698885]
  kettle_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  kettle_weight:
    pre: [0.9210526315789473, 0.02631578947368421, 0.02631578947368421, 0.02631578947368421]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.9991435912075366, 0.0002854695974878676, 0.0002854695974878676, 0.0002854695974878676]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  hand_distance:
    pre: {mean: 0.06776348620416432, std: 0.0017263166711147682}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m28: {weight: 1.0, bias: -4.537356541857563e-05, std: 0.0017263166711147682}
    postcondition:
      m28: [0.06243286769509222, 0.0730033575823993]
  hand_contact:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  hand_weight:
    pre: [0.9722222222222222, 0.027777777777777776]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_cup_distance:
    pre: {mean: 0.03992881885107906, std: 0.0030893937759889373}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -1.0596967849187203e-06, std: 0.0001}
    postcondition:
      m28: [0.030726478882800334, 0.049129039425787946]
  teabag_kettle_distance:
    pre: {mean: 0.2927124489232773, std: 0.04625581533512145}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0018277593567353038, std: 0.004848187308219489}
    postcondition:
      m28: [0.15919951012736497, 0.422569869005719]
  teabag_hand_distance:
    pre: {mean: 0.028413874082846725, std: 0.003060557620057865}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0070164468655275316, std: 0.0014438783115571557}
    postcondition:
      m28: [0.012889156169283678, 0.02990569826535472]
  cup_kettle_distance:
    pre: {mean: 0.3096522062290675, std: 0.04489741391370787}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0025922854247719014, std: 0.004503725641453221}
    postcondition:
      m28: [0.17850522733209767, 0.43561461427649356]
  cup_hand_distance:
    pre: {mean: 0.06705767047325727, std: 0.0005240072869216792}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.00673753503181309, std: 0.0004994603563580167}
    postcondition:
      m28: [0.0597290045024295, 0.060911266380458864]
  kettle_hand_distance:
    pre: {mean: 0.28819571736310096, std: 0.044943419640557286}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -2.9512541862955977e-09, std: 0.0001}
    postcondition:
      m28: [0.15408665693619727, 0.42230477188749616]
