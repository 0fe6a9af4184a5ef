format: skilligent.affordance/1
name: aff22
action: m27
actions: [m17, m27]
action_prior: [0.08888888888888889, 0.9111111111111111]
cluster:
  pattern: 000000-00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 44
  primitives: {m27: 40, m17: 3, m22: 1}
  fixed:
    m27: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
    m17: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, cup_hand_distance]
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
    pre: {mean: 0.03473464656971093, std: 0.012746866628785134}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m17: {weight: 1.0, bias: 0.0026391470374424117, std: 0.0029307222078564094}
      m27: {weight: 1.0, bias: -0.00032699828879481006, std: 0.0015498882480697656}
    postcondition:
      m17: [-0.0005424248973794083, 0.021801621447795037]
      m27: [0.002609895649670596, 0.07021703021195348]
  teabag_contact:
    pre: [0.9111111111111111, 0.08888888888888889]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
      m27:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1, m27: 0}
  teabag_weight:
    pre: [0.9111111111111111, 0.08888888888888889]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
      m27:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1, m27: 0}
  cup_distance:
    pre: {mean: 0.030766227171190763, std: 0.08094366418575963}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m17: {weight: 0.972398383239704, bias: 0.014926626667216706, std: 0.0017112388178434773}
      m27: {weight: 1.0, bias: -0.00089127021949152, std: 0.0017112388178434773}
    postcondition:
      m17: [0.19589353489230243, 0.45677456308477926]
      m27: [-0.005358169950735734, 0.021686005370646577]
  cup_contact:
    pre: [0.08888888888888889, 0.9111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000243842965130456, 0.9997561570348696]
    postcondition: {m17: 0, m27: 1}
  cup_weight:
    pre: [0.0851063829787234, 0.02127659574468085, 0.8085106382978723, 0.0851063829787234]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m27:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00026295030239284776, 0.00026295030239284776, 0.9992111490928214, 0.00026295030239284776]
      - [0.0024813895781637717, 0.0024813895781637717, 0.0024813895781637717, 0.9925558312655086]
    postcondition: {m17: 0, m27: 2}
  kettle_distance:
    pre: {mean: 0.3555204043404976, std: 0.06641238469081225}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m17: {weight: 1.0, bias: -0.013592508367596012, std: 0.0011288154745483449}
      m27: {weight: 1.0, bias: -0.029869626099285822, std: 0.004244784980896417}
    postcondition:
      m17: [0.3861739251639935, 0.6574436206697851]
      m27: [0.16948250599578674, 0.45483691894503864]
  kettle_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  kettle_weight:
    pre: [0.9361702127659575, 0.02127659574468085, 0.02127659574468085, 0.02127659574468085]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m27:
      - [0.9992688276870584, 0.00024372410431391668, 0.00024372410431391668, 0.00024372410431391668]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0, m27: 0}
  hand_distance:
    pre: {mean: 0.14888776715514382, std: 0.08456214550192698}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m17: {weight: 1.0, bias: -0.03568825316549792, std: 0.005385539230017859}
      m27: {weight: 1.0, bias: -0.05817036947774092, std: 0.0017263166711147682}
    postcondition:
      m17: [0.3266202621426597, 0.5087457574476381]
      m27: [0.06257595971855781, 0.07318631126542255]
  hand_contact:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  hand_weight:
    pre: [0.9777777777777777, 0.022222222222222223]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9997561570348696, 0.000243842965130456]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.05463583680929307, std: 0.07552648069562454}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.007936239262239927, std: 0.003955887425897092}
      m27: {weight: 1.0, bias: -4.0222249591003595e-05, std: 0.00044408537523493784}
    postcondition:
      m17: [0.20713925924959203, 0.4537453895898003]
      m27: [0.0029804443036187955, 0.06603024756356085]
  teabag_kettle_distance:
    pre: {mean: 0.3393225338057454, std: 0.07521080342251243}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.010272307498921903, std: 0.0029265004866576294}
      m27: {weight: 1.0, bias: -0.02582613517865947, std: 0.0055683432892930755}
    postcondition:
      m17: [0.3963236833979758, 0.6591093487533353]
      m27: [0.1384891823696187, 0.4587036714192284]
  teabag_hand_distance:
    pre: {mean: 0.12333967162778768, std: 0.0956373467262822}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.03360559605030964, std: 0.009130298448899746}
      m27: {weight: 1.0, bias: -0.05729088528474169, std: 0.001677861870779629}
    postcondition:
      m17: [0.3273562894493755, 0.5211081958024305]
      m27: [-0.02837683789998962, 0.11029968552881786]
  cup_kettle_distance:
    pre: {mean: 0.3314557554809365, std: 0.05410717709842935}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -6.807263354854006e-09, std: 0.0001}
      m27: {weight: 1.0, bias: -0.0297761715798756, std: 0.005035529791917899}
    postcondition:
      m17: [0.19033375797849988, 0.2549540781658867]
      m27: [0.16206509327597943, 0.4576158491163643]
  cup_hand_distance:
    pre: {mean: 0.1349604398129896, std: 0.03638420960798453}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0, std: 0.0001}
      m27: {weight: 0.0, bias: 0.0672604267026348, std: 0.0008568685847760689}
    postcondition:
      m17: [0.19585068638588837, 0.3340509476787134]
      m27: [0.06466898735951787, 0.06985186604575172]
  kettle_hand_distance:
    pre: {mean: 0.29164480102813145, std: 0.05165289742633952}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -5.156460610352316e-09, std: 0.0001}
      m27: {weight: 1.0, bias: -1.4856559309162077e-09, std: 0.0001}
    postcondition:
      m17: [0.12957027028439644, 0.5270120351097167]
      m27: [0.13866507462266772, 0.43912757093847543]
