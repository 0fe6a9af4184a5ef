format: skilligent.affordance/1
name: aff09
action: m09
actions: [m09]
action_prior: [1.0]
cluster:
  pattern: 0000000++000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 30
  primitives: {m09: 30}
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
    pre: {mean: 0.2800003709765209, std: 0.04408788065919751}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m09: {weight: 1.0, bias: -0.0005341518403712692, std: 0.002241168301703248}
    postcondition:
      m09: [0.14758833357449147, 0.41134410469780774]
  teabag_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_weight:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_distance:
    pre: {mean: 0.2714978744339501, std: 0.044599557995974835}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m09: {weight: 1.0, bias: -0.0004656654698200378, std: 0.001936690208596171}
    postcondition:
      m09: [0.13750474215235223, 0.4045596757759081]
  cup_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  cup_weight:
    pre: [0.9393939393939394, 0.030303030303030304, 0.030303030303030304]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m09:
      - [0.9993552546744036, 0.00032237266279819466, 0.00032237266279819466]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m09: 0}
  kettle_distance:
    pre: {mean: 0.014417786303194088, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m09: {weight: 1.0, bias: -0.0028307998525580755, std: 0.001689712434363246}
    postcondition:
      m09: [0.006157400311892037, 0.017016572589379986]
  kettle_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.032247662044501774, 0.9677523379554982]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 1}
  kettle_weight:
    pre: [0.9117647058823529, 0.029411764705882353, 0.029411764705882353, 0.029411764705882353]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.03222687721559781, 0.1292297776345472, 0.16145665485014501, 0.6770866902997099]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 3}
  hand_distance:
    pre: {mean: 0.3591278519291926, std: 0.033925093631130186}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m09: {weight: 0.9980103435271905, bias: 0.0011624694428261917, std: 0.002157632376174572}
    postcondition:
      m09: [0.25833968474470326, 0.46081187588901995]
  hand_contact:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  hand_weight:
    pre: [0.96875, 0.03125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.999677523379555, 0.0003224766204450177]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.037366983000448876, std: 0.0051903127979796}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -3.563514778707454e-06, std: 0.0001}
    postcondition:
      m09: [0.02183643415711671, 0.052890404814223635]
  teabag_kettle_distance:
    pre: {mean: 0.2761623368696656, std: 0.044870301310737576}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -0.0001820977971690165, std: 0.0023407126216725563}
    postcondition:
      m09: [0.14376711364147995, 0.4081933645035132]
  teabag_hand_distance:
    pre: {mean: 0.2682173321929254, std: 0.038622019585383395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -6.251248159201232e-06, std: 0.0001}
    postcondition:
      m09: [0.15295316027762962, 0.38346900161190267]
  cup_kettle_distance:
    pre: {mean: 0.2683713159017666, std: 0.04549386912994753}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -0.00026804378656663613, std: 0.0024627232918883147}
    postcondition:
      m09: [0.1337592804307947, 0.4024472637996052]
  cup_hand_distance:
    pre: {mean: 0.25636601997061814, std: 0.03341643291046047}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -1.0326227260243348e-06, std: 0.0001}
    postcondition:
      m09: [0.15665435094645463, 0.35607562374932966]
  kettle_hand_distance:
    pre: {mean: 0.3625908334730453, std: 0.033658181441643155}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -0.0005588126622739035, std: 0.0017240831419472436}
    postcondition:
      m09: [0.26258474844282986, 0.46147929317871283]
