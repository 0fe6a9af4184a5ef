format: skilligent.affordance/1
name: aff53
action: m14
actions: [m14]
action_prior: [1.0]
cluster:
  pattern: 000+0000-000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m14: 4}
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
    pre: {mean: 0.22256205556659486, std: 0.0362029311368376}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m14: {weight: 1.0, bias: 0.00928515287317546, std: 0.002472717351181521}
    postcondition:
      m14: [0.12087253862784306, 0.34282187825169763]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_distance:
    pre: {mean: 0.1995317653248904, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m14: {weight: 1.0, bias: 0.009325024484306721, std: 0.0015947032180664686}
    postcondition:
      m14: [0.20295987409657307, 0.21475370552182121]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m14:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m14: 0}
  kettle_distance:
    pre: {mean: 0.015598996139281677, std: 0.0003984213207681605}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m14: {weight: 1.0, bias: -5.020357911300535e-06, std: 0.0003984213207681605}
    postcondition:
      m14: [0.014022879545390835, 0.017165072017349917]
  kettle_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m14: 1}
  kettle_weight:
    pre: [0.125, 0.125, 0.625, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m14:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.001988071570576541, 0.7972166998011929, 0.1988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m14: 1}
  hand_distance:
    pre: {mean: 0.212964099657673, std: 0.03641144851446119}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m14: {weight: 0.9849123911161188, bias: 0.0073439649132020016, std: 0.0018375466267085713}
    postcondition:
      m14: [0.10993997188916466, 0.3242499191686996]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m14: 0}
  teabag_cup_distance:
    pre: {mean: 0.038737245083878116, std: 0.004798927563487021}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.9868513675829823, bias: 0.0005388864663439172, std: 0.0001}
    postcondition:
      m14: [0.024632183561163402, 0.05290139594636898]
  teabag_kettle_distance:
    pre: {mean: 0.2091905599844016, std: 0.036144887996664245}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.009208438273132308, std: 0.0010808425371907108}
    postcondition:
      m14: [0.10797044940239117, 0.3288275471126766]
  teabag_hand_distance:
    pre: {mean: 0.24871970361686463, std: 0.01806856348988479}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: -1.2011391389774029e-06, std: 0.0001}
    postcondition:
      m14: [0.19479562978047116, 0.30264137517498013]
  cup_kettle_distance:
    pre: {mean: 0.18620393233990817, std: 0.0001002475711045965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 1.0, bias: 0.009245916467499088, std: 0.0010195198468428246}
    postcondition:
      m14: [0.19256669917091385, 0.19833299844390073]
  cup_hand_distance:
    pre: {mean: 0.23291169433406755, std: 0.027943864923615294}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.9999908138325988, bias: 1.011485488741637e-06, std: 0.0001}
    postcondition:
      m14: [0.1495278180068187, 0.3162933145006662]
  kettle_hand_distance:
    pre: {mean: 0.20657480409167817, std: 0.036379964953013745}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m14: {weight: 0.986578377004878, bias: 0.006489774697205776, std: 0.00035481433497381204}
    postcondition:
      m14: [0.10318709489759673, 0.3173969243985518]
