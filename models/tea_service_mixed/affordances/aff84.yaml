format: skilligent.affordance/1
name: aff84
action: m02
actions: [m02]
action_prior: [1.0]
cluster:
  pattern: 000000-++000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m02: 9}
  fixed:
    m02: [cup_distance, kettle_distance, hand_distance]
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
    pre: {mean: 0.4562431183750578, std: 0.09653007824175949}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m02: {weight: 0.9924760314623032, bias: 0.0015239051875542914, std: 0.0016902735538046332}
    postcondition:
      m02: [0.16387382565927533, 0.7447947037295597]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_distance:
    pre: {mean: 0.2661688539269538, std: 0.03406842624494642}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m02: {weight: 1.0, bias: -0.00249968167664949, std: 0.0018981179127631862}
    postcondition:
      m02: [0.15820438521058328, 0.3691339592900252]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m02:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m02: 0}
  kettle_distance:
    pre: {mean: 0.020497614926331387, std: 0.007206096204252676}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m02: {weight: 0.0, bias: 0.011118652182728624, std: 0.0006798201127340255}
    postcondition:
      m02: [0.008367358694697813, 0.013869945670759434]
  kettle_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.0999000999000999, 0.9000999000999002]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 1}
  kettle_weight:
    pre: [0.7692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m02:
      - [0.09970089730807578, 0.10069790628115653, 0.0009970089730807579, 0.798604187437687]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m02: 3}
  hand_distance:
    pre: {mean: 0.32324156518805647, std: 0.029426452643791415}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m02: {weight: 0.9739508943131965, bias: 0.01022797884680371, std: 0.0016327628702873399}
    postcondition:
      m02: [0.23791774809161906, 0.41218103259019834]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m02:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m02: 0}
  teabag_cup_distance:
    pre: {mean: 0.20425007945824353, std: 0.10811221505667018}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -6.561622843048577e-06, std: 0.0001}
    postcondition:
      m02: [-0.12342000741388151, 0.5319070430846824]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.1944243402063962, std: 0.11836726108565437}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -6.644416911769548e-06, std: 0.0001}
    postcondition:
      m02: [-0.16432603862528933, 0.5531614302042582]
  teabag_kettle_distance:
    pre: {mean: 0.4532026240386502, std: 0.09545352541409201}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.00031582723911741415, std: 0.0026785417320298096}
    postcondition:
      m02: [0.16355655451542206, 0.7422170390836437]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.44297563423123454, std: 0.09134261298296563}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0005901380826640293, std: 0.0027581530740301507}
    postcondition:
      m02: [0.16579027873343694, 0.7189807135637041]
  teabag_hand_distance:
    pre: {mean: 0.39315172782648966, std: 0.11632198753434181}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 1.197073794053279e-06, std: 0.0001}
    postcondition:
      m02: [0.04063393216883554, 0.7456719176317319]
  cup_kettle_distance:
    pre: {mean: 0.26187608380669675, std: 0.03488935531975392}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0002453671317696933, std: 0.00259616094305223}
    postcondition:
      m02: [0.15587396670237286, 0.3673874666474811]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2535432391136498, std: 0.03599893092568827}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0005919859254581439, std: 0.002699762295240147}
    postcondition:
      m02: [0.14337929172657204, 0.3625232146498113]
  cup_hand_distance:
    pre: {mean: 0.26900055893578384, std: 0.03882051251684467}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: 8.769485851070316e-08, std: 0.0001}
    postcondition:
      m02: [0.1513457339727835, 0.38665555928850126]
  kettle_hand_distance:
    pre: {mean: 0.32951923152986773, std: 0.02757553176922248}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m02: {weight: 1.0, bias: -0.0008569841337000869, std: 0.0015918311388561574}
    postcondition:
      m02: [0.24385504003073494, 0.4134694547616004]
