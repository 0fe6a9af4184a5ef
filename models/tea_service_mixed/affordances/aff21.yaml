format: skilligent.affordance/1
name: aff21
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 000+00+00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m26: 27}
  fixed:
    m26: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.03890014237901113, std: 0.008072874615692132}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m26: {weight: 1.0, bias: 0.0017144013418106505, std: 0.0016902735538046332}
    postcondition:
      m26: [0.01485086246122332, 0.06637822498042023]
  teabag_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.0016148069445584626, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m26: {weight: 1.0, bias: 0.00987731116361622, std: 0.001571591942086076}
    postcondition:
      m26: [0.0038862055066156923, 0.019098030709733677]
  cup_contact:
    pre: [0.034482758620689655, 0.9655172413793104]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00035701535166012135, 0.9996429846483398]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.03125, 0.03125, 0.875, 0.03125, 0.03125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.00035663338088445074, 0.00035663338088445074, 0.9985734664764621, 0.00035663338088445074, 0.00035663338088445074]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.22615122785061106, std: 0.0023896824900810974}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m26: {weight: 1.0, bias: 0.11788124110852458, std: 0.04454889014851949}
    postcondition:
      m26: [0.20566318350304108, 0.4824017544152302]
  kettle_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.9032258064516129, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.998929718159115, 0.0003567606136282554, 0.0003567606136282554, 0.0003567606136282554]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.2585434039938104, std: 0.0327996634744506}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m26: {weight: 0.0, bias: 0.1258877599883135, std: 0.0016327628702873399}
    postcondition:
      m26: [0.12038637811558635, 0.13138914186104067]
  hand_contact:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.9655172413793104, 0.034482758620689655]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.037933932897321616, std: 0.00731621366395165}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: -9.837979743192209e-05, std: 0.0012214435881595304}
    postcondition:
      m26: [0.013789065273405086, 0.0618820409263743]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.002888369636381508, std: 0.0013220575371667518}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.00021198586995477156, std: 0.0008208709722173612}
    postcondition:
      m26: [-0.0012496827249419882, 0.007450393737614547]
  teabag_kettle_distance:
    pre: {mean: 0.23736374253604725, std: 0.0069534589914447735}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.20405834122340374, bias: 0.27418001224086447, std: 0.05255177830512468}
    postcondition:
      m26: [0.16328669894910608, 0.48194542866959267]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.21870526512105856, std: 0.002370142368127905}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.2707784842790089, std: 0.05656230368310949}
    postcondition:
      m26: [0.09935234762543027, 0.44220462093258756]
  teabag_hand_distance:
    pre: {mean: 0.2793716072421882, std: 0.0319773806423961}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.09143245181708252, std: 0.018345252675818245}
    postcondition:
      m26: [0.03583112018276561, 0.14703378345139945]
  cup_kettle_distance:
    pre: {mean: 0.22620501870507037, std: 0.003002315098148364}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.11552720478108362, std: 0.048610773901215466}
    postcondition:
      m26: [0.19116282272354723, 0.49230162424876067]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.21889723333969208, std: 0.002332086138609114}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.051651683912844026, std: 0.05669375187215757}
    postcondition:
      m26: [0.09796765584073214, 0.44313017866434007]
  cup_hand_distance:
    pre: {mean: 0.25941596283144996, std: 0.03293027795149133}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.1250799089150141, std: 0.000812349427049938}
    postcondition:
      m26: [0.12258085967226551, 0.1275789581577627]
  kettle_hand_distance:
    pre: {mean: 0.28946003746203075, std: 0.05131137523624787}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 3.4551374105417376e-08, std: 0.0001}
    postcondition:
      m26: [0.13394839104366507, 0.4449717529831446]
