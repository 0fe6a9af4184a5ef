format: skilligent.affordance/1
name: aff33
action: m27
actions: [m27]
action_prior: [1.0]
cluster:
  pattern: 0000---00000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 8
  primitives: {m27: 8}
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
    pre: {mean: 0.0423377653088836, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m27: {weight: 1.0, bias: 0.005215940226156846, std: 0.002472717351181521}
    postcondition:
      m27: [0.03796676445695683, 0.05714064661312406]
  teabag_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  cup_distance:
    pre: {mean: 0.00815965376488315, std: 0.003358470147432784}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m27: {weight: 1.0, bias: -0.0009122314646025128, std: 0.0030021569238206907}
    postcondition:
      m27: [0.0022927573544519976, 0.012202087246109272]
  cup_contact:
    pre: [0.1, 0.9]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8890122086570478, 0.11098779134295228]
    postcondition: {m27: 0}
  cup_weight:
    pre: [0.07692307692307693, 0.07692307692307693, 0.6923076923076923, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m27:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.8860619469026549, 0.001106194690265487, 0.11061946902654868, 0.001106194690265487, 0.001106194690265487]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m27: 0}
  kettle_distance:
    pre: {mean: 0.31539553195489384, std: 0.03076924005534645}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m27: {weight: 0.9967768511643215, bias: -0.00084080851805729, std: 0.0003984213207681605}
    postcondition:
      m27: [0.2220120796823039, 0.40506423370817196]
  kettle_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  kettle_weight:
    pre: [0.75, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0}
  hand_distance:
    pre: {mean: 0.06760100419291055, std: 0.0018375466267085713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m27: {weight: 1.0, bias: -0.00013939037810676604, std: 0.0018375466267085713}
    postcondition:
      m27: [0.06184616360373746, 0.07307706402587011]
  hand_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  hand_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.040371064461279436, std: 0.0021896458329119907}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.9758471380861926, bias: 0.0009838167504513367, std: 0.0001}
    postcondition:
      m27: [0.03399680891135862, 0.04676280002160954]
  teabag_kettle_distance:
    pre: {mean: 0.292507412553241, std: 0.03471350619459006}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.9710968818003531, bias: 0.00668812956895181, std: 0.003526859219201826}
    postcondition:
      m27: [0.18960191478739277, 0.3918804168183945]
  teabag_hand_distance:
    pre: {mean: 0.02735779136133278, std: 0.0024202504608596526}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.6833429952706787, bias: 0.00232097918416122, std: 0.0010763622498769266}
    postcondition:
      m27: [0.015112487332259023, 0.02691898122175029]
  cup_kettle_distance:
    pre: {mean: 0.3119866291584081, std: 0.0318136665213628}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.9662878378268911, bias: 0.008164027598508906, std: 0.003312191085203419}
    postcondition:
      m27: [0.21737108885096482, 0.40189473698680955]
  cup_hand_distance:
    pre: {mean: 0.06684376150830751, std: 0.0005014292633813871}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.0, bias: 0.06036692124222185, std: 0.00015995288561840052}
    postcondition:
      m27: [0.05972983010283978, 0.06100401238160392]
  kettle_hand_distance:
    pre: {mean: 0.2859503661470095, std: 0.03313688790211987}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.9999999994074183, bias: 5.6022306862968385e-09, std: 0.0001}
    postcondition:
      m27: [0.1870712417867209, 0.3848295013728617]
