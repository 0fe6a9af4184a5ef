format: skilligent.affordance/1
name: aff46
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+0000-+00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 21
  primitives: {m13: 20, m14: 1}
  fixed:
    m13: [cup_distance, kettle_distance, teabag_cup_distance, cup_kettle_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
    pre: {mean: 0.17833015803536872, std: 0.028171770702925116}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m13: {weight: 1.0, bias: 0.032840724822745956, std: 0.008380281615820419}
    postcondition:
      m13: [0.10316909152220825, 0.3191726741940211]
  teabag_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16791640187631968, std: 0.0028056862290865773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m13: {weight: 1.0, bias: 0.03170155381265601, std: 0.0023736878915370393}
    postcondition:
      m13: [0.19363288558809943, 0.20560302578985196]
  cup_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.9130434782608695, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m13:
      - [0.9990485252140817, 0.0004757373929590865, 0.0004757373929590865]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.013690350733395584, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m13: {weight: 1.0, bias: 0.001823465342147526, std: 0.001689712434363246}
    postcondition:
      m13: [0.010369103764591645, 0.020658528386494575]
  kettle_contact:
    pre: [0.045454545454545456, 0.9545454545454546]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00047596382674916705, 0.9995240361732508]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.041666666666666664, 0.041666666666666664, 0.041666666666666664, 0.875]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0004755111745126011, 0.0004755111745126011, 0.9514978601997147, 0.04755111745126011]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.189319229022074, std: 0.0322836827817671}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m13: {weight: 1.0, bias: 0.03609034202555627, std: 0.01452724616577442}
    postcondition:
      m13: [0.10817066298681334, 0.3426484791084471]
  hand_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_cup_distance:
    pre: {mean: 0.03706414112820669, std: 0.004492826719683506}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 1.4836405122171068e-05, std: 0.0001}
    postcondition:
      m13: [0.023670901772256385, 0.050487053294401334]
  teabag_kettle_distance:
    pre: {mean: 0.16529247345427683, std: 0.027598772485014064}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.03266551123258492, std: 0.009443025018080854}
    postcondition:
      m13: [0.0898678254037608, 0.3060481439699627]
  teabag_hand_distance:
    pre: {mean: 0.2572643560955009, std: 0.05191341330813768}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 2.5664748412729255e-06, std: 0.0001}
    postcondition:
      m13: [0.10234347492673296, 0.4121903702139515]
  cup_kettle_distance:
    pre: {mean: 0.15478568351729263, std: 0.003387564343502602}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.0, bias: 0.1863973062162499, std: 0.0004536732934493837}
    postcondition:
      m13: [0.1849793212731265, 0.1878152911593733]
  cup_hand_distance:
    pre: {mean: 0.24935716937428282, std: 0.04242678980067622}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -5.384685165339686e-06, std: 0.0001}
    postcondition:
      m13: [0.12277007953781491, 0.3759334898404201]
  kettle_hand_distance:
    pre: {mean: 0.18914675500202377, std: 0.033695836697626026}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.028553639962379907, std: 0.013403796399761579}
    postcondition:
      m13: [0.09829127709728527, 0.33710951283152213]
