format: skilligent.affordance/1
name: aff11
action: m12
actions: [m12, m21]
action_prior: [0.75, 0.25]
cluster:
  pattern: +00+00+00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 22
  primitives: {m12: 17, m21: 5}
  fixed:
    m12: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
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
    pre: {mean: 0.31740905686590354, std: 0.13934608022712414}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m12: {weight: 0.9529481734228586, bias: 0.03855509767980449, std: 0.0038861856009989246}
      m21: {weight: 1.0, bias: 0.055318939888769, std: 0.031123554277415706}
    postcondition:
      m12: [0.10884166628177372, 0.6823676703169069]
      m21: [0.08310522307355894, 0.2729158567868475]
  teabag_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_weight:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.19919858957194939, std: 0.06493219551675206}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m12: {weight: 1.0, bias: 0.02256346554311583, std: 0.0017112388178434773}
      m21: {weight: 1.0, bias: 0.056374607624250464, std: 0.0310019345053402}
    postcondition:
      m12: [0.24841494042798315, 0.26388123687634457]
      m21: [0.04136274965628117, 0.23595861668384777]
  cup_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_weight:
    pre: [0.8846153846153846, 0.038461538461538464, 0.038461538461538464, 0.038461538461538464]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.9983361064891845, 0.0005546311702717691, 0.0005546311702717691, 0.0005546311702717691]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.061581000267095294, std: 0.08689587148255264}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m12: {weight: 0.14084103714453494, bias: 0.06505767080486101, std: 0.003449042288497754}
      m21: {weight: 1.0, bias: 0.019039808977487322, std: 0.013611069783095368}
    postcondition:
      m12: [0.05573739164356751, 0.0787709515584295]
      m21: [0.19793714773322352, 0.2760051772551058]
  kettle_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  kettle_weight:
    pre: [0.8846153846153846, 0.038461538461538464, 0.038461538461538464, 0.038461538461538464]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.9983361064891845, 0.0005546311702717691, 0.0005546311702717691, 0.0005546311702717691]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 0, m21: 0}
  hand_distance:
    pre: {mean: 0.2725621037021268, std: 0.03984523173326586}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m12: {weight: 1.0, bias: -0.011867634351966885, std: 0.0020152042255128953}
      m21: {weight: 1.0, bias: -0.030245129632037054, std: 0.01866625775315586}
    postcondition:
      m12: [0.1639688835569269, 0.38121329347386496]
      m21: [0.09195882878249997, 0.3117781090340739]
  hand_contact:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  hand_weight:
    pre: [0.9583333333333334, 0.041666666666666664]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.9994447529150471, 0.0005552470849528039]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.12694058464576669, std: 0.09155278337224852}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -1.4913823277218842e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00015139082740670134, std: 0.0001249886027124916}
    postcondition:
      m12: [-0.11410309046909611, 0.41885264528727967]
      m21: [0.034907692540600194, 0.04570804290568073]
  teabag_kettle_distance:
    pre: {mean: 0.3400330517845547, std: 0.10364859946501563}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -9.776382618236669e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 4.202585511031698e-05, std: 0.00022055595205046705}
    postcondition:
      m12: [0.06411498417435235, 0.6723002193831821]
      m21: [0.23957654713617302, 0.24892018878070796]
  teabag_hand_distance:
    pre: {mean: 0.3598995024055996, std: 0.0787030285947736}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.1617767670596945e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -1.1690325245761191e-05, std: 0.0001700035779893689}
    postcondition:
      m12: [0.14521411346954463, 0.6134182137929223]
      m21: [0.20693162942318427, 0.38079599832119765]
  cup_kettle_distance:
    pre: {mean: 0.22746095331079275, std: 0.0031017834138921158}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -6.70740930776374e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 2.476484644964305e-07, std: 0.0001}
    postcondition:
      m12: [0.2169819597977523, 0.23750839642861588]
      m21: [0.22350240755826045, 0.23284165532070034]
  cup_hand_distance:
    pre: {mean: 0.27929872429955366, std: 0.02392600403125663}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.2465523276273114e-09, std: 0.0001}
      m21: {weight: 1.0, bias: -4.036155676345743e-08, std: 0.0001}
    postcondition:
      m12: [0.2166381526858715, 0.3481919443893843]
      m21: [0.18017810219771585, 0.357228238782817]
  kettle_hand_distance:
    pre: {mean: 0.28718497371798385, std: 0.03684636045439653}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -6.551744356176434e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 4.4565221607451025e-08, std: 0.0001}
    postcondition:
      m12: [0.1852997992237892, 0.3926098865344884]
      m21: [0.13984543685157336, 0.4224449375573618]
