format: skilligent.affordance/1
name: aff56
action: m03
actions: [m03, m21]
action_prior: [0.7368421052631579, 0.2631578947368421]
cluster:
  pattern: +00+00000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 17
  primitives: {m03: 13, m21: 4}
  fixed:
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
    m03: [cup_distance, kettle_distance, hand_distance, cup_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.3478280650485602, std: 0.20201492140100313}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m03: {weight: 0.9260803783842385, bias: 0.08296281095400838, std: 0.010135605746697909}
      m21: {weight: 1.0, bias: 0.03038716448992257, std: 0.002724931153185719}
    postcondition:
      m03: [0.12108985618899537, 0.8548985901578094]
      m21: [0.07264887244682605, 0.10181770703364834]
  teabag_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  teabag_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.2520796405357521, std: 0.10400629518849062}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m03: {weight: 0.8038710547355615, bias: 0.11632885327674537, std: 0.006776757274125302}
      m21: {weight: 1.0, bias: 0.031184744421822574, std: 0.0032788554365914017}
    postcondition:
      m03: [0.23713038663174757, 0.48248338164387605]
      m21: [0.10031051649824749, 0.1360032560155859]
  cup_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9978617248752674, 0.0007127583749109052, 0.0007127583749109052, 0.0007127583749109052]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.061388116686631834, std: 0.09371465196959695}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m03: {weight: 1.0, bias: 0.0007087945767002562, std: 0.0011288154745483449}
      m21: {weight: 1.0, bias: 0.0029097768141030933, std: 0.0011288154745483449}
    postcondition:
      m03: [0.007127143867426466, 0.01760650394135912]
      m21: [0.11682299584891923, 0.335018358985656]
  kettle_contact:
    pre: [0.2631578947368421, 0.7368421052631579]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0007137758743754461, 0.9992862241256246]
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m21: 0}
  kettle_weight:
    pre: [0.23809523809523808, 0.047619047619047616, 0.047619047619047616, 0.6666666666666666]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0007127583749109052, 0.0007127583749109052, 0.0007127583749109052, 0.9978617248752674]
      m21:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 3, m21: 0}
  hand_distance:
    pre: {mean: 0.33614964627828875, std: 0.08329789206891317}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m03: {weight: 0.9413823034646023, bias: 0.023338901169170333, std: 0.0026458304167311653}
      m21: {weight: 1.0, bias: -0.002411469531260542, std: 0.0017263166711147682}
    postcondition:
      m03: [0.27092605152274174, 0.4847513020550981]
      m21: [0.09758059220111254, 0.30713969872060376]
  hand_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  hand_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.13187936427882868, std: 0.13617858290621696}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -1.3000768217792188e-05, std: 0.0001}
      m21: {weight: 1.0, bias: 0.0007561699759441043, std: 0.0009552118305316993}
    postcondition:
      m03: [-0.2612332563214419, 0.58749948115523]
      m21: [0.026281411875770724, 0.03575578874293445]
  teabag_kettle_distance:
    pre: {mean: 0.3847908464309981, std: 0.14824495489519354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.04763624351112146, std: 0.013965181161859658}
      m21: {weight: 1.0, bias: -0.00024025180597563034, std: 0.0003067930253101973}
    postcondition:
      m03: [0.11290704934437135, 0.8516947746494818]
      m21: [0.11910299384181974, 0.3258183520519793]
  teabag_hand_distance:
    pre: {mean: 0.3112741154863635, std: 0.11384022337338515}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -2.0894921866264884e-05, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00031566577440503285, std: 0.0004491867142650321}
    postcondition:
      m03: [-0.007449584768494777, 0.6855178056058434]
      m21: [0.12709592035381628, 0.3142451950179495]
  cup_kettle_distance:
    pre: {mean: 0.2837505562725245, std: 0.055913613560111174}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.8028727656853198, bias: 0.11222231175747499, std: 0.006042407979450288}
      m21: {weight: 1.0, bias: -2.20223826802729e-05, std: 0.0001}
    postcondition:
      m03: [0.23006818607756768, 0.47681696094468123]
      m21: [0.12793216167464472, 0.33100168186901574]
  cup_hand_distance:
    pre: {mean: 0.231410416981999, std: 0.023726716231036282}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -1.0551736455543654e-05, std: 0.0001}
      m21: {weight: 1.0, bias: 2.1092361971050688e-05, std: 0.0001}
    postcondition:
      m03: [0.1606448234136843, 0.29891476215784246]
      m21: [0.15178239961777698, 0.32161109005873356]
  kettle_hand_distance:
    pre: {mean: 0.36906180452312176, std: 0.048259911018031294}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0027503785081615575, std: 0.0030580894686944565}
      m21: {weight: 1.0, bias: 4.826302815730266e-09, std: 0.0001}
    postcondition:
      m03: [0.27102006193535244, 0.481634734758402]
      m21: [0.12115343485302937, 0.551866363688359]
