format: skilligent.affordance/1
name: aff29
action: m17
actions: [m17]
action_prior: [1.0]
cluster:
  pattern: 00++00-00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 19
  primitives: {m17: 19}
  fixed:
    m17: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_hand_distance]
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
    pre: {mean: 0.008047551720037167, std: 0.0015498882480697656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m17: {weight: 1.0, bias: 0.0012611079226729507, std: 0.0015498882480697656}
    postcondition:
      m17: [0.0019333851343537219, 0.016683934151066507]
  teabag_contact:
    pre: [0.047619047619047616, 0.9523809523809523]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0004997501249375312, 0.9995002498750624]
    postcondition: {m17: 1}
  teabag_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.04997501249375313, 0.9500249875062469]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1}
  cup_distance:
    pre: {mean: 0.2635225149330671, std: 0.055599913991366864}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m17: {weight: 0.9816087985668274, bias: 0.015237366479560375, std: 0.0024700476442340302}
    postcondition:
      m17: [0.11073092243252927, 0.43709584908410526]
  cup_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  cup_weight:
    pre: [0.8695652173913043, 0.043478260869565216, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9985022466300547, 0.0004992511233150274, 0.0004992511233150274, 0.0004992511233150274]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0}
  kettle_distance:
    pre: {mean: 0.5042246290312641, std: 0.06762816020284722}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m17: {weight: 1.0, bias: -0.014014010030155318, std: 0.0011288154745483449}
    postcondition:
      m17: [0.28660290343036193, 0.6938183345718556]
  kettle_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  kettle_weight:
    pre: [0.8695652173913043, 0.043478260869565216, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9985022466300547, 0.0004992511233150274, 0.0004992511233150274, 0.0004992511233150274]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0}
  hand_distance:
    pre: {mean: 0.4255019492903176, std: 0.043498898480490066}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m17: {weight: 1.0, bias: -0.04417721485372434, std: 0.00822964819739597}
    postcondition:
      m17: [0.23049765431114544, 0.532151814562041]
  hand_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  hand_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995002498750624, 0.0004997501249375312]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.2656175876170157, std: 0.05603864133937913}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.008626088693748276, std: 0.005830273846662874}
    postcondition:
      m17: [0.11296789581603117, 0.435519456805497]
  teabag_kettle_distance:
    pre: {mean: 0.5064781415727875, std: 0.06790017939359026}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.013775519440624573, std: 0.0041507107748805245}
    postcondition:
      m17: [0.2919371957627881, 0.6934680485015378]
  teabag_hand_distance:
    pre: {mean: 0.4296998539453643, std: 0.043345827281868005}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.04467066397637085, std: 0.008079145331291592}
    postcondition:
      m17: [0.23553204219716375, 0.5345263377408233]
  cup_kettle_distance:
    pre: {mean: 0.2534527616536652, std: 0.0391422078704038}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 1.7889673587541472e-09, std: 0.0001}
    postcondition:
      m17: [0.13665413478482635, 0.37025139210043867]
  cup_hand_distance:
    pre: {mean: 0.25718602736213275, std: 0.035708302702735756}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m17: [0.15063396737380647, 0.36373808735045904]
  kettle_hand_distance:
    pre: {mean: 0.33248814744904814, std: 0.042916307358855}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 1.1792391236013119e-08, std: 0.0001}
    postcondition:
      m17: [0.20442785298132796, 0.46054846550155093]
