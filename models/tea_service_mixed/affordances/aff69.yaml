format: skilligent.affordance/1
name: aff69
action: m24
actions: [m24]
action_prior: [1.0]
cluster:
  pattern: 0000++000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m24: 8, m25: 1}
  fixed:
    m24: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance]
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
    pre: {mean: 0.03415718205888803, std: 0.011929999817694784}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m24: {weight: 1.0, bias: 0.00020221248755641474, std: 0.0015498882480697656}
    postcondition:
      m24: [-0.0020106018595501957, 0.07072939095243908]
  teabag_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  cup_distance:
    pre: {mean: 0.001355698248225399, std: 0.0017112388178434773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m24: {weight: 1.0, bias: -3.767437069312132e-05, std: 0.0017112388178434773}
    postcondition:
      m24: [-0.0038187725655100743, 0.006454820320574629]
  cup_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.11098779134295228, 0.8890122086570478]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1}
  cup_weight:
    pre: [0.75, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.1107419712070875, 0.11184939091915837, 0.6655592469545958, 0.11184939091915837]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 2}
  kettle_distance:
    pre: {mean: 0.22770330290157542, std: 0.0019567847006970985}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m24: {weight: 1.0, bias: 0.00017361895400853228, std: 0.0011288154745483449}
    postcondition:
      m24: [0.22083214015125296, 0.23492170355991493]
  kettle_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  kettle_weight:
    pre: [0.75, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0}
  hand_distance:
    pre: {mean: 0.2305158094201732, std: 0.03001417821532042}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m24: {weight: 0.9973577729140946, bias: 0.0006165235683545031, std: 0.0017263166711147682}
    postcondition:
      m24: [0.1410487993978548, 0.3199977163484418]
  hand_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  hand_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0}
  teabag_cup_distance:
    pre: {mean: 0.03346049972864334, std: 0.01076959838874481}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.0002981198994522756, std: 0.0006881974494431227}
    postcondition:
      m24: [0.0006242792016279211, 0.0668929600545633]
  teabag_kettle_distance:
    pre: {mean: 0.23734936714321098, std: 0.007635143408379352}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 6.304656678976853e-05, std: 0.0008093719687053275}
    postcondition:
      m24: [0.21593767773225106, 0.25888714968775045]
  teabag_hand_distance:
    pre: {mean: 0.24620914280100983, std: 0.040742919635996015}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.0004133481563499235, std: 0.0008533668234898847}
    postcondition:
      m24: [0.12445871614987727, 0.3687862657648422]
  cup_kettle_distance:
    pre: {mean: 0.2281476438915585, std: 0.0019815052872214564}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00017693737983865213, std: 0.0006101608113518306}
    postcondition:
      m24: [0.2223927051927661, 0.2342564573500282]
  cup_hand_distance:
    pre: {mean: 0.2312579453789365, std: 0.030145578196906442}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -6.345307660161545e-05, std: 0.0001243520120469526}
    postcondition:
      m24: [0.1414035598089153, 0.3209854247957544]
  kettle_hand_distance:
    pre: {mean: 0.26584240655875, std: 0.047865441813686016}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 4.679445129995852e-10, std: 0.0001}
    postcondition:
      m24: [0.12301420947538635, 0.40867060457800264]
