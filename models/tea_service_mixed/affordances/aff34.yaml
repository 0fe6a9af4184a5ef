format: skilligent.affordance/1
name: aff34
action: m15
actions: [m15]
action_prior: [1.0]
cluster:
  pattern: -00000+00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 17
  primitives: {m15: 13, m14: 2, m30: 1, m13: 1}
  fixed:
    m15: [teabag_distance, kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, cup_hand_distance]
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
    pre: {mean: 0.027904395221710985, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m15: {weight: 1.0, bias: -0.01808757114526622, std: 0.0016902735538046332}
    postcondition:
      m15: [0.0031559888031434374, 0.016477659349746085]
  teabag_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_distance:
    pre: {mean: 0.25192024633148613, std: 0.06923751580391499}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m15: {weight: 0.9960405505196392, bias: 0.0034079683893436154, std: 0.001571591942086076}
    postcondition:
      m15: [0.045264619168073505, 0.46339687929672674]
  cup_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  cup_weight:
    pre: [0.7777777777777778, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m15:
      - [0.9971509971509972, 0.0007122507122507123, 0.0007122507122507123, 0.0007122507122507123, 0.0007122507122507123]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m15: 0}
  kettle_distance:
    pre: {mean: 0.4709120549559017, std: 0.05530189382444596}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m15: {weight: 0.9967686066553473, bias: 0.005442043455675911, std: 0.0006798201127340255}
    postcondition:
      m15: [0.3077523689423919, 0.641912423720161]
  kettle_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  kettle_weight:
    pre: [0.8235294117647058, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m15:
      - [0.9978617248752674, 0.0007127583749109052, 0.0007127583749109052, 0.0007127583749109052]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m15: 0}
  hand_distance:
    pre: {mean: 0.4196874048705078, std: 0.046621558722584854}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m15: {weight: 0.9781700956075897, bias: 0.017679693002168425, std: 0.0016327628702873399}
    postcondition:
      m15: [0.28987905949316556, 0.5665316644061429]
  hand_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  hand_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m15:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m15: 0}
  teabag_cup_distance:
    pre: {mean: 0.25602845026520077, std: 0.06768030209958543}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -6.684842636704393e-11, std: 0.0001}
    postcondition:
      m15: [0.05090686971938557, 0.46115003067731924]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.2516031759930742, std: 0.06871598354952083}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.043342718530753666, 0.4598636334553947]
  teabag_kettle_distance:
    pre: {mean: 0.47695805230213384, std: 0.05405728954747274}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.4905473522119905e-08, std: 0.0001}
    postcondition:
      m15: [0.31312419186731, 0.6407918829260106]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.4637038370488344, std: 0.05550846906499975}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.4687278893088518e-08, std: 0.0001}
    postcondition:
      m15: [0.29547183824050555, 0.6319358064826055]
  teabag_hand_distance:
    pre: {mean: 0.4330419335708886, std: 0.04507518333279838}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.395766493836539e-10, std: 0.0001}
    postcondition:
      m15: [0.2964304646329819, 0.569653402229642]
  cup_kettle_distance:
    pre: {mean: 0.2295946724648011, std: 0.018322053994776412}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.1398912136844759e-08, std: 0.0001}
    postcondition:
      m15: [0.17406446334525755, 0.28512485878652033]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2201445533248698, std: 0.019050410787315498}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: -1.1207327258541037e-08, std: 0.0001}
    postcondition:
      m15: [0.16240691656928774, 0.27788216766579726]
  cup_hand_distance:
    pre: {mean: 0.2822070465393407, std: 0.023849509578890284}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m15: [0.20992476343327823, 0.35448932964540314]
  kettle_hand_distance:
    pre: {mean: 0.3303224801390333, std: 0.04506468549041409}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m15: {weight: 1.0, bias: 7.600383651500227e-09, std: 0.0001}
    postcondition:
      m15: [0.1937428138843834, 0.4669021615944505]
