format: skilligent.affordance/1
name: aff39
action: m00
actions: [m00]
action_prior: [1.0]
cluster:
  pattern: +00-00-00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 8
  primitives: {m00: 7, m01: 1}
  fixed:
    m00: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_kettle_distance, teabag_kettle_horizontal_distance,
      teabag_hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance, cup_hand_distance]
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
    pre: {mean: 0.464590597096521, std: 0.02069348235432478}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m00: {weight: 1.0, bias: 0.08009754820894514, std: 0.046439003203032424}
    postcondition:
      m00: [0.34889067230412496, 0.7404856183068074]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  cup_distance:
    pre: {mean: 0.34494455507322946, std: 0.0041865607619037005}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m00: {weight: 1.0, bias: -0.03775788297461038, std: 0.025215746122777515}
    postcondition:
      m00: [0.23071479584448173, 0.3836585483527565]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m00:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m00: 0}
  kettle_distance:
    pre: {mean: 0.355806311706861, std: 0.010086093447484394}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m00: {weight: 0.7086683381334953, bias: -0.11039519969858448, std: 0.03314011403831005}
    postcondition:
      m00: [0.03896353871233364, 0.24454339711991657]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0}
  hand_distance:
    pre: {mean: 0.31456827056384246, std: 0.016244870445525927}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m00: {weight: 1.0, bias: 0.04341512060641025, std: 0.02854536215103026}
    postcondition:
      m00: [0.2552623097753658, 0.4607044725651396]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0}
  teabag_cup_distance:
    pre: {mean: 0.271019304852682, std: 0.06889806085076991}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2703648222736222e-05, std: 0.0001}
    postcondition:
      m00: [0.06219107186200201, 0.4798221305469166]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.266842736192405, std: 0.06999302852025929}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.3021633152052578e-05, std: 0.0001}
    postcondition:
      m00: [0.054695169096172835, 0.478964260022333]
  teabag_kettle_distance:
    pre: {mean: 0.4906718149668031, std: 0.04857321516515909}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2962143665465728e-05, std: 0.0001}
    postcondition:
      m00: [0.3434437754542292, 0.6378739301920462]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.47783260137555406, std: 0.0499215248993732}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.3500058441251461e-05, std: 0.0001}
    postcondition:
      m00: [0.3265173200778705, 0.629120882556355]
  teabag_hand_distance:
    pre: {mean: 0.4134378137163499, std: 0.031231798655316126}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.13045370907333e-06, std: 0.0001}
    postcondition:
      m00: [0.3187736575591179, 0.5080857089661639]
  cup_kettle_distance:
    pre: {mean: 0.23172127193972494, std: 0.018300095132580265}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 9.761844887196907e-08, std: 0.0001}
    postcondition:
      m00: [0.1762577488337554, 0.28718499028259226]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.22236119784517422, std: 0.01909046553397796}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 1.525428537057267e-08, std: 0.0001}
    postcondition:
      m00: [0.1645022005233672, 0.280220225675552]
  cup_hand_distance:
    pre: {mean: 0.2659363106912811, std: 0.01574757343358978}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.9650647701541235e-06, std: 0.0001}
    postcondition:
      m00: [0.21820668034651508, 0.31366201090650686]
  kettle_hand_distance:
    pre: {mean: 0.350240147440105, std: 0.03230224186813764}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.821855425214917e-07, std: 0.0001}
    postcondition:
      m00: [0.25233916236335235, 0.44813936814577265]
