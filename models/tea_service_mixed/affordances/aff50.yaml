format: skilligent.affordance/1
name: aff50
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: 000-00-00000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 25
  primitives: {m19: 25}
  fixed:
    m19: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance]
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
    pre: {mean: 0.014803020629100865, std: 0.0015498882480697656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m19: {weight: 1.0, bias: -0.0011633720679461424, std: 0.0015498882480697656}
    postcondition:
      m19: [0.0079670825194651, 0.01931221460284435]
  teabag_contact:
    pre: [0.037037037037037035, 0.9629629629629629]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00038446751249519417, 0.9996155324875048]
    postcondition: {m19: 1}
  teabag_weight:
    pre: [0.037037037037037035, 0.9629629629629629]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00038446751249519417, 0.9996155324875048]
    postcondition: {m19: 1}
  cup_distance:
    pre: {mean: 0.11626457572178221, std: 0.005186075835622659}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m19: {weight: 1.0, bias: -0.029761850798327907, std: 0.0017112388178434773}
    postcondition:
      m19: [0.07017685658028382, 0.10282859326662484]
  cup_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.896551724137931, 0.034482758620689655, 0.034482758620689655, 0.034482758620689655]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9988474836726852, 0.00038417210910487895, 0.00038417210910487895, 0.00038417210910487895]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.23849540782147932, std: 0.034288275375092346}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m19: {weight: 1.0, bias: -0.009034456563902837, std: 0.002710806454560741}
    postcondition:
      m19: [0.12282826072096664, 0.3360936417941864]
  kettle_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  kettle_weight:
    pre: [0.896551724137931, 0.034482758620689655, 0.034482758620689655, 0.034482758620689655]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9988474836726852, 0.00038417210910487895, 0.00038417210910487895, 0.00038417210910487895]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  hand_distance:
    pre: {mean: 0.2050385893393765, std: 0.03639732532498167}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m19: {weight: 1.0, bias: 0.004124783364178264, std: 0.0017263166711147682}
    postcondition:
      m19: [0.09903231639263567, 0.3192944290144739]
  hand_contact:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.9629629629629629, 0.037037037037037035]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.10898471426413893, std: 0.0051942286748891875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.02910726427255288, std: 0.0004207322642807818}
    postcondition:
      m19: [0.06478989817258496, 0.09496500181058715]
  teabag_kettle_distance:
    pre: {mean: 0.22486749867127906, std: 0.03403481954741615}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.006910251569538366, std: 0.00333391443810842}
    postcondition:
      m19: [0.11016752944201483, 0.3257469647614667]
  teabag_hand_distance:
    pre: {mean: 0.2055091856449557, std: 0.03667556227556903}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.005503112115924883, std: 0.002043245937366856}
    postcondition:
      m19: [0.10057257327904837, 0.32145202224271274]
  cup_kettle_distance:
    pre: {mean: 0.23703344877859436, std: 0.03437417130909607}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 3.272289864075795e-08, std: 0.0001}
    postcondition:
      m19: [0.13446236794098398, 0.339604595062002]
  cup_hand_distance:
    pre: {mean: 0.2456814476635244, std: 0.03542639686180484}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 9.645412062386783e-09, std: 0.0001}
    postcondition:
      m19: [0.13997058658637104, 0.3513923280315018]
  kettle_hand_distance:
    pre: {mean: 0.3241754172065833, std: 0.06218572702081275}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -4.451860176724054e-08, std: 0.0001}
    postcondition:
      m19: [0.13861622568338744, 0.5097345196925758]
