format: skilligent.affordance/1
name: aff65
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: '+00000000000000000'
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m06: 7}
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
    pre: {mean: 0.04445316395266503, std: 0.019550475155399736}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m06: {weight: 0.0767556238218153, bias: 0.11379730084894547, std: 0.02338240606630066}
    postcondition:
      m06: [0.04651957160958159, 0.18789909074838984]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.08446241665471417, std: 0.005919870768868165}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m06: {weight: 0.7491478056907492, bias: 0.02332578666567011, std: 0.0017877181994715148}
    postcondition:
      m06: [0.07082515050504941, 0.10237609102672461]
  cup_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333, 0.08333333333333333]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9950248756218907, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634, 0.0012437810945273634]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.30954773590191736, std: 0.032260867366594406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m06: {weight: 0.9914982738738011, bias: 0.002673416717914593, std: 0.0003984213207681605}
    postcondition:
      m06: [0.21413546679800155, 0.40504345829441635]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 0}
  hand_distance:
    pre: {mean: 0.1713741376080467, std: 0.011333833649564065}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m06: {weight: 1.0, bias: -0.0005539027985000151, std: 0.0018375466267085713}
    postcondition:
      m06: [0.13479694250696894, 0.2068435271121245]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_cup_distance:
    pre: {mean: 0.04014970728021782, std: 0.02223334124782522}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.03987539769059491, std: 0.003391995099614787}
    postcondition:
      m06: [0.02974507473845923, 0.05000572064273058]
  teabag_kettle_distance:
    pre: {mean: 0.31063112031450635, std: 0.032577601784203304}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.8808954502156457, bias: 0.05142936299623102, std: 0.007706175229649853}
    postcondition:
      m06: [0.23639654937558252, 0.4137292577777546]
  teabag_hand_distance:
    pre: {mean: 0.19058797591112023, std: 0.014059278518690045}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.02376665007074372, bias: 0.22883558968967432, std: 0.012503303637266986}
    postcondition:
      m06: [0.19604034014186356, 0.27069011469982696]
  cup_kettle_distance:
    pre: {mean: 0.3145291076113917, std: 0.030996994070776406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.9997242827908879, bias: 7.253910706667144e-05, std: 0.0001}
    postcondition:
      m06: [0.22204656997201136, 0.4069832812894352]
  cup_hand_distance:
    pre: {mean: 0.2116257034466311, std: 0.01111755045675718}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -9.52741957291733e-07, std: 0.0001}
    postcondition:
      m06: [0.17844597291654904, 0.2448035284927986]
  kettle_hand_distance:
    pre: {mean: 0.38812926591856706, std: 0.0449911055283286}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.9999999281805759, bias: 4.282814901929959e-08, std: 0.0001}
    postcondition:
      m06: [0.25387793563246464, 0.5223806261105268]
