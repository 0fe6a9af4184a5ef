format: skilligent.affordance/1
name: aff13
action: m13
actions: [m13, m14, m30]
action_prior: [0.5172413793103449, 0.3448275862068966, 0.13793103448275862]
cluster:
  pattern: -00+00+00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m13: 14, m14: 9, m30: 3, m15: 1}
  fixed:
    m14: [teabag_distance, kettle_distance, hand_distance, teabag_cup_horizontal_distance, teabag_kettle_distance,
      teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
    m13: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m30: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.40275274177956205, std: 0.19991490898011466}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m13: {weight: 0.17443927444761365, bias: 0.05100407026825425, std: 0.02103501884964462}
      m14: {weight: 0.07075099074636872, bias: 0.020296963539385822, std: 0.005088175617060672}
      m30: {weight: 1.0, bias: -0.46025633439638414, std: 0.0016902735538046332}
    postcondition:
      m13: [0.08289005340882342, 0.21295556328509624]
      m14: [0.011746803998532899, 0.048168451678841345]
      m30: [0.02203898604715828, 0.0336135594716869]
  teabag_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  teabag_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  cup_distance:
    pre: {mean: 0.272749201834611, std: 0.04384116153848856}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m13: {weight: 1.0, bias: 0.05604836636807325, std: 0.02692606082250905}
      m14: {weight: 0.9539686652336037, bias: 0.029833251275432755, std: 0.008692475223359754}
      m30: {weight: 1.0, bias: 0.011961071764876319, std: 0.001571591942086076}
    postcondition:
      m13: [0.23060918991057733, 0.3951301976406535]
      m14: [0.12505646263030656, 0.4506100240133155]
      m30: [0.3601844954623378, 0.37169666616063246]
  cup_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  cup_weight:
    pre: [0.8709677419354839, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903, 0.03225806451612903]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9973404255319149, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m14:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m30:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0, m14: 0, m30: 0}
  kettle_distance:
    pre: {mean: 0.24089074951573966, std: 0.1954285272043435}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m13: {weight: 1.0, bias: 0.4449028160052636, std: 0.025921609256202155}
      m14: {weight: 0.9437893187424851, bias: 0.06361387193983983, std: 0.008756903458059904}
      m30: {weight: 1.0, bias: 0.16722699172477015, std: 0.0016230953730586167}
    postcondition:
      m13: [0.43480675024239607, 0.5925846950049765]
      m14: [0.3491573474148949, 0.6682093721071986]
      m30: [0.513759549822061, 0.5246039955131495]
  kettle_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  kettle_weight:
    pre: [0.9, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m14:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m30:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m13: 0, m14: 0, m30: 0}
  hand_distance:
    pre: {mean: 0.3243160577000104, std: 0.059759657315561626}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m13: {weight: 0.0, bias: 0.3944605186365141, std: 0.04466334523415402}
      m14: {weight: 0.7570069525164848, bias: 0.14637400780385232, std: 0.01693775390087146}
      m30: {weight: 1.0, bias: 0.0909470186858135, std: 0.0016327628702873399}
    postcondition:
      m13: [0.2589167783144137, 0.5300042589586145]
      m14: [0.3120849954124486, 0.5506816944031832]
      m30: [0.41786383463839377, 0.43042435670491824]
  hand_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  hand_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  teabag_cup_distance:
    pre: {mean: 0.311153949443281, std: 0.04106493310066091}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.0376760042408411e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -3.041180093165612e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -1.3578425067994893e-05, std: 0.0001}
    postcondition:
      m13: [0.24570223741500627, 0.37942842600944693]
      m14: [0.13093745599038134, 0.44896317026086274]
      m30: [0.36780416764657947, 0.3684103942780194]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.30766201489920386, std: 0.04162791515400171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.0493269667003321e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -2.9142532208937933e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -1.3617354074957344e-05, std: 0.0001}
    postcondition:
      m13: [0.24158417049114217, 0.37670857673295927]
      m14: [0.1246293323227724, 0.4476559549442777]
      m30: [0.3649186787270329, 0.3655249066011771]
  teabag_kettle_distance:
    pre: {mean: 0.5268450810830524, std: 0.0346291395658629}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.075504546393142e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -3.09270440732343e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -1.4646475471669085e-05, std: 0.0001}
    postcondition:
      m13: [0.4728458827485935, 0.6000905793058633]
      m14: [0.3569607948053254, 0.6686678195202548]
      m30: [0.5236521281229559, 0.5242583818173608]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5149609538125046, std: 0.035515327674908406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.098057322254653e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -2.9414470963569825e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -1.4932794775083616e-05, std: 0.0001}
    postcondition:
      m13: [0.4598547028044709, 0.5898294600333605]
      m14: [0.3405600781909697, 0.6605027452123529]
      m30: [0.5117595221775209, 0.5123657808305053]
  teabag_hand_distance:
    pre: {mean: 0.44303095606802706, std: 0.028340860523478992}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -5.589283154591332e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -2.592968494659805e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -9.357985246094547e-06, std: 0.0001}
    postcondition:
      m13: [0.3705905067787685, 0.5192354085762626]
      m14: [0.3252814862593514, 0.5602351057563034]
      m30: [0.43471996014185404, 0.4353261235759351]
  cup_kettle_distance:
    pre: {mean: 0.2249867020595791, std: 0.008531317479277671}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -2.2941520038835935e-08, std: 0.0001}
      m14: {weight: 1.0, bias: -3.4318382950241735e-09, std: 0.0001}
      m30: {weight: 1.0, bias: 1.409277561870148e-07, std: 0.0001}
    postcondition:
      m13: [0.21354614891968876, 0.24247845573366072]
      m14: [0.20881255682833688, 0.24447720555746288]
      m30: [0.2055896463809626, 0.20619579425567308]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.21537697293503782, std: 0.008936746626759246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -4.355737371976507e-09, std: 0.0001}
      m14: {weight: 1.0, bias: -3.33647488032835e-09, std: 0.0001}
      m30: {weight: 1.0, bias: 5.060709368231997e-08, std: 0.0001}
    postcondition:
      m13: [0.20341246720014053, 0.23368084294930805]
      m14: [0.1984617803452895, 0.2357733259282575]
      m30: [0.19506032867816672, 0.1956664765528772]
  cup_hand_distance:
    pre: {mean: 0.24866488863957129, std: 0.028735385605743444}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.0, std: 0.0001}
      m14: {weight: 1.0, bias: 0.0, std: 0.0001}
      m30: {weight: 1.0, bias: -1.9251078490489792e-06, std: 0.0001}
    postcondition:
      m13: [0.1536229635994239, 0.33597224437523127]
      m14: [0.1611414165085005, 0.3523752613958829]
      m30: [0.24212686703364286, 0.24273301490835333]
  kettle_hand_distance:
    pre: {mean: 0.306006445291726, std: 0.05416538753058301}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 2.2774238332491847e-08, std: 0.0001}
      m14: {weight: 1.0, bias: 6.906362229022436e-09, std: 0.0001}
      m30: {weight: 1.0, bias: -6.176172364646959e-07, std: 0.0001}
    postcondition:
      m13: [0.1563337024722127, 0.43745483393868456]
      m14: [0.12982157859495455, 0.4568021452962491]
      m30: [0.3863101238436665, 0.38691627171837695]
