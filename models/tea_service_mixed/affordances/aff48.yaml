format: skilligent.affordance/1
name: aff48
action: m12
actions: [m12, m21]
action_prior: [0.7906976744186046, 0.20930232558139536]
cluster:
  pattern: +00+00+00000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 41
  primitives: {m12: 33, m21: 8}
  fixed:
    m12: [cup_distance, kettle_distance, cup_kettle_distance, cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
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
    pre: {mean: 0.3176765960193616, std: 0.17104872720006883}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m12: {weight: 0.9708182114436285, bias: 0.03093853022399596, std: 0.004975377390233798}
      m21: {weight: 0.973456117046883, bias: 0.030345848177707958, std: 0.006328658089911216}
    postcondition:
      m12: [-0.05155518751098559, 0.8275505320852286]
      m21: [0.027822823143455425, 0.248880109874566]
  teabag_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9997059688326964, 0.0002940311673037342]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9997059688326964, 0.0002940311673037342]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.205472632519064, std: 0.05844706070184096}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m12: {weight: 1.0, bias: 0.023070763224922634, std: 0.0017112388178434773}
      m21: {weight: 1.0, bias: 0.027753147198599448, std: 0.005956158044610085}
    postcondition:
      m12: [0.2513901739565924, 0.26250386255275243]
      m21: [0.09190761945908661, 0.14021405426308292]
  cup_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9997059688326964, 0.0002940311673037342]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_weight:
    pre: [0.9333333333333333, 0.022222222222222223, 0.022222222222222223, 0.022222222222222223]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.9991184249191891, 0.00029385836027034977, 0.00029385836027034977, 0.00029385836027034977]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.05482927979777404, std: 0.07988606042777233}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m12: {weight: 1.0, bias: 0.05256771683516492, std: 0.003496342371166358}
      m21: {weight: 1.0, bias: 0.007357196723693549, std: 0.004627945753166024}
    postcondition:
      m12: [0.06352637761482759, 0.07418555059388805]
      m21: [0.15055246284023, 0.29178400856349956]
  kettle_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9997059688326964, 0.0002940311673037342]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  kettle_weight:
    pre: [0.9333333333333333, 0.022222222222222223, 0.022222222222222223, 0.022222222222222223]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.9991184249191891, 0.00029385836027034977, 0.00029385836027034977, 0.00029385836027034977]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 0, m21: 0}
  hand_distance:
    pre: {mean: 0.2733021680865402, std: 0.054137760755976636}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m12: {weight: 0.993420118796383, bias: -0.0026173796493460175, std: 0.0017263166711147682}
      m21: {weight: 1.0, bias: -0.004430599900078165, std: 0.0017263166711147682}
    postcondition:
      m12: [0.12093108242206785, 0.43754179107741986]
      m21: [0.12463429389060565, 0.3271562456884599]
  hand_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9997059688326964, 0.0002940311673037342]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  hand_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9997059688326964, 0.0002940311673037342]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.13097701945080337, std: 0.1330499491959732}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -5.401180535835646e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -7.011225854274081e-05, std: 0.0006267035369711769}
    postcondition:
      m12: [-0.26303303260667243, 0.5697682915507793]
      m21: [0.026755771729041634, 0.05029095024074594]
  teabag_kettle_distance:
    pre: {mean: 0.3373609095665193, std: 0.14654331609617552}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 2.358068858022262e-08, std: 0.0001}
      m21: {weight: 1.0, bias: -9.584092880845357e-06, std: 0.00032477582215858884}
    postcondition:
      m12: [-0.09247159048977699, 0.8180271626137068]
      m21: [0.15362196229061906, 0.31139165210991326]
  teabag_hand_distance:
    pre: {mean: 0.3200222194934463, std: 0.09756343535854502}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 5.4910155116422e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00023457321016053315, std: 0.00025468636173476487}
    postcondition:
      m12: [0.016582159332693025, 0.6429100231833925]
      m21: [0.1552659133495384, 0.4041327380370836]
  cup_kettle_distance:
    pre: {mean: 0.22724380612106565, std: 0.010555459373481405}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.7719771175502275e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 1.8279549128009942e-06, std: 0.0001}
    postcondition:
      m12: [0.22345851682141793, 0.2334489616858516]
      m21: [0.1498608907672513, 0.2946173102297903]
  cup_hand_distance:
    pre: {mean: 0.24603677410315225, std: 0.031003043288814425}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -1.2738530879641947e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -3.5065377380349982e-06, std: 0.0001}
    postcondition:
      m12: [0.1543536870663367, 0.3274549482564375]
      m21: [0.1723589144502924, 0.3620398770371229]
  kettle_hand_distance:
    pre: {mean: 0.2993797210237838, std: 0.05700847641092201}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.847078642264002e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 1.2527970459641491e-08, std: 0.0001}
    postcondition:
      m12: [0.12862673730357543, 0.4462764310532217]
      m21: [0.2090689098913669, 0.48806594778777096]
