format: skilligent.affordance/1
name: aff18
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: +00+00+00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 16
  primitives: {m19: 16}
  fixed:
    m19: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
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
    pre: {mean: 0.24709558128085898, std: 0.01099538147875189}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m19: {weight: 1.0, bias: 0.026957942982530177, std: 0.004447068209559183}
    postcondition:
      m19: [0.22668561870689274, 0.32142142981988553]
  teabag_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_distance:
    pre: {mean: 0.23394785093823706, std: 0.001936690208596171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m19: {weight: 1.0, bias: 0.022972453213960714, std: 0.001936690208596171}
    postcondition:
      m19: [0.25035826610902845, 0.26348234219536715]
  cup_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.8947368421052632, 0.05263157894736842, 0.05263157894736842]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m19:
      - [0.99882491186839, 0.0005875440658049352, 0.0005875440658049352]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.0160622264192413, std: 0.0028299009029805074}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m19: {weight: 1.0, bias: 0.05269322388302512, std: 0.0025321817998967696}
    postcondition:
      m19: [0.06157506659197598, 0.07593583401255688]
  kettle_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  kettle_weight:
    pre: [0.85, 0.05, 0.05, 0.05]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9982384028185552, 0.0005871990604815031, 0.0005871990604815031, 0.0005871990604815031]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  hand_distance:
    pre: {mean: 0.289101647298019, std: 0.030586210036919425}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m19: {weight: 1.0, bias: -0.012222199965563023, std: 0.002157632376174572}
    postcondition:
      m19: [0.18149587884725127, 0.37226301581766064]
  hand_contact:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.9444444444444444, 0.05555555555555555]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9994121105232215, 0.0005878894767783657]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.0383828786475709, std: 0.004746971199217529}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 5.256726504393894e-07, std: 0.0001}
    postcondition:
      m19: [0.024187004698426648, 0.05257980394201604]
  teabag_kettle_distance:
    pre: {mean: 0.23974124200211455, std: 0.009464325937825023}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -7.875628147153285e-07, std: 0.0001}
    postcondition:
      m19: [0.2114879480005992, 0.2679929608780005]
  teabag_hand_distance:
    pre: {mean: 0.3038296861728037, std: 0.0240242286902791}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -8.641527996650078e-05, std: 0.0003444206345140543}
    postcondition:
      m19: [0.23140492940506913, 0.37608161238060517]
  cup_kettle_distance:
    pre: {mean: 0.22794214231091062, std: 0.0020451159487927754}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -4.4635659532978045e-06, std: 0.0001}
    postcondition:
      m19: [0.22181370239826945, 0.23406165509164514]
  cup_hand_distance:
    pre: {mean: 0.2857637918549665, std: 0.017622066207401445}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -1.3988588507332644e-07, std: 0.0001}
    postcondition:
      m19: [0.23317963145741133, 0.3383476724807514]
  kettle_hand_distance:
    pre: {mean: 0.294118504046606, std: 0.03057237740217808}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -3.956594145596709e-06, std: 0.0001}
    postcondition:
      m19: [0.20287905187384592, 0.385350043031075]
