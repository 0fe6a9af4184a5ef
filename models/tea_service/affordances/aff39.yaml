format: skilligent.affordance/1
name: aff39
action: m10
actions: [m10]
action_prior: [1.0]
cluster:
  pattern: +00+0000+000000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 15
  primitives: {m10: 15}
  fixed:
    m10: [kettle_distance, teabag_cup_distance]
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
    pre: {mean: 0.2782849802625272, std: 0.050193465691483995}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m10: {weight: 0.880262118510117, bias: 0.09800911414753775, std: 0.020308441596271345}
    postcondition:
      m10: [0.19756396513718033, 0.48838171570877165]
  teabag_contact:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_weight:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_distance:
    pre: {mean: 0.26984643979714834, std: 0.05161745933718356}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m10: {weight: 0.8229583528340194, bias: 0.10600289795199581, std: 0.010547750837486047}
    postcondition:
      m10: [0.19721560462215842, 0.4589349545090043]
  cup_contact:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  cup_weight:
    pre: [0.8888888888888888, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m10:
      - [0.9987515605493131, 0.0006242197253433207, 0.0006242197253433207]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m10: 0}
  kettle_distance:
    pre: {mean: 0.011904824896621922, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m10: {weight: 1.0, bias: 0.0008185639442213949, std: 0.001689712434363246}
    postcondition:
      m10: [0.0062989878175601505, 0.01914778986412648]
  kettle_contact:
    pre: [0.058823529411764705, 0.9411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0006246096189881324, 0.9993753903810118]
    postcondition: {m10: 1}
  kettle_weight:
    pre: [0.42105263157894735, 0.3157894736842105, 0.21052631578947367, 0.05263157894736842]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.12453300124533002, 0.0012453300124533003, 0.0012453300124533003, 0.8729763387297634]
      - [0.0016583747927031512, 0.1658374792703151, 0.0016583747927031512, 0.8308457711442787]
      - [0.002481389578163772, 0.002481389578163772, 0.2481389578163772, 0.7468982630272953]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 3}
  hand_distance:
    pre: {mean: 0.36020436218414054, std: 0.04206453806140005}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m10: {weight: 0.9790808466506132, bias: 0.006980296336679211, std: 0.003747195421780672}
    postcondition:
      m10: [0.23591384309789848, 0.48338513336444483]
  hand_contact:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  hand_weight:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0}
  teabag_cup_distance:
    pre: {mean: 0.037812433451349756, std: 0.004738147081353082}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 3.392200783341089e-06, std: 0.0001}
    postcondition:
      m10: [0.023698332034253415, 0.05193331927001276]
  teabag_kettle_distance:
    pre: {mean: 0.27405077668018785, std: 0.05041215764708355}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.8620124670230942, bias: 0.10052070725654555, std: 0.0200489885280889}
    postcondition:
      m10: [0.19394990822076252, 0.47956187848369625]
  teabag_hand_distance:
    pre: {mean: 0.24795638235499382, std: 0.03828710278776488}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -5.305276414622565e-06, std: 0.0001}
    postcondition:
      m10: [0.13367943856155545, 0.36222271559560293]
  cup_kettle_distance:
    pre: {mean: 0.2663890793034778, std: 0.05190453951761874}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 0.8185593372780232, bias: 0.1041953569425252, std: 0.009605537547885071}
    postcondition:
      m10: [0.1922715432914235, 0.452229707019142]
  cup_hand_distance:
    pre: {mean: 0.23529508457759055, std: 0.030635809585294913}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -5.257495251949813e-07, std: 0.0001}
    postcondition:
      m10: [0.14387890803731734, 0.32671020961881325]
  kettle_hand_distance:
    pre: {mean: 0.36195044394726966, std: 0.04172615203651271}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -0.0034144457876249495, std: 0.0035900916931763762}
    postcondition:
      m10: [0.23769729208136164, 0.479374704237928]
