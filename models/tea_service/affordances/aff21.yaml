format: skilligent.affordance/1
name: aff21
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 000+0++00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m25: 7}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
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
    pre: {mean: 0.03775108830894319, std: 0.010113340955690888}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m25: {weight: 1.0, bias: 0.003390160837943335, std: 0.002472717351181521}
    postcondition:
      m25: [0.008454982874923335, 0.07382751541884972]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.0014343109473923374, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m25: {weight: 1.0, bias: 0.010992045465229274, std: 0.0015947032180664686}
    postcondition:
      m25: [0.005719783028561081, 0.019132929796682144]
  cup_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0012484394506866417, 0.9987515605493134]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m25:
      - [0.12437810945273634, 0.0012437810945273634, 0.8718905472636816, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m25: 2}
  kettle_distance:
    pre: {mean: 0.22207950431965603, std: 0.013666896114547224}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m25: {weight: 0.0, bias: 0.2967162230941978, std: 0.03019889788646539}
    postcondition:
      m25: [0.20658866299113063, 0.386843783197265]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.2505473456371091, std: 0.022434216817135616}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m25: {weight: 0.0, bias: 0.12625157741803097, std: 0.0018375466267085713}
    postcondition:
      m25: [0.12048509029913043, 0.13201806453693152]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03684320930182763, std: 0.009065699998981063}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: 0.00017549461320465025, std: 0.002737820723548895}
    postcondition:
      m25: [0.003463633457012394, 0.07057377437305216]
  teabag_kettle_distance:
    pre: {mean: 0.23441032014953714, std: 0.01252071897945787}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.2711423038547799, std: 0.03802350158028214}
    postcondition:
      m25: [0.15768144881179053, 0.38460315889776925]
  teabag_hand_distance:
    pre: {mean: 0.26984869654347965, std: 0.021988234657997426}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.09253559501377895, std: 0.01986167461666434}
    postcondition:
      m25: [0.03326793084104499, 0.1518032591865129]
  cup_kettle_distance:
    pre: {mean: 0.2225143853427265, std: 0.013694481921990194}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.29188975006231577, std: 0.033375040925039644}
    postcondition:
      m25: [0.19229954066612615, 0.3914799594585054]
  cup_hand_distance:
    pre: {mean: 0.2514982130125962, std: 0.02271398854370178}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.12538850074909505, std: 0.0006436724494504015}
    postcondition:
      m25: [0.1234220052111744, 0.12735499628701571]
  kettle_hand_distance:
    pre: {mean: 0.23924640857054874, std: 0.03326937278944315}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.999999001983617, bias: 2.9725946339352406e-07, std: 0.0001}
    postcondition:
      m25: [0.13997211034448442, 0.33852082377186926]
