format: skilligent.affordance/1
name: aff33
action: m03
actions: [m03, m21]
action_prior: [0.6, 0.4]
cluster:
  pattern: +00+00000-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 13
  primitives: {m03: 8, m21: 5}
  fixed:
    m03: [teabag_distance, cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, cup_hand_distance]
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
    pre: {mean: 0.3126390715465784, std: 0.18297986458336937}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m03: {weight: 0.8648074099460973, bias: 0.10766657317638453, std: 0.003054634278280362}
      m21: {weight: 0.5867476526025974, bias: 0.08273301680225224, std: 0.0022413870366922014}
    postcondition:
      m03: [0.3212353542912535, 0.6640893916500789]
      m21: [0.0754555670604485, 0.20803128027308931]
  teabag_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  teabag_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.19773873308410966, std: 0.09209962533882672}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m03: {weight: 0.7536834280351414, bias: 0.12212471655841345, std: 0.004155759170694348}
      m21: {weight: 1.0, bias: 0.04147553075013736, std: 0.01538993259384112}
    postcondition:
      m03: [0.2815968935257006, 0.3650247966752598]
      m21: [0.0808031850362312, 0.17619031398900653]
  cup_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  cup_weight:
    pre: [0.8235294117647058, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.09519477376313937, std: 0.11031865865233483}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m03: {weight: 1.0, bias: 0.0006800019452901011, std: 0.0011288154745483449}
      m21: {weight: 1.0, bias: 0.0005643461021741403, std: 0.003681655951676094}
    postcondition:
      m03: [0.0077485151425484575, 0.016732627360330238]
      m21: [0.19034537682358268, 0.2688023171694127]
  kettle_contact:
    pre: [0.4, 0.6]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m21: 0}
  kettle_weight:
    pre: [0.35294117647058826, 0.058823529411764705, 0.058823529411764705, 0.5294117647058824]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.001107419712070875, 0.001107419712070875, 0.001107419712070875, 0.9966777408637875]
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 3, m21: 0}
  hand_distance:
    pre: {mean: 0.28260642844100714, std: 0.058991729765906414}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m03: {weight: 1.0, bias: -0.015159823334837647, std: 0.0017263166711147682}
      m21: {weight: 1.0, bias: -0.012024725531087998, std: 0.0027344941503511474}
    postcondition:
      m03: [0.2252988734202466, 0.39206189248160483]
      m21: [0.14419319540781855, 0.2650221213087998]
  hand_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  hand_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.1299942012984205, std: 0.08974063520533124}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -8.792310772627772e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00023185274434693454, std: 0.0007484368243388767}
    postcondition:
      m03: [0.009389474742638015, 0.3675931637478446]
      m21: [0.014803377464883988, 0.057502406818963916]
  teabag_kettle_distance:
    pre: {mean: 0.3660451568311569, std: 0.11343424473570028}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.04494569093246286, std: 0.009424706783808887}
      m21: {weight: 1.0, bias: -8.887790620947799e-05, std: 0.0001}
    postcondition:
      m03: [0.3111875659531622, 0.663189667382733]
      m21: [0.17353524990293234, 0.3145444474531137]
  teabag_hand_distance:
    pre: {mean: 0.3645204866523041, std: 0.09668691736860242}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -4.260843489312105e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.0002723127848102191, std: 0.00046505870776018197}
    postcondition:
      m03: [0.23788654381537444, 0.6126640054782692]
      m21: [0.1356210716894121, 0.3984463197639533]
  cup_kettle_distance:
    pre: {mean: 0.2543305856025342, std: 0.01975561573185293}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.0, bias: 0.31649908513205727, std: 0.013249993958862586}
      m21: {weight: 1.0, bias: 4.521393941742113e-06, std: 0.0001}
    postcondition:
      m03: [0.2769595684865872, 0.35603860177752733]
      m21: [0.20090469075143202, 0.2768119546918574]
  cup_hand_distance:
    pre: {mean: 0.27997472229963755, std: 0.02732496613469019}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -4.7901686922591225e-09, std: 0.0001}
      m21: {weight: 1.0, bias: -4.249967216901629e-06, std: 0.0001}
    postcondition:
      m03: [0.2348685143987211, 0.3539002956161153]
      m21: [0.1926177766276002, 0.3212121680438032]
  kettle_hand_distance:
    pre: {mean: 0.3282092239952512, std: 0.043509384543187264}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.01942258530147111, std: 0.0027496533872251954}
      m21: {weight: 1.0, bias: 4.382404532599082e-08, std: 0.0001}
    postcondition:
      m03: [0.22350272914587746, 0.3925125885561266]
      m21: [0.1297893923809605, 0.5291218787545224]
