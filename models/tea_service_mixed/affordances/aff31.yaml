format: skilligent.affordance/1
name: aff31
action: m19
actions: [m19]
action_prior: [1.0]
cluster:
  pattern: 000-00000+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 5
  primitives: {m19: 5}
  fixed:
    m19: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.014835839263844106, std: 0.0015498882480697656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m19: {weight: 1.0, bias: -0.0017952608451197755, std: 0.0015498882480697656}
    postcondition:
      m19: [0.007020252880357634, 0.019060903957091025]
  teabag_contact:
    pre: [0.14285714285714285, 0.8571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m19: 1}
  teabag_weight:
    pre: [0.14285714285714285, 0.8571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m19: 1}
  cup_distance:
    pre: {mean: 0.1074842596925822, std: 0.0041880076743091065}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m19: {weight: 1.0, bias: -0.02702520935973829, std: 0.002533132442074223}
    postcondition:
      m19: [0.07265744146855548, 0.08826065919713237]
  cup_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  cup_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  kettle_distance:
    pre: {mean: 0.24265767597695292, std: 0.02205128853243894}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m19: {weight: 0.9981164843162518, bias: -0.0032849161256468806, std: 0.0011288154745483449}
    postcondition:
      m19: [0.17309604066856787, 0.30473537995707534]
  kettle_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  kettle_weight:
    pre: [0.6666666666666666, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m19:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m19: 0}
  hand_distance:
    pre: {mean: 0.23213812783335222, std: 0.021304987866800566}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m19: {weight: 0.977339559156512, bias: 0.014272601206687597, std: 0.0017263166711147682}
    postcondition:
      m19: [0.17876235853271377, 0.3035383949207945]
  hand_contact:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  hand_weight:
    pre: [0.8571428571428571, 0.14285714285714285]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m19:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.10093706099373397, std: 0.003998285011560417}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.027025462098048524, std: 0.0028412715278819224}
    postcondition:
      m19: [0.06748687590092876, 0.08033632189044214]
  teabag_kettle_distance:
    pre: {mean: 0.22900498660635335, std: 0.02216898278106515}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -0.0009516566714482422, std: 0.002078454268711677}
    postcondition:
      m19: [0.16629034746634022, 0.2898163124034701]
  teabag_hand_distance:
    pre: {mean: 0.23303381452128327, std: 0.0205086569323711}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 0.009921672332175353, std: 0.0011745985898669977}
    postcondition:
      m19: [0.18372473559135455, 0.30218623811556267]
  cup_kettle_distance:
    pre: {mean: 0.24733829312837918, std: 0.01997311260863292}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 4.5151725591718875e-08, std: 0.0001}
    postcondition:
      m19: [0.1877388689030986, 0.306937807657111]
  cup_hand_distance:
    pre: {mean: 0.2810598643878342, std: 0.017677645262228488}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: 1.6061117114052336e-08, std: 0.0001}
    postcondition:
      m19: [0.22830990253133354, 0.33380985836656896]
  kettle_hand_distance:
    pre: {mean: 0.3313324610460358, std: 0.017652167246776825}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m19: {weight: 1.0, bias: -8.390188073192917e-08, std: 0.0001}
    postcondition:
      m19: [0.2786587441927893, 0.38400601009552077]
