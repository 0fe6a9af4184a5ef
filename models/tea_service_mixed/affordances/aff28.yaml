format: skilligent.affordance/1
name: aff28
action: m00
actions: [m00]
action_prior: [1.0]
cluster:
  pattern: +00-00-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m00: 7, m18: 2}
  fixed:
    m00: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.47202109455940533, std: 0.012804844894924875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m00: {weight: 1.0, bias: 0.07025360297553764, std: 0.039011450242025646}
    postcondition:
      m00: [0.4083473995042558, 0.6762019955656301]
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
    pre: {mean: 0.345549629846746, std: 0.005038045056349823}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m00: {weight: 1.0, bias: -0.050863743429715357, std: 0.040107132752344656}
    postcondition:
      m00: [0.17398829597400767, 0.4153834768600535]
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
    pre: {mean: 0.36681195699258007, std: 0.0068164428168736215}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m00: {weight: 0.0, bias: 0.1516035520322081, std: 0.01681253964001811}
    postcondition:
      m00: [0.10056588299165403, 0.20264122107276217]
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
    pre: {mean: 0.3266446598020649, std: 0.005218144817075281}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m00: {weight: 1.0, bias: -0.03359991081950774, std: 0.025917697779531387}
    postcondition:
      m00: [0.21104513460926283, 0.3750443633558516]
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
    pre: {mean: 0.2854393567119254, std: 0.048804965777414826}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1815445728127364e-05, std: 0.0001}
    postcondition:
      m00: [0.13751307357227177, 0.4333420089601226]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.28159365236246064, std: 0.04957082572373554}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2065186126762408e-05, std: 0.0001}
    postcondition:
      m00: [0.13134576172661402, 0.43181741262605366]
  teabag_kettle_distance:
    pre: {mean: 0.5218091073183951, std: 0.028706220234532676}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2195932431830719e-05, std: 0.0001}
    postcondition:
      m00: [0.43479548288454173, 0.6087983398873849]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5098326691045703, std: 0.029396721705567}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2651312376163063e-05, std: 0.0001}
    postcondition:
      m00: [0.4207257451456924, 0.5989142904386958]
  teabag_hand_distance:
    pre: {mean: 0.45433481312366825, std: 0.024336490444459576}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.450691972377339e-06, std: 0.0001}
    postcondition:
      m00: [0.3805683885607385, 0.5280843363026532]
  cup_kettle_distance:
    pre: {mean: 0.24734958488940548, std: 0.02584200085007155}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 8.38984614559557e-08, std: 0.0001}
    postcondition:
      m00: [0.16902872562198068, 0.3256706119537533]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23856554107620281, std: 0.02680344430156157}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 6.022491953551677e-09, std: 0.0001}
    postcondition:
      m00: [0.15733071541418614, 0.3198003787832034]
  cup_hand_distance:
    pre: {mean: 0.2681865857864902, std: 0.03868323384424809}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.877607276014524e-06, std: 0.0001}
    postcondition:
      m00: [0.15094530427119174, 0.38542411208723665]
  kettle_hand_distance:
    pre: {mean: 0.32062604340893763, std: 0.02460733221676471}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -9.033727619448381e-07, std: 0.0001}
    postcondition:
      m00: [0.24604593469501682, 0.3952043453773346]
