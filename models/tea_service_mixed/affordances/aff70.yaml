format: skilligent.affordance/1
name: aff70
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: 000-00000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 10
  primitives: {m19: 7, m05: 2, m23: 1}
  fixed:
    m19: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0016902735538046332}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001571591942086076}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0006798201127340255}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0016327628702873399}
- name: hand_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: hand_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: teabag_cup_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_cup_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: teabag_hand_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_distance, kind: continuous, noise: 0.0001, effect: false}
- {name: cup_kettle_horizontal_distance, kind: continuous, noise: 0.0001, effect: false}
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
- [a, Y_teabag_cup_horizontal_distance]
- [a, Y_teabag_kettle_distance]
- [a, Y_teabag_kettle_horizontal_distance]
- [a, Y_teabag_hand_distance]
- [a, Y_cup_kettle_distance]
- [a, Y_cup_kettle_horizontal_distance]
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
- [Z_teabag_cup_horizontal_distance, S_teabag_cup_horizontal_distance]
- [S_teabag_cup_horizontal_distance, Y_teabag_cup_horizontal_distance]
- [Z_teabag_kettle_distance, S_teabag_kettle_distance]
- [S_teabag_kettle_distance, Y_teabag_kettle_distance]
- [Z_teabag_kettle_horizontal_distance, S_teabag_kettle_horizontal_distance]
- [S_teabag_kettle_horizontal_distance, Y_teabag_kettle_horizontal_distance]
- [Z_teabag_hand_distance, S_teabag_hand_distance]
- [S_teabag_hand_distance, Y_teabag_hand_distance]
- [Z_cup_kettle_distance, S_cup_kettle_distance]
- [S_cup_kettle_distance, Y_cup_kettle_distance]
- [Z_cup_kettle_horizontal_distance, S_cup_kettle_horizontal_distance]
- [S_cup_kettle_horizontal_distance, Y_cup_kettle_horizontal_distance]
- [Z_cup_hand_distance, S_cup_hand_distance]
- [S_cup_hand_distance, Y_cup_hand_distance]
- [Z_kettle_hand_distance, S_kettle_hand_distance]
- [S_kettle_hand_distance, Y_kettle_hand_distance]
cpds:
  teabag_distance:
    pre: {mean: 0.014829102551825167, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m19: {weight: 1.0, bias: -0.002296644936565865, std: 0.0016902735538046332}
    postcondition:
      m19: [0.004339071968553777, 0.020725843261964826]
  teabag_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0012484394506866417, 0.9987515605493134]
    postcondition: {m19: 1}
  teabag_weight:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0012484394506866417, 0.9987515605493134]
    postcondition: {m19: 1}
  cup_distance:
    pre: {mean: 0.09985092067073952, std: 0.00860519824490614}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m19: {weight: 0.4526976396250885, bias: 0.037306851169457866, std: 0.003747098178414329}
    postcondition:
      m19: [0.06479656745450325, 0.10022168708848396]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m19:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.2742588376108301, std: 0.05235449153934864}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m19: {weight: 0.9902111788860021, bias: 0.0009664524795515875, std: 0.0006798201127340255}
    postcondition:
      m19: [0.11540350472569208, 0.4296777340544604]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  hand_distance:
    pre: {mean: 0.21136981297790117, std: 0.025277370020635757}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m19: {weight: 0.9424258957402255, bias: 0.015484530504883678, std: 0.0016327628702873399}
    postcondition:
      m19: [0.14219957557634702, 0.28717025608970526]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.09326216772277787, std: 0.008481076543407278}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.017548068827412142, std: 0.006367248903610259}
    postcondition:
      m19: [0.05924565624048427, 0.09218254155024719]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.012622979037099746, std: 0.0024102944041660772}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.002627663455502953, std: 0.0025859113180292897}
    postcondition:
      m19: [0.0038708480466273414, 0.01611978311656625]
  teabag_kettle_distance:
    pre: {mean: 0.26151529987131994, std: 0.053002012668248964}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.0014226317117797499, std: 0.0023678075717884065}
    postcondition:
      m19: [0.09976246640727454, 0.42611339675892485]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2600139940163791, std: 0.05268244376030391}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.002667188485543977, std: 0.002699046709761175}
    postcondition:
      m19: [0.09925458949639548, 0.42610777550745066]
  teabag_hand_distance:
    pre: {mean: 0.20850202500546278, std: 0.025748632650228274}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.004982907582743707, std: 0.0030664265049299105}
    postcondition:
      m19: [0.14228526389606527, 0.28468460128034767]
  cup_kettle_distance:
    pre: {mean: 0.2800633390276093, std: 0.05122947179450278}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 2.9505772599001745e-08, std: 0.0001}
    postcondition:
      m19: [0.12479990209875769, 0.43532683496800617]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.27217289692242863, std: 0.05271582796191216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 1.1185691797413862e-08, std: 0.0001}
    postcondition:
      m19: [0.1124046571544784, 0.4319411590617625]
  cup_hand_distance:
    pre: {mean: 0.2460766889795758, std: 0.021407382861855655}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 8.20047405774333e-09, std: 0.0001}
    postcondition:
      m19: [0.18119581101601268, 0.3109575833440871]
  kettle_hand_distance:
    pre: {mean: 0.33681626152241, std: 0.05722760301180939}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -4.202099819692963e-08, std: 0.0001}
    postcondition:
      m19: [0.1633738587196685, 0.5102585802831552]
