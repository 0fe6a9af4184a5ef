format: skilligent.affordance/1
name: aff85
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 00000-+00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m26: 3}
  fixed:
    m26: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_hand_distance]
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
    pre: {mean: 0.02032206502125114, std: 0.0020379438720081458}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m26: {weight: 1.0, bias: -0.0024960178510997043, std: 0.0016902735538046332}
    postcondition:
      m26: [0.011821664601748992, 0.023830429738553878]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.005156651914625527, std: 0.0024642924199901745}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m26: {weight: 1.0, bias: -0.001422043339894226, std: 0.0049507703461262}
    postcondition:
      m26: [-0.008285530679224705, 0.015754747828687306]
  cup_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.125, 0.125, 0.125, 0.25, 0.375]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.004901960784313725, 0.004901960784313725, 0.4950980392156863, 0.49019607843137253, 0.004901960784313725]
      - [0.003289473684210527, 0.003289473684210527, 0.6611842105263158, 0.003289473684210527, 0.32894736842105265]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.22575085102109038, std: 0.0017731435724090668}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m26: {weight: 1.0, bias: 0.10068124264339356, std: 0.060841589900036526}
    postcondition:
      m26: [0.14730037919549452, 0.5055638081334733]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.25513673540467546, std: 0.029374649360090148}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m26: {weight: 0.0, bias: 0.10661461052094952, std: 0.03383333997299837}
    postcondition:
      m26: [0.0038360437714953927, 0.20939317727040363]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.021000793079375715, std: 0.001564463310972213}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: -0.002480125736285803, std: 0.00085932799135743}
    postcondition:
      m26: [0.013208501870492821, 0.023832832815687002]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.000546922406827557, std: 0.0001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: -2.8335875212364993e-05, std: 0.0003648227098308561}
    postcondition:
      m26: [-0.0006622120640329358, 0.00169938512726332]
  teabag_kettle_distance:
    pre: {mean: 0.22657630530494602, std: 0.003063294889907046}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.33870837935569514, std: 0.05927422827404183}
    postcondition:
      m26: [0.15906313058123664, 0.5183536281301536]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2236095788992782, std: 0.0039054506031799244}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.2641465586699761, std: 0.06721991201681454}
    postcondition:
      m26: [0.06042007376509781, 0.4678730435748544]
  teabag_hand_distance:
    pre: {mean: 0.24586195750712636, std: 0.029783758797223614}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.12381895820022011, std: 0.032380350693368996}
    postcondition:
      m26: [0.02568161844783179, 0.22195629795260843]
  cup_kettle_distance:
    pre: {mean: 0.2308848601323545, std: 0.002825767449915101}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.32721910265128673, std: 0.06131062499229227}
    postcondition:
      m26: [0.1414020831453848, 0.5130361221571886]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.22364048484638968, std: 0.00380849639278792}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.26390104859815444, std: 0.06750475765141896}
    postcondition:
      m26: [0.05931127271559483, 0.46849082448071405]
  cup_hand_distance:
    pre: {mean: 0.2568986949627737, std: 0.02873788673560322}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.10533671769960355, std: 0.03393656102868468}
    postcondition:
      m26: [0.0024829529306287235, 0.20819048246857838]
  kettle_hand_distance:
    pre: {mean: 0.2791853051701412, std: 0.06696334967581095}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 4.065287198540268e-08, std: 0.0001}
    postcondition:
      m26: [0.07623672199581502, 0.48213396965021127]
