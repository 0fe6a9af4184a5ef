format: skilligent.affordance/1
name: aff38
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 000+00+00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 21
  primitives: {m26: 21}
  fixed:
    m26: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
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
    pre: {mean: 0.03604708463098599, std: 0.010950205027960559}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m26: {weight: 0.9895083973614527, bias: 0.0022524413277753828, std: 0.0015498882480697656}
    postcondition:
      m26: [0.005131791008702057, 0.0707108775323679]
  teabag_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.0017563835435408643, std: 0.0017112388178434773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m26: {weight: 1.0, bias: 0.010873837269983973, std: 0.0017112388178434773}
    postcondition:
      m26: [0.006636686087465213, 0.018623755539584466]
  cup_contact:
    pre: [0.043478260869565216, 0.9565217391304348]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00045433893684688776, 0.999545661063153]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.04, 0.04, 0.88, 0.04]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00045392646391284613, 0.00045392646391284613, 0.9986382206082615, 0.00045392646391284613]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.22535857465210563, std: 0.003138290234005026}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m26: {weight: 1.0, bias: 0.09852274630967595, std: 0.04267946162525379}
    postcondition:
      m26: [0.19427034707624752, 0.4534922948473156]
  kettle_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.88, 0.04, 0.04, 0.04]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.9986382206082612, 0.000453926463912846, 0.000453926463912846, 0.000453926463912846]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.25431461966952085, std: 0.032878038999752494}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m26: {weight: 0.0, bias: 0.12601545492212682, std: 0.0017263166711147682}
    postcondition:
      m26: [0.12027095840722984, 0.1317599514370238]
  hand_contact:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.9565217391304348, 0.043478260869565216]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.999545661063153, 0.00045433893684688776]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.035304980539894795, std: 0.009985435490316424}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: -0.00041181512194083406, std: 0.0012103171392150009}
    postcondition:
      m26: [0.002509664891173026, 0.06727666594473491]
  teabag_kettle_distance:
    pre: {mean: 0.23558623764507192, std: 0.00923857001741221}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.30252458292404255, std: 0.05327182860247358}
    postcondition:
      m26: [0.14356377015354704, 0.46148539569453806]
  teabag_hand_distance:
    pre: {mean: 0.2721671923671587, std: 0.03399539147295864}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.09606704850672491, std: 0.02175138273294134}
    postcondition:
      m26: [0.031160728133138152, 0.16097336888031166]
  cup_kettle_distance:
    pre: {mean: 0.2251490566099793, std: 0.0034312387228686283}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.09460269216277095, std: 0.046143518575860354}
    postcondition:
      m26: [0.18026038455450352, 0.45924311299099696]
  cup_hand_distance:
    pre: {mean: 0.25503702857004307, std: 0.03310373307890613}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.12531704249558148, std: 0.0008403580313994994}
    postcondition:
      m26: [0.12277419949620365, 0.1278598854949593]
  kettle_hand_distance:
    pre: {mean: 0.26826064974687397, std: 0.04916655753566025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 5.355075053366177e-08, std: 0.0001}
    postcondition:
      m26: [0.12155008208630583, 0.41497132450894314]
