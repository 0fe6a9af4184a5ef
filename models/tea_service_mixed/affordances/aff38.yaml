format: skilligent.affordance/1
name: aff38
action: m26
actions: [m26]
action_prior: [1.0]
cluster:
  pattern: 000000+00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 19
  primitives: {m26: 18, m23: 1}
  fixed:
    m26: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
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
    pre: {mean: 0.04226705684402798, std: 0.011866425561387388}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m26: {weight: 0.9564944494219725, bias: 0.0019721599198188767, std: 0.0016902735538046332}
    postcondition:
      m26: [0.007574513966296666, 0.07722621640277258]
  teabag_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_weight:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  cup_distance:
    pre: {mean: 0.005390982159282825, std: 0.011535410859697594}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m26: {weight: 0.9057422722527136, bias: 0.002311396224180832, std: 0.001571591942086076}
    postcondition:
      m26: [-0.025493747593149613, 0.039882220902756615]
  cup_contact:
    pre: [0.05, 0.95]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0005260389268805891, 0.9994739610731194]
    postcondition: {m26: 1}
  cup_weight:
    pre: [0.043478260869565216, 0.043478260869565216, 0.782608695652174, 0.08695652173913043, 0.043478260869565216]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0005543237250554323, 0.0005543237250554323, 0.9977827050997781, 0.0005543237250554323, 0.0005543237250554323]
      - [0.004901960784313726, 0.004901960784313726, 0.004901960784313726, 0.9803921568627453, 0.004901960784313726]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m26: 2}
  kettle_distance:
    pre: {mean: 0.2252849451114083, std: 0.004569114008903253}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m26: {weight: 0.33371706532760853, bias: 0.26468581021037446, std: 0.03738341145746825}
    postcondition:
      m26: [0.22643622717874795, 0.45329825473214197]
  kettle_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  kettle_weight:
    pre: [0.8636363636363636, 0.045454545454545456, 0.045454545454545456, 0.045454545454545456]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m26:
      - [0.9984235417761427, 0.0005254860746190225, 0.0005254860746190225, 0.0005254860746190225]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m26: 0}
  hand_distance:
    pre: {mean: 0.23477474519687414, std: 0.036608728533057674}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m26: {weight: 0.0, bias: 0.1200208514910842, std: 0.018742001388824984}
    postcondition:
      m26: [0.06278925273965781, 0.17725245024251057]
  hand_contact:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  hand_weight:
    pre: [0.95, 0.05]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m26:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.038634772970128635, std: 0.005979713249088506}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.00015053225824918255, std: 0.00035556627825713416}
    postcondition:
      m26: [0.021047500765916757, 0.056523109690838874]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.003349863296309918, std: 0.004414400125230963}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.00023720835258941354, std: 0.0007706045639973324}
    postcondition:
      m26: [-0.010281814289979312, 0.017455957587777977]
  teabag_kettle_distance:
    pre: {mean: 0.2378814109222722, std: 0.009299758857109737}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.3172208284649376, std: 0.03547302050563344}
    postcondition:
      m26: [0.20971049414435916, 0.42473116278551604]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.21762510112143713, std: 0.008381969991633447}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.2731330007312253, std: 0.04007856334212045}
    postcondition:
      m26: [0.15166456457759475, 0.3946014368848559]
  teabag_hand_distance:
    pre: {mean: 0.2602671737277668, std: 0.038006246696895486}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.0823033252920706, std: 0.023230134593922872}
    postcondition:
      m26: [0.011897537078882886, 0.15270911350525831]
  cup_kettle_distance:
    pre: {mean: 0.2249094208015874, std: 0.008910305364175319}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.11199353058872268, std: 0.03412186053095859}
    postcondition:
      m26: [0.22534863032120447, 0.4484572724594157]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2171431227957418, std: 0.009033878432206757}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 0.05611621244511776, std: 0.03937516017539444}
    postcondition:
      m26: [0.1475917526818028, 0.3989269177999163]
  cup_hand_distance:
    pre: {mean: 0.23672887191538225, std: 0.034927199764357514}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 0.0, bias: 0.11776462251536593, std: 0.018238542985057248}
    postcondition:
      m26: [0.062486690476993276, 0.17304255455373857]
  kettle_hand_distance:
    pre: {mean: 0.28951262274146905, std: 0.04107386511901298}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m26: {weight: 1.0, bias: 6.511716422093657e-08, std: 0.0001}
    postcondition:
      m26: [0.16502813215980666, 0.41399724355745976]
