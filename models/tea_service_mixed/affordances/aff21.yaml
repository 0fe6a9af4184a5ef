format: skilligent.affordance/1
name: aff21
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 000000+00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 28
  primitives: {m26: 26, m23: 2}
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
    pre: {mean: 0.04056911904161991, std: 0.012160579567772932}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m26: {weight: 0.960080968535869, bias: 0.0018070471256322715, std: 0.0015498882480697656}
    postcondition:
      m26: [0.005567003028414105, 0.07594636942710126]
  teabag_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.004201684167527776, std: 0.009310792689352202}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m26: {weight: 0.8904677367935541, bias: 0.0027977096561883383, std: 0.00171248291951048}
    postcondition:
      m26: [-0.019734685570682566, 0.03281303326581878]
  cup_contact:
    pre: [0.03571428571428571, 0.9642857142857143]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0003702332469455757, 0.9996297667530544]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.03333333333333333, 0.03333333333333333, 0.8, 0.13333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.00041614648356221387, 0.00041614648356221387, 0.9987515605493134, 0.00041614648356221387]
      - [0.0024813895781637717, 0.0024813895781637717, 0.0024813895781637717, 0.9925558312655086]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.22585517890199672, std: 0.002793936344707861}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m26: {weight: 1.0, bias: 0.12403647503757279, std: 0.03823945899351957}
    postcondition:
      m26: [0.23568035991552438, 0.4641029479636143]
  kettle_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.9, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.9988901220865704, 0.00036995930447650754, 0.00036995930447650754, 0.00036995930447650754]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.2415846273256346, std: 0.036692848889227296}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m26: {weight: 0.0, bias: 0.11953014463211936, std: 0.01863942249748975}
    postcondition:
      m26: [0.06343605676755429, 0.17562423249668443]
  hand_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9996297667530544, 0.0003702332469455757]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.037847843871355306, std: 0.007825012686157021}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 7.20503542193693e-05, std: 0.00035190027653016296}
    postcondition:
      m26: [0.01506989118312757, 0.060769897268021775]
  teabag_kettle_distance:
    pre: {mean: 0.2396555800842564, std: 0.008486068185628907}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.3298236472585684, std: 0.038270958521372626}
    postcondition:
      m26: [0.21562439917381515, 0.4440228953433216]
  teabag_hand_distance:
    pre: {mean: 0.2656654516835265, std: 0.039750412790933214}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.08481396427366027, std: 0.028806018419931266}
    postcondition:
      m26: [-0.0011426711235993925, 0.17077059967091993]
  cup_kettle_distance:
    pre: {mean: 0.22767706318905628, std: 0.006274362376670662}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.16767262835725238, bias: 0.30970361126109036, std: 0.037563893659942726}
    postcondition:
      m26: [0.235745452683947, 0.4600121930413724]
  cup_hand_distance:
    pre: {mean: 0.24377607666757894, std: 0.03528080097475417}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.11757096266003836, std: 0.018964768076781865}
    postcondition:
      m26: [0.06097954799863214, 0.17416237732144457]
  kettle_hand_distance:
    pre: {mean: 0.3000011022530917, std: 0.04049227232932952}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 4.225236824840516e-08, std: 0.0001}
    postcondition:
      m26: [0.1791740217231768, 0.4208282672877431]
