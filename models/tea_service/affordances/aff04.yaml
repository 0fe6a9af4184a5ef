format: skilligent.affordance/1
name: aff04
action: m04
actions: [m03, m04]
action_prior: [0.16393442622950818, 0.8360655737704918]
cluster:
  pattern: 000-00-00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 60
  primitives: {m04: 50, m03: 9, m26: 1}
  fixed:
    m04: [teabag_distance, cup_distance, teabag_cup_distance]
    m03: [teabag_distance, kettle_distance, teabag_kettle_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
    pre: {mean: 0.010928647489428091, std: 0.0027065607250764913}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m03: {weight: 1.0, bias: 0.0067906226270244, std: 0.002241168301703248}
      m04: {weight: 1.0, bias: 0.001901725044322484, std: 0.002241168301703248}
    postcondition:
      m03: [0.0077670018178832324, 0.02152390197367348]
      m04: [0.005995335229030612, 0.020771984397913223]
  teabag_contact:
    pre: [0.01639344262295082, 0.9836065573770492]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
    postcondition: {m03: 1, m04: 1}
  teabag_weight:
    pre: [0.01639344262295082, 0.9836065573770492]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
    postcondition: {m03: 1, m04: 1}
  cup_distance:
    pre: {mean: 0.2754108558388148, std: 0.05567964511751881}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m03: {weight: 1.0, bias: -0.08535328299353624, std: 0.022381664652894134}
      m04: {weight: 0.00563984924115082, bias: 0.08463328233350666, std: 0.0051962267478097976}
    postcondition:
      m03: [0.1354695804302197, 0.2994974202189091]
      m04: [0.0686033113158949, 0.10371412064907135]
  cup_contact:
    pre: [0.9836065573770492, 0.01639344262295082]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m04: 0}
  cup_weight:
    pre: [0.967741935483871, 0.016129032258064516, 0.016129032258064516]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0009980039920159682, 0.0009980039920159682]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m04:
      - [0.999607996863975, 0.00019600156801254413, 0.00019600156801254413]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m03: 0, m04: 0}
  kettle_distance:
    pre: {mean: 0.5038307864272527, std: 0.05717073412372953}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m03: {weight: 0.0, bias: 0.4836125164009718, std: 0.015632927605590364}
      m04: {weight: 0.1567140828906625, bias: 0.1782750725112477, std: 0.0432441033624434}
    postcondition:
      m03: [0.4364228789186526, 0.530802153883291]
      m04: [0.12373059789058113, 0.385620390931251]
  kettle_contact:
    pre: [0.9836065573770492, 0.01639344262295082]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m04: 0}
  kettle_weight:
    pre: [0.9523809523809523, 0.015873015873015872, 0.015873015873015872, 0.015873015873015872]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m04:
      - [0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m04: 0}
  hand_distance:
    pre: {mean: 0.3863096346209099, std: 0.061280990558161656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m03: {weight: 1.0, bias: -0.13190235389200786, std: 0.020237265535156573}
      m04: {weight: 0.15649269801178967, bias: 0.15846021251108858, std: 0.03253246297807738}
    postcondition:
      m03: [0.1393409468210625, 0.4727057882882717]
      m04: [0.1159800647029078, 0.3189417196510762]
  hand_contact:
    pre: [0.9836065573770492, 0.01639344262295082]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m04: 0}
  hand_weight:
    pre: [0.9836065573770492, 0.01639344262295082]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m04:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m04: 0}
  teabag_cup_distance:
    pre: {mean: 0.27772696677186637, std: 0.05404246204723931}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0785867779998572, std: 0.023445174981100412}
      m04: {weight: 0.0, bias: 0.07961075614709166, std: 0.005463350757452272}
    postcondition:
      m03: [0.14131637389537632, 0.3081352741423317]
      m04: [0.06330295241395643, 0.09591855988022689]
  teabag_kettle_distance:
    pre: {mean: 0.5083191859471048, std: 0.055403283929202345}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.0, bias: 0.4953471994667989, std: 0.015194586811243038}
      m04: {weight: 0.2173258481361178, bias: 0.1367228971929216, std: 0.043029677027896236}
    postcondition:
      m03: [0.4500054112143322, 0.5406889877192657]
      m04: [0.11225695968583285, 0.375334431492102]
  teabag_hand_distance:
    pre: {mean: 0.39152473213110345, std: 0.060328857688054044}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.12483367550461298, std: 0.02211272336219283}
      m04: {weight: 0.142984894908358, bias: 0.16438474722403712, std: 0.03249238191361594}
    postcondition:
      m03: [0.14659003488619646, 0.4848844853156691]
      m04: [0.11886069214428917, 0.3193484158095618]
  cup_kettle_distance:
    pre: {mean: 0.27183991829600834, std: 0.04605389336340027}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 6.649150816359947e-09, std: 0.0001}
      m04: {weight: 1.0, bias: 5.207760251924043e-08, std: 0.0001}
    postcondition:
      m03: [0.2624159627705595, 0.3881598670684288]
      m04: [0.13495798798443437, 0.38948067637202677]
  cup_hand_distance:
    pre: {mean: 0.24926419606300765, std: 0.03365325537907573}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0, std: 0.0001}
      m04: {weight: 1.0, bias: 1.1005042551692767e-08, std: 0.0001}
    postcondition:
      m03: [0.18724034409766038, 0.24738110767698596]
      m04: [0.15592818027058059, 0.3541034831287662]
  kettle_hand_distance:
    pre: {mean: 0.36221816794227196, std: 0.037242334185989615}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.9482680937679376e-08, std: 0.0001}
      m04: {weight: 1.0, bias: -3.2615453049444906e-08, std: 0.0001}
    postcondition:
      m03: [0.28812307721790087, 0.5006576646563019]
      m04: [0.2526150498011435, 0.4602392347881206]
