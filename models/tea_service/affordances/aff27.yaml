format: skilligent.affordance/1
name: aff27
action: m09
actions: [m09]
action_prior: [1.0]
cluster:
  pattern: 0000000+0000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 13
  primitives: {m09: 13}
  fixed:
    m09: [kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.26778451596533925, std: 0.03228576928049267}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m09: {weight: 1.0, bias: -0.0007047291060168962, std: 0.002241168301703248}
    postcondition:
      m09: [0.17029836911145352, 0.3638612046071911]
  teabag_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_distance:
    pre: {mean: 0.2574824096629572, std: 0.036747336209209544}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m09: {weight: 1.0, bias: -0.0005626466689181089, std: 0.001936690208596171}
    postcondition:
      m09: [0.1469153922936893, 0.3669241336943888]
  cup_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_weight:
    pre: [0.875, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m09:
      - [0.9985734664764623, 0.0007132667617689016, 0.0007132667617689016]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m09: 0}
  kettle_distance:
    pre: {mean: 0.014149472220715794, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m09: {weight: 1.0, bias: -0.0020105695464619953, std: 0.001689712434363246}
    postcondition:
      m09: [0.0070759083399471664, 0.01720189700856043]
  kettle_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.07137758743754462, 0.9286224125624554]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 1}
  kettle_weight:
    pre: [0.8235294117647058, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.9978617248752674, 0.0007127583749109052, 0.0007127583749109052, 0.0007127583749109052]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 0}
  hand_distance:
    pre: {mean: 0.3455075756195438, std: 0.03061232913856055}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m09: {weight: 1.0, bias: 0.00034314851188801314, std: 0.002157632376174572}
    postcondition:
      m09: [0.2542054948244655, 0.437495953438398]
  hand_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  hand_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.03847431710684919, std: 0.00407291424416355}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 8.985658775808827e-07, std: 0.0001}
    postcondition:
      m09: [0.02631789561028801, 0.05063253573516552]
  teabag_kettle_distance:
    pre: {mean: 0.2628934500116825, std: 0.03240888537747462}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 1.841722788294676e-05, std: 0.0004574599102487394}
    postcondition:
      m09: [0.16562574780752892, 0.36019798667160197]
  teabag_hand_distance:
    pre: {mean: 0.272734769548314, std: 0.049854136672998324}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 1.6276887640242188e-06, std: 0.0001}
    postcondition:
      m09: [0.1239703492753701, 0.421502445198786]
  cup_kettle_distance:
    pre: {mean: 0.253713756420454, std: 0.036775288423455677}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 4.9848471619202865e-06, std: 0.0004420070717123633}
    postcondition:
      m09: [0.14358683430205332, 0.36385064823317836]
  cup_hand_distance:
    pre: {mean: 0.2588512835133065, std: 0.036633874035884376}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -2.9913043690547976e-07, std: 0.0001}
    postcondition:
      m09: [0.14953684283903435, 0.3681651259267049]
  kettle_hand_distance:
    pre: {mean: 0.3487513346878083, std: 0.030637520934902084}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -8.135215447059051e-05, std: 0.00033382271426554905}
    postcondition:
      m09: [0.2572954795318578, 0.44004448553481773]
