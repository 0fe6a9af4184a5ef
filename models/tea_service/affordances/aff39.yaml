format: skilligent.affordance/1
name: aff39
action: m25
actions: [m25]
action_prior: [1.0]
cluster:
  pattern: 000+00+00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m25: 11}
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
    pre: {mean: 0.037936899486305846, std: 0.009875635234713803}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m25: {weight: 0.9770113593320023, bias: 0.002661112426100012, std: 0.002472717351181521}
    postcondition:
      m25: [0.009903622496275213, 0.06954816582783924]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  cup_distance:
    pre: {mean: 0.0017370379160142292, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m25: {weight: 1.0, bias: 0.01074337288164619, std: 0.0015947032180664686}
    postcondition:
      m25: [0.00625074722927213, 0.01871007436604871]
  cup_contact:
    pre: [0.07692307692307693, 0.9230769230769231]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0008326394671107411, 0.9991673605328892]
    postcondition: {m25: 1}
  cup_weight:
    pre: [0.0625, 0.0625, 0.6875, 0.0625, 0.125]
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
      - [0.0009057971014492755, 0.0009057971014492755, 0.996376811594203, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.9803921568627451]
    postcondition: {m25: 2}
  kettle_distance:
    pre: {mean: 0.22330215405428422, std: 0.011231196426853848}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m25: {weight: 0.0, bias: 0.3526485835106651, std: 0.037780037514790935}
    postcondition:
      m25: [0.23990245993752196, 0.4653947070838082]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m25:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m25: 0}
  hand_distance:
    pre: {mean: 0.2554145995750252, std: 0.032131377997947845}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m25: {weight: 0.0, bias: 0.1259069907527499, std: 0.0018375466267085713}
    postcondition:
      m25: [0.1200133414955747, 0.13180064000992506]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m25:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03711457057995613, std: 0.009043426555338142}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 1.0, bias: -0.00013988274309920744, std: 0.00017777280699518346}
    postcondition:
      m25: [0.009604042923794066, 0.06434533274991977]
  teabag_kettle_distance:
    pre: {mean: 0.23670855071238223, std: 0.01288921834797926}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.3381695013068295, std: 0.04821127160966196}
    postcondition:
      m25: [0.19430905785046576, 0.4820299447631932]
  teabag_hand_distance:
    pre: {mean: 0.2733325990112665, std: 0.03658776512100317}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.09530889419209662, std: 0.023680424069836274}
    postcondition:
      m25: [0.024646530648399098, 0.16597125773579413]
  cup_kettle_distance:
    pre: {mean: 0.22309393731130261, std: 0.011373285870323064}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.3520721801101266, std: 0.04382427891332667}
    postcondition:
      m25: [0.22130222340903763, 0.48284213681121557]
  cup_hand_distance:
    pre: {mean: 0.2561687168927062, std: 0.03235539270654965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.0, bias: 0.12527810319803345, std: 0.0007010306529820232}
    postcondition:
      m25: [0.12314412502134818, 0.1274120813747187]
  kettle_hand_distance:
    pre: {mean: 0.3011772306049558, std: 0.04298379804636407}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m25: {weight: 0.9999991414805683, bias: 3.065181820481978e-07, std: 0.0001}
    postcondition:
      m25: [0.17291571516308735, 0.4294388419501787]
