format: skilligent.affordance/1
name: aff16
action: m18
actions: [m18, m27]
action_prior: [0.9245283018867925, 0.07547169811320754]
cluster:
  pattern: 000-00-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 51
  primitives: {m18: 48, m27: 3}
  fixed:
    m18: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance]
    m27: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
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
    pre: {mean: 0.012516550622064856, std: 0.008528491010749688}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m18: {weight: 1.0, bias: 0.003882692198186183, std: 0.0018944483753555465}
      m27: {weight: 1.0, bias: -0.0019298744558006592, std: 0.0016902735538046332}
    postcondition:
      m18: [0.008073525270421072, 0.02065091648005606]
      m27: [0.037421152516534086, 0.04893690205639336]
  teabag_contact:
    pre: [0.07547169811320754, 0.9245283018867925]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00020403999183840033, 0.9997959600081616]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 1, m27: 0}
  teabag_weight:
    pre: [0.07547169811320754, 0.9245283018867925]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00020403999183840033, 0.9997959600081616]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 1, m27: 0}
  cup_distance:
    pre: {mean: 0.2747898304424829, std: 0.08374710855840911}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m18: {weight: 0.10209007394833354, bias: 0.07932633948312878, std: 0.010658823816906266}
      m27: {weight: 1.0, bias: -0.008062863573069847, std: 0.001571591942086076}
    postcondition:
      m18: [0.07219091830689633, 0.14590805387625502]
      m27: [-0.0024032112901543664, 0.01245033494669826]
  cup_contact:
    pre: [0.9245283018867925, 0.07547169811320754]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m18: 0, m27: 1}
  cup_weight:
    pre: [0.875, 0.017857142857142856, 0.07142857142857142, 0.017857142857142856, 0.017857142857142856]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m18:
      - [0.9991843393148452, 0.00020391517128874392, 0.00020391517128874392, 0.00020391517128874392, 0.00020391517128874392]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m27:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0024752475247524757, 0.0024752475247524757, 0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m18: 0, m27: 2}
  kettle_distance:
    pre: {mean: 0.4904555909059127, std: 0.0686230034219099}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m18: {weight: 0.42543136765483197, bias: 0.032108725601706516, std: 0.03001236970662513}
      m27: {weight: 1.0, bias: -0.028135812491612438, std: 0.00191347109154498}
    postcondition:
      m18: [0.12869954094532812, 0.36131993764473835]
      m27: [0.13237748375563801, 0.47290088229511223]
  kettle_contact:
    pre: [0.9811320754716981, 0.018867924528301886]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m27: 0}
  kettle_weight:
    pre: [0.9454545454545454, 0.01818181818181818, 0.01818181818181818, 0.01818181818181818]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.9993881297165003, 0.0002039567611666327, 0.0002039567611666327, 0.0002039567611666327]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m27:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0, m27: 0}
  hand_distance:
    pre: {mean: 0.3837703803293281, std: 0.07773482233480047}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m18: {weight: 0.0, bias: 0.21394978598736233, std: 0.03400707562008778}
      m27: {weight: 1.0, bias: -0.05871322214968009, std: 0.0016327628702873399}
    postcondition:
      m18: [0.11064588757513322, 0.31725368439959145]
      m27: [0.06302778382625931, 0.07307274409621534]
  hand_contact:
    pre: [0.9811320754716981, 0.018867924528301886]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m27: 0}
  hand_weight:
    pre: [0.9811320754716981, 0.018867924528301886]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9997959600081616, 0.00020403999183840033]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.2780052878853015, std: 0.07861057707711186}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.1020062071455823, std: 0.011886233521390729}
      m27: {weight: 1.0, bias: 4.955329633682393e-06, std: 0.0001}
    postcondition:
      m18: [0.06597958150976937, 0.13803283278139522]
      m27: [0.04075890369433844, 0.0417571918307189]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.2643829806084346, std: 0.08380779976056436}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.009913840663177612, std: 0.003417051457219988}
      m27: {weight: 1.0, bias: -0.000125177177574996, std: 0.0005665972955714116}
    postcondition:
      m18: [-0.0004512173926540571, 0.02027889871900928]
      m27: [-0.0003249759416916976, 0.008679870224994408]
  teabag_kettle_distance:
    pre: {mean: 0.49227719094275124, std: 0.07305287850748164}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.23221041774896714, std: 0.03835213765362738}
      m27: {weight: 1.0, bias: -0.017457355417032843, std: 0.002052924467542519}
    postcondition:
      m18: [0.11597429386488906, 0.3484465416330452]
      m27: [0.11673868423611763, 0.45283645352152146]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.48962699605822263, std: 0.0790183921022448}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.22895756769852002, std: 0.038751334002611916}
      m27: {weight: 1.0, bias: 0.006576370949818139, std: 0.002123622581380526}
    postcondition:
      m18: [0.11151159186236087, 0.34640354353467917]
      m27: [0.11593947120752465, 0.4257909688172017]
  teabag_hand_distance:
    pre: {mean: 0.3855224425414994, std: 0.08718527996036138}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.0, bias: 0.21374828423659387, std: 0.0342763791136629}
      m27: {weight: 0.0, bias: 0.026624495765636205, std: 0.000928112346677456}
    postcondition:
      m18: [0.10986462827136922, 0.3176319402018185]
      m27: [0.023779161635291934, 0.029469829895980477]
  cup_kettle_distance:
    pre: {mean: 0.25133391923784726, std: 0.042897852773488315}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 1.5848872982523094e-08, std: 0.0001}
      m27: {weight: 1.0, bias: -0.024452322953428956, std: 0.0038253102287205995}
    postcondition:
      m18: [0.13014073906096144, 0.3634658370381184]
      m27: [0.1271949164757451, 0.4715489812828626]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2394170144929772, std: 0.040236202070426025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 1.3313843598196835e-09, std: 0.0001}
      m27: {weight: 1.0, bias: 0.006402582370209585, std: 0.002873594140190628}
    postcondition:
      m18: [0.1175240835033781, 0.35826257630663294]
      m27: [0.11136891520406342, 0.42902822794170437]
  cup_hand_distance:
    pre: {mean: 0.24667448629984196, std: 0.04460571810374548}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 2.70130862007704e-09, std: 0.0001}
      m27: {weight: 0.0, bias: 0.06683144418988918, std: 0.0003147922518625096}
    postcondition:
      m18: [0.15234553460361644, 0.35608249301713457]
      m27: [0.06578553536536354, 0.06787735301441482]
  kettle_hand_distance:
    pre: {mean: 0.32524617425549246, std: 0.05372757459820635}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: -6.812238597294258e-09, std: 0.0001}
      m27: {weight: 1.0, bias: -4.152673186800608e-09, std: 0.0001}
    postcondition:
      m18: [0.16716127257784774, 0.48870403049198086]
      m27: [0.11369528409781579, 0.450829565174688]
