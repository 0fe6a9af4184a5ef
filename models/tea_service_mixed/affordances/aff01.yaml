format: skilligent.affordance/1
name: aff01
action: m19
actions: [m01, m19]
action_prior: [0.3076923076923077, 0.6923076923076923]
cluster:
  pattern: 000-00-00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m19: 8, m01: 3}
  fixed:
    m01: [kettle_distance, hand_distance, kettle_hand_distance]
    m19: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_horizontal_distance,
      cup_hand_distance]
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
    pre: {mean: 0.15094983272248672, std: 0.23594471590111277}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m01: {weight: 1.0, bias: -0.0023980554142780295, std: 0.003678457363313044}
      m19: {weight: 1.0, bias: -0.0012531754474226513, std: 0.0016902735538046332}
    postcondition:
      m01: [0.2649076295753093, 0.7584461550801651]
      m19: [0.008160095510527751, 0.018889382774953997]
  teabag_contact:
    pre: [0.3076923076923077, 0.6923076923076923]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
    postcondition: {m01: 0, m19: 1}
  teabag_weight:
    pre: [0.3076923076923077, 0.6923076923076923]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
    postcondition: {m01: 0, m19: 1}
  cup_distance:
    pre: {mean: 0.16086675356651622, std: 0.08697418541425099}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m01: {weight: 1.0, bias: -0.030114097800143957, std: 0.012307878850901082}
      m19: {weight: 1.0, bias: -0.028438022535240838, std: 0.001571591942086076}
    postcondition:
      m01: [0.07561296416622437, 0.44533740700799523]
      m19: [0.07270057199189864, 0.09486499270509893]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m19: 0}
  cup_weight:
    pre: [0.75, 0.0625, 0.0625, 0.0625, 0.0625]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m19:
      - [0.9955752212389382, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0, m19: 0}
  kettle_distance:
    pre: {mean: 0.21128616394183208, std: 0.04459398831620343}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m01: {weight: 0.016627210060240323, bias: 0.011599522723955336, std: 0.0006798201127340255}
      m19: {weight: 1.0, bias: -0.006111850226545177, std: 0.003681522719252717}
    postcondition:
      m01: [0.011731563051325816, 0.01644386899759985]
      m19: [0.15665092599420036, 0.2999279225526561]
  kettle_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m19: 0}
  kettle_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m19:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0, m19: 0}
  hand_distance:
    pre: {mean: 0.261415685195057, std: 0.05457933928930097}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m01: {weight: 0.0, bias: 0.36889305418879625, std: 0.005405284567998955}
      m19: {weight: 0.9821154661903629, bias: 0.012549662884883378, std: 0.0016327628702873399}
    postcondition:
      m01: [0.3510788717924431, 0.3867072365851494]
      m19: [0.1745773596908208, 0.30556494160370995]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m19: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.15062969847126692, std: 0.08289225128660194}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.5998792469505235e-05, std: 0.0001}
      m19: {weight: 1.0, bias: -0.02802991555592188, std: 0.0016261774396154974}
    postcondition:
      m01: [0.0716355680705136, 0.4707994927157494]
      m19: [0.06755033643146581, 0.08719635636347371]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0813565550717734, std: 0.12306896315536871}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.625123000662902e-05, std: 0.0001}
      m19: {weight: 1.0, bias: 0.0007980250745320028, std: 0.004426270145298283}
    postcondition:
      m01: [0.06394084103869527, 0.47024450322262734]
      m19: [0.0032521003594581845, 0.021742783716481688]
  teabag_kettle_distance:
    pre: {mean: 0.2999750253281395, std: 0.1409890541204346}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.7133961614494247e-05, std: 0.0001}
      m19: {weight: 1.0, bias: -0.003885024844874182, std: 0.004024741007467562}
    postcondition:
      m01: [0.2583583842616077, 0.7614917225812272]
      m19: [0.1470468409985508, 0.28765778842681067]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.29393050835665935, std: 0.13736065982675089}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.7640850045075318e-05, std: 0.0001}
      m19: {weight: 1.0, bias: -0.0005702794846328338, std: 0.0038137059799050244}
    postcondition:
      m01: [0.2393909888443702, 0.7555200043444581]
      m19: [0.14652684357031032, 0.28753664235789267]
  teabag_hand_distance:
    pre: {mean: 0.2876504190885831, std: 0.10060527284976685}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -7.798689870275322e-06, std: 0.0001}
      m19: {weight: 1.0, bias: 0.009558169268686443, std: 0.0010805164681093986}
    postcondition:
      m01: [0.2542015360973888, 0.618442438568345]
      m19: [0.18210816854009376, 0.3007994829738297]
  cup_kettle_distance:
    pre: {mean: 0.24347322411148148, std: 0.03511028804324517}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.1451867647690091e-07, std: 0.0001}
      m19: {weight: 1.0, bias: 6.485863363395183e-08, std: 0.0001}
    postcondition:
      m01: [0.06403704279156316, 0.45242083224303564]
      m19: [0.1729549744810276, 0.30292490429384655]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2344786965250023, std: 0.03625083203029449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 3.606328914200022e-08, std: 0.0001}
      m19: {weight: 1.0, bias: 1.6253174833780193e-08, std: 0.0001}
    postcondition:
      m01: [0.0493678911412343, 0.4497719779276985]
      m19: [0.16129478102713712, 0.29634424306958596]
  cup_hand_distance:
    pre: {mean: 0.2763311683681759, std: 0.024650626268047694}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 0.0, std: 0.0001}
      m19: {weight: 1.0, bias: 1.3877537452522404e-08, std: 0.0001}
    postcondition:
      m01: [0.16571133070022698, 0.3678738129153179]
      m19: [0.21236569048850212, 0.3474506214232271]
  kettle_hand_distance:
    pre: {mean: 0.34639695995320047, std: 0.03714383804708988}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -8.056530117113898e-08, std: 0.0001}
      m19: {weight: 1.0, bias: -1.0187245889914376e-07, std: 0.0001}
    postcondition:
      m01: [0.3615088847270713, 0.38537428563277054]
      m19: [0.21749338139289381, 0.45501680542457296]
