format: skilligent.affordance/1
name: aff42
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: 0000++000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 8
  primitives: {m24: 7, m25: 1}
  fixed:
    m24: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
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
    pre: {mean: 0.038163603281347956, std: 0.009792824751926785}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m24: {weight: 1.0, bias: 0.00034653544023669234, std: 0.0016902735538046332}
    postcondition:
      m24: [0.007925982585422382, 0.06909429485774693]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.0014008147113587384, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m24: {weight: 1.0, bias: -1.755197050871098e-05, std: 0.001571591942086076}
    postcondition:
      m24: [-0.003443859390378631, 0.006210384872078686]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.12484394506866417, 0.8751560549313359]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m24:
      - [0.12437810945273634, 0.1256218905472637, 0.7475124378109453, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m24: 2}
  kettle_distance:
    pre: {mean: 0.22803909934001956, std: 0.002143318579911002}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m24: {weight: 1.0, bias: 7.241245722358228e-05, std: 0.0006798201127340255}
    postcondition:
      m24: [0.2217322018469643, 0.23449082174752206]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.24564780393827923, std: 0.04097257941841677}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m24: {weight: 0.9968462250714694, bias: 0.0007733397469911196, std: 0.0016327628702873399}
    postcondition:
      m24: [0.12176008989391839, 0.3695327617060041]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_cup_distance:
    pre: {mean: 0.03714816058484988, std: 0.00883874297408864}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.000488815359549993, std: 0.0005099540703715316}
    postcondition:
      m24: [0.01013727314816655, 0.0651366787406332]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.002286125888831505, std: 0.0005657569221982059}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00035090960374001317, std: 0.0003377136629470501}
    postcondition:
      m24: [0.0009948546513783923, 0.004279216333764644]
  teabag_kettle_distance:
    pre: {mean: 0.2401130181600977, std: 0.008580648915220144}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -1.9524860895879315e-05, std: 0.0003131467118552528}
    postcondition:
      m24: [0.21388178543008363, 0.26630520116831996]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.21878089807485837, std: 0.002056362778425758}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.0001872396338760645, std: 0.00040134034430069215}
    postcondition:
      m24: [0.21237144244181544, 0.22481587444014917]
  teabag_hand_distance:
    pre: {mean: 0.2668884740001579, std: 0.0494003044307715}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.0005796065990963027, std: 0.000542866029124644}
    postcondition:
      m24: [0.11744591599419107, 0.41749024520431743]
  cup_kettle_distance:
    pre: {mean: 0.22841653203340148, std: 0.00214665477115626}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.00018309357929201044, std: 0.0004619713274407075}
    postcondition:
      m24: [0.22050493362895554, 0.23596194327926337]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.21897147793043054, std: 0.0022415815349605063}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.0001431435300889453, std: 0.0004886355439077124}
    postcondition:
      m24: [0.21076174955207563, 0.22689491924860758]
  cup_hand_distance:
    pre: {mean: 0.24656969909565785, std: 0.041066990463561236}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -8.065129320216793e-05, std: 0.00016539496585059852}
    postcondition:
      m24: [0.12168302034750741, 0.3712950752574039]
  kettle_hand_distance:
    pre: {mean: 0.2937002633471396, std: 0.06424419198042111}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 3.0925336616923917e-09, std: 0.0001}
    postcondition:
      m24: [0.09899264041043013, 0.48840789246891647]
