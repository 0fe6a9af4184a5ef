format: skilligent.affordance/1
name: aff28
action: m13
actions: [m13]
action_prior: [1.0]
cluster:
  pattern: +00+00+0--00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 18
  primitives: {m13: 18}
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
    pre: {mean: 0.1923880414317018, std: 0.022592160213654174}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m13: {weight: 1.0, bias: 0.035906802488627286, std: 0.00515215227149353}
    postcondition:
      m13: [0.14548789485105468, 0.31110179298960344]
  teabag_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_weight:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_distance:
    pre: {mean: 0.16793861223897602, std: 0.0019221982335827531}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m13: {weight: 1.0, bias: 0.03151820081290898, std: 0.0015947032180664686}
    postcondition:
      m13: [0.1946371862331124, 0.20427643987065766]
  cup_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  cup_weight:
    pre: [0.8260869565217391, 0.043478260869565216, 0.043478260869565216, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m13:
      - [0.9978991596638652, 0.0005252100840336133, 0.0005252100840336133, 0.0005252100840336133, 0.0005252100840336133]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m13: 0}
  kettle_distance:
    pre: {mean: 0.01252067291772669, std: 0.0009124633696019495}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m13: {weight: 1.0, bias: 0.002785792951536423, std: 0.0005640516596903347}
    postcondition:
      m13: [0.01297329627536499, 0.01763963546316123]
  kettle_contact:
    pre: [0.05, 0.95]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0005260389268805891, 0.9994739610731194]
    postcondition: {m13: 1}
  kettle_weight:
    pre: [0.045454545454545456, 0.045454545454545456, 0.045454545454545456, 0.8636363636363636]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0005254860746190227, 0.0005254860746190227, 0.9464004203888597, 0.052548607461902264]
    postcondition: {m13: 2}
  hand_distance:
    pre: {mean: 0.2440301585464855, std: 0.02548753451028058}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m13: {weight: 0.667334359286379, bias: 0.04937889786057593, std: 0.015731898826649854}
    postcondition:
      m13: [0.14266093628687015, 0.28179627843462646]
  hand_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  hand_weight:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0}
  teabag_cup_distance:
    pre: {mean: 0.03952182606693842, std: 0.003737237332331925}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9944729643014656, bias: 0.000225806493820458, std: 0.0001}
    postcondition:
      m13: [0.02843482623515297, 0.0506235617992783]
  teabag_kettle_distance:
    pre: {mean: 0.1804452474176267, std: 0.022692960181940884}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.034795952574273446, std: 0.005516862326127391}
    postcondition:
      m13: [0.13251054954618946, 0.29797185043761065]
  teabag_hand_distance:
    pre: {mean: 0.2707453640520892, std: 0.02343815567626637}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.9250564085799653e-05, std: 0.0001}
    postcondition:
      m13: [0.2007845666177924, 0.3406676603582144]
  cup_kettle_distance:
    pre: {mean: 0.15629121026757006, std: 0.0021310687018888017}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.009010652901894246, bias: 0.1849124733677003, std: 0.0003278863030787114}
    postcondition:
      m13: [0.18525369851825793, 0.18738781991181871]
  cup_hand_distance:
    pre: {mean: 0.2521397680930263, std: 0.026505186912014037}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.9999893498951203, bias: 1.607340147235144e-06, std: 0.0001}
    postcondition:
      m13: [0.1730489257976471, 0.3312284544387508]
  kettle_hand_distance:
    pre: {mean: 0.2430309544205652, std: 0.02572391335972095}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 0.7270621485142055, bias: 0.03345137710574463, std: 0.014770028175388597}
    postcondition:
      m13: [0.13903612591046122, 0.2812638440539761]
