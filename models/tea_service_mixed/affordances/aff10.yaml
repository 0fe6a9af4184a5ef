format: skilligent.affordance/1
name: aff10
action: m11
actions: [m10, m11]
action_prior: [0.09090909090909091, 0.9090909090909091]
cluster:
  pattern: 0000000--000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 42
  primitives: {m11: 39, m10: 3}
  fixed:
    m11: [cup_distance, kettle_distance, cup_kettle_distance]
    m10: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_hand_distance, cup_kettle_distance,
      cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.38254678039049894, std: 0.13325723719860305}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m10: {weight: 1.0, bias: -0.0022644211983944653, std: 0.0015498882480697656}
      m11: {weight: 1.0, bias: -0.0022519689342980756, std: 0.0015498882480697656}
    postcondition:
      m10: [0.31553712855444505, 0.6811657702507018]
      m11: [-0.027992582491397244, 0.7704177299868038]
  teabag_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0, m11: 0}
  teabag_weight:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0, m11: 0}
  cup_distance:
    pre: {mean: 0.23559115162391317, std: 0.0017112388178434773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m10: {weight: 1.0, bias: -0.003018835682025045, std: 0.0017112388178434773}
      m11: {weight: 1.0, bias: -0.0023314616170086407, std: 0.0017112388178434773}
    postcondition:
      m10: [0.22730375257680563, 0.23755676461920416]
      m11: [0.22767290116738892, 0.23886833382240208]
  cup_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0, m11: 0}
  cup_weight:
    pre: [0.9347826086956522, 0.021739130434782608, 0.021739130434782608, 0.021739130434782608]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m11:
      - [0.9992505620784413, 0.00024981264051961036, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 0, m11: 0}
  kettle_distance:
    pre: {mean: 0.015229428234020338, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m10: {weight: 1.0, bias: -0.0024473844961270057, std: 0.0011288154745483449}
      m11: {weight: 1.0, bias: -0.0006114142393480879, std: 0.0017348417519773844}
    postcondition:
      m10: [0.008327334536704757, 0.016269234254767485]
      m11: [0.00723214612983114, 0.022078306373691386]
  kettle_contact:
    pre: [0.022727272727272728, 0.9772727272727273]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.7506234413965087, 0.24937655860349128]
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9750062484378905, 0.024993751562109475]
    postcondition: {m10: 0, m11: 0}
  kettle_weight:
    pre: [0.021739130434782608, 0.9347826086956522, 0.021739130434782608, 0.021739130434782608]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m10:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.7468982630272953, 0.2481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m11:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.9745191106669998, 0.024981264051961032, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m10: 0, m11: 0}
  hand_distance:
    pre: {mean: 0.28635319268610476, std: 0.04763898313528669}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m10: {weight: 1.0, bias: 0.0017007179681050033, std: 0.0017263166711147682}
      m11: {weight: 0.9951801669934202, bias: 0.002728678238760145, std: 0.0017263166711147682}
    postcondition:
      m10: [0.30994144147866776, 0.3291487155849948]
      m11: [0.14079194391364527, 0.42979000484182417]
  hand_contact:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0, m11: 0}
  hand_weight:
    pre: [0.9772727272727273, 0.022727272727272728]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m10:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m11:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m10: 0, m11: 0}
  teabag_cup_distance:
    pre: {mean: 0.16221199416307605, std: 0.12253635263637012}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -3.5015631234351177e-06, std: 0.0001}
      m11: {weight: 1.0, bias: -6.07369159343063e-06, std: 0.0001}
    postcondition:
      m10: [0.0809051817699668, 0.4552680184416699]
      m11: [-0.2118950482552791, 0.5200179495819572]
  teabag_kettle_distance:
    pre: {mean: 0.3697175272230047, std: 0.13386427635894904}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.006346143469699528, std: 0.0014819377717749248}
      m11: {weight: 1.0, bias: 0.005736641722211621, std: 0.0028272826649448834}
    postcondition:
      m10: [0.30966735199923423, 0.6798428818250538]
      m11: [-0.035658781776940596, 0.7683068971720748]
  teabag_hand_distance:
    pre: {mean: 0.35732548074343323, std: 0.09557235986431628}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: -1.5302263101276321e-06, std: 0.0001}
      m11: {weight: 1.0, bias: -1.6042902652275874e-06, std: 0.0001}
    postcondition:
      m10: [0.305460871569476, 0.5147274454255845]
      m11: [0.06161603610552746, 0.6449132232653613]
  cup_kettle_distance:
    pre: {mean: 0.2225059661961351, std: 0.0005350541271064358}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.005535664341561164, std: 0.0012070518213059954}
      m11: {weight: 1.0, bias: 0.005787314979711699, std: 0.0024489405265609994}
    postcondition:
      m10: [0.22302027067881175, 0.23311180121630137]
      m11: [0.22123994735707836, 0.2353428603161753]
  cup_hand_distance:
    pre: {mean: 0.25683311716355517, std: 0.03316038565542545}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.0, std: 0.0001}
      m11: {weight: 1.0, bias: -5.546788319763603e-06, std: 0.0001}
    postcondition:
      m10: [0.2236609744640598, 0.3096223480438864]
      m11: [0.154127023705094, 0.35801911026223565]
  kettle_hand_distance:
    pre: {mean: 0.2831905980582865, std: 0.046479879081987016}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m10: {weight: 1.0, bias: 0.007993317916563417, std: 0.0015056565042086832}
      m11: {weight: 1.0, bias: 0.008220126230266394, std: 0.0021189301906994504}
    postcondition:
      m10: [0.3134804870693637, 0.3285213268557523]
      m11: [0.1450963292785293, 0.43313788991585234]
