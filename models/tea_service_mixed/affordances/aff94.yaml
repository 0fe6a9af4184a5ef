format: skilligent.affordance/1
name: aff94
action: m28
actions: [m28]
action_prior: [1.0]
cluster:
  pattern: 0000---00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 3
  primitives: {m28: 3}
  fixed:
    m28: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.0441463147373913, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m28: {weight: 1.0, bias: 0.00391576325733313, std: 0.0016902735538046332}
    postcondition:
      m28: [0.04287491522800335, 0.05324924076144551]
  teabag_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_distance:
    pre: {mean: 0.01146138265283647, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m28: {weight: 1.0, bias: -0.0044049651395835394, std: 0.001571591942086076}
    postcondition:
      m28: [0.002043846326329847, 0.012068988700176012]
  cup_contact:
    pre: [0.2, 0.8]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.7506234413965087, 0.24937655860349128]
    postcondition: {m28: 0}
  cup_weight:
    pre: [0.125, 0.125, 0.5, 0.125, 0.125]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m28:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.7450495049504952, 0.0024752475247524757, 0.24752475247524758, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m28: 0}
  kettle_distance:
    pre: {mean: 0.2955382014814285, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m28: {weight: 1.0, bias: -0.003036461488114354, std: 0.0006798201127340255}
    postcondition:
      m28: [0.28978792735366765, 0.2952155526329606]
  kettle_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  kettle_weight:
    pre: [0.5714285714285714, 0.14285714285714285, 0.14285714285714285, 0.14285714285714285]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  hand_distance:
    pre: {mean: 0.06751535471768345, std: 0.0016327628702873399}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m28: {weight: 1.0, bias: -0.0002763291519016405, std: 0.0016327628702873399}
    postcondition:
      m28: [0.06227435211989792, 0.0722036990116657]
  hand_contact:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  hand_weight:
    pre: [0.8, 0.2]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_cup_distance:
    pre: {mean: 0.0411718085087863, std: 0.00011607753500783343}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -1.039481033731036e-05, std: 0.0001}
    postcondition:
      m28: [0.04070274633177074, 0.04162008106512725]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.004170966214600786, std: 0.0017845688605647406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0008449176376146829, std: 0.0011189168521063525}
    postcondition:
      m28: [-0.0010532085561790663, 0.007705305710151272]
  teabag_kettle_distance:
    pre: {mean: 0.27165490239391926, std: 0.001566448855865693}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.001862122239077335, std: 0.0007609592925078306}
    postcondition:
      m28: [0.263024339685323, 0.27656122062436084]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.23623821974457848, std: 0.0018919570231321604}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 0.0012098836395532293, std: 0.0007785804245997172}
    postcondition:
      m28: [0.22974873824084724, 0.24514746852741615]
  teabag_hand_distance:
    pre: {mean: 0.027369069379275728, std: 0.0004367808302945712}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007843902507488544, std: 0.0011133005333058105}
    postcondition:
      m28: [0.017272180836901727, 0.021778152906672642]
  cup_kettle_distance:
    pre: {mean: 0.2911424750492883, std: 0.00045977747215709475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0018368623945645794, std: 0.0016665320864238929}
    postcondition:
      m28: [0.2844056246932994, 0.29420560061614803]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23263970565510617, std: 0.0006244218429550752}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 0.002102628728608604, std: 0.0018920289778794088}
    postcondition:
      m28: [0.228695475891157, 0.24078919287627262]
  cup_hand_distance:
    pre: {mean: 0.06693850723492928, std: 0.00022524800490500917}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.006545677305915369, std: 0.00013115849092201512}
    postcondition:
      m28: [0.05967695282233238, 0.061108707035695424]
  kettle_hand_distance:
    pre: {mean: 0.2640709056918796, std: 0.0005978991884418875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -4.089471261625732e-09, std: 0.0001}
    postcondition:
      m28: [0.2622336554490358, 0.2659081477557809]
