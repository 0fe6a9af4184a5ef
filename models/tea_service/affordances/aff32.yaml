format: skilligent.affordance/1
name: aff32
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 000000+00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 17
  primitives: {m25: 17}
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
    pre: {mean: 0.03740537425542684, std: 0.01035776660353366}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m25: {weight: 1.0, bias: 0.0006258622076071173, std: 0.002472717351181521}
    postcondition:
      m25: [0.005692318603353563, 0.07037015432271436]
  teabag_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.0033044398922196894, std: 0.006839423416403218}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m25: {weight: 1.0, bias: 0.0024023774334112195, std: 0.0015947032180664686}
    postcondition:
      m25: [-0.017372521256035355, 0.02878615590729717]
  cup_contact:
    pre: [0.05263157894736842, 0.9473684210526315]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0005552470849528039, 0.9994447529150471]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.045454545454545456, 0.045454545454545456, 0.7272727272727273, 0.13636363636363635, 0.045454545454545456]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m25:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0006234413965087281, 0.0006234413965087281, 0.9975062344139649, 0.0006234413965087281, 0.0006234413965087281]
      - [0.003289473684210527, 0.003289473684210527, 0.003289473684210527, 0.9868421052631581, 0.003289473684210527]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m25: 2}
  kettle_distance:
    pre: {mean: 0.21311213749403388, std: 0.02502641385242496}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m25: {weight: 0.39364860266066093, bias: 0.25328052616800756, std: 0.03264457135996255}
    postcondition:
      m25: [0.23540921368436896, 0.4389344289207523]
  kettle_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.8571428571428571, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9983361064891845, 0.0005546311702717691, 0.0005546311702717691, 0.0005546311702717691]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.25296881709418284, std: 0.0377625215153943}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m25: {weight: 0.0, bias: 0.1253587526842754, std: 0.0018375466267085713}
    postcondition:
      m25: [0.11733562996162028, 0.13338187540693053]
  hand_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03575500871459875, std: 0.00917338400763317}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.9912305178028368, bias: 0.0005484735668690411, std: 0.0006654720796971334}
    postcondition:
      m25: [0.008781254963253174, 0.06319860377491823]
  teabag_kettle_distance:
    pre: {mean: 0.22514150721395643, std: 0.02741994629292932}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.006628393590454358, bias: 0.32102421887545235, std: 0.03442481763389262}
    postcondition:
      m25: [0.21979245476263276, 0.4252406360349964]
  teabag_hand_distance:
    pre: {mean: 0.2700272257946153, std: 0.04010109251302068}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.09699090714287927, std: 0.024018005489991577}
    postcondition:
      m25: [0.02532123662721715, 0.16866057765854137]
  cup_kettle_distance:
    pre: {mean: 0.21391540070040896, std: 0.024296608794413407}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.3390260362642551, bias: 0.2632892987162576, std: 0.03351610820908904}
    postcondition:
      m25: [0.23282495172908205, 0.4387994264941121]
  cup_hand_distance:
    pre: {mean: 0.2538353547264027, std: 0.03789115832186392}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.12309242312016057, std: 0.00455530668824696}
    postcondition:
      m25: [0.10949308566238329, 0.13669176057793783]
  kettle_hand_distance:
    pre: {mean: 0.27898439145179404, std: 0.03946775192941121}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.9999625557368232, bias: 1.1784080914167501e-05, std: 0.0001}
    postcondition:
      m25: [0.16122012477499473, 0.3967513335604702]
