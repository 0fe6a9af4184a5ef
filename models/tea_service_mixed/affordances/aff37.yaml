format: skilligent.affordance/1
name: aff37
action: m16
actions: [m16]
action_prior: [1.0]
cluster:
  pattern: 0+0000000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 21
  primitives: {m16: 21}
  fixed:
    m16: [teabag_distance, kettle_distance, hand_distance, teabag_kettle_distance, teabag_hand_distance]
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
    pre: {mean: 0.010358504133088609, std: 0.001970854989590911}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m16: {weight: 1.0, bias: -0.002299185342580832, std: 0.0015498882480697656}
    postcondition:
      m16: [0.0024000433296659978, 0.01371859425134956]
  teabag_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.04543389368468878, 0.9545661063153112]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 1}
  teabag_weight:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_distance:
    pre: {mean: 0.2826892695219297, std: 0.057993734175580604}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m16: {weight: 1.0, bias: 0.0004161135232926589, std: 0.0017112388178434773}
    postcondition:
      m16: [0.10990173977832177, 0.4563090263121228]
  cup_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  cup_weight:
    pre: [0.88, 0.04, 0.04, 0.04]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.9986382206082612, 0.000453926463912846, 0.000453926463912846, 0.000453926463912846]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 0}
  kettle_distance:
    pre: {mean: 0.5085731320412543, std: 0.051121405774699466}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m16: {weight: 1.0, bias: 0.0006015443946781726, std: 0.0011288154745483449}
    postcondition:
      m16: [0.3562517323446688, 0.6620976205271965]
  kettle_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  kettle_weight:
    pre: [0.88, 0.04, 0.04, 0.04]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m16:
      - [0.9986382206082612, 0.000453926463912846, 0.000453926463912846, 0.000453926463912846]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m16: 0}
  hand_distance:
    pre: {mean: 0.44319659922699517, std: 0.039476447653955825}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m16: {weight: 0.9942066887930489, bias: 0.0037015704893879884, std: 0.0017263166711147682}
    postcondition:
      m16: [0.3270759307292157, 0.5615852570531816]
  hand_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  hand_weight:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m16:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.2840555379939219, std: 0.05681993337808489}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.000472570108009275, std: 0.00303822927069582}
    postcondition:
      m16: [0.11070459623595347, 0.4583516199679088]
  teabag_kettle_distance:
    pre: {mean: 0.5102816328336662, std: 0.05007788200718726}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.00048177830206509134, std: 0.0030589939044140743}
    postcondition:
      m16: [0.3565645648576393, 0.6649622574138238]
  teabag_hand_distance:
    pre: {mean: 0.44756950832545794, std: 0.03897632482794327}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0004003346050335863, std: 0.002222474117159424}
    postcondition:
      m16: [0.3320060985792087, 0.5639335872817742]
  cup_kettle_distance:
    pre: {mean: 0.24088588144777776, std: 0.03170378720986561}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: -4.0465280068534613e-10, std: 0.0001}
    postcondition:
      m16: [0.1462830251758025, 0.33548873691044734]
  cup_hand_distance:
    pre: {mean: 0.2603703243201833, std: 0.03651458590936359}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m16: [0.15141236811801856, 0.36932828052234806]
  kettle_hand_distance:
    pre: {mean: 0.3259504491988719, std: 0.04689785002935007}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m16: {weight: 1.0, bias: 1.093714371186174e-08, std: 0.0001}
    postcondition:
      m16: [0.18600948180829466, 0.4658914384637364]
