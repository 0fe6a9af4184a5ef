format: skilligent.affordance/1
name: aff24
action: m29
actions: [m21, m29, m34]
action_prior: [0.09836065573770492, 0.7868852459016393, 0.11475409836065574]
cluster:
  pattern: +00+00+00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 58
  primitives: {m29: 47, m34: 6, m21: 5}
  fixed:
    m29: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m34: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.049424891495651616, std: 0.02514267405234748}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m21: {weight: 1.0, bias: 0.05658842194513332, std: 0.023123271397852183}
      m29: {weight: 1.0, bias: 0.03464520249965173, std: 0.00826992864793033}
      m34: {weight: 1.0, bias: 0.019245764105623286, std: 0.009067801371787775}
    postcondition:
      m21: [-0.0075441605870516515, 0.3212180208809064]
      m29: [0.013174547778781298, 0.1402361842804363]
      m34: [-0.0059138985639020925, 0.17392992005209618]
  teabag_contact:
    pre: [0.9833333333333333, 0.016666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997917100604041, 0.00020828993959591752]
      - [0.009900990099009901, 0.9900990099009901]
      m34:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0, m34: 0}
  teabag_weight:
    pre: [0.9833333333333333, 0.016666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997917100604041, 0.00020828993959591752]
      - [0.009900990099009901, 0.9900990099009901]
      m34:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0, m34: 0}
  cup_distance:
    pre: {mean: 0.017731687651895544, std: 0.024379260452059688}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m21: {weight: 1.0, bias: 0.05681411670827084, std: 0.02414532096245239}
      m29: {weight: 1.0, bias: 0.03755102568984677, std: 0.005155530659722399}
      m34: {weight: 0.9326951060763373, bias: 0.020024864886789725, std: 0.007047710971904738}
    postcondition:
      m21: [0.05191748225313103, 0.23880369422593206]
      m29: [0.02766510474277279, 0.0630020880083153]
      m34: [-0.0029794054558777844, 0.1114033669151048]
  cup_contact:
    pre: [0.9833333333333333, 0.016666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997917100604041, 0.00020828993959591752]
      - [0.009900990099009901, 0.9900990099009901]
      m34:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0, m34: 0}
  cup_weight:
    pre: [0.9365079365079365, 0.015873015873015872, 0.015873015873015872, 0.015873015873015872, 0.015873015873015872]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m21:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m29:
      - [0.9991673605328895, 0.0002081598667776853, 0.0002081598667776853, 0.0002081598667776853, 0.0002081598667776853]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m34:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m21: 0, m29: 0, m34: 0}
  kettle_distance:
    pre: {mean: 0.30630223880316715, std: 0.05161184459080773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m21: {weight: 1.0, bias: 0.027913885876932814, std: 0.017154498274721184}
      m29: {weight: 0.9519504216249338, bias: 0.034467697188007115, std: 0.0034177562191471497}
      m34: {weight: 0.9183088907934533, bias: 0.04047573761300943, std: 0.004975837199756831}
    postcondition:
      m21: [0.189609628802921, 0.3095713704046572]
      m29: [0.19957545905060423, 0.45556558184008833]
      m34: [0.2796864513463325, 0.47040018166201014]
  kettle_contact:
    pre: [0.9833333333333333, 0.016666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997917100604041, 0.00020828993959591752]
      - [0.009900990099009901, 0.9900990099009901]
      m34:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0, m34: 0}
  kettle_weight:
    pre: [0.9516129032258065, 0.016129032258064516, 0.016129032258064516, 0.016129032258064516]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m21:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m29:
      - [0.999375390381012, 0.0002082032063293775, 0.0002082032063293775, 0.0002082032063293775]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m34:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m21: 0, m29: 0, m34: 0}
  hand_distance:
    pre: {mean: 0.08353573539106406, std: 0.04500216712871121}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m21: {weight: 1.0, bias: 0.0198248969984826, std: 0.0020845744177394247}
      m29: {weight: 1.0, bias: 0.03757580975574185, std: 0.00513639152617833}
      m34: {weight: 0.0, bias: 0.11013702152929478, std: 0.008051454378793123}
    postcondition:
      m21: [0.1170417851710307, 0.3682042242847959]
      m29: [0.08793581040171707, 0.12307540416228076]
      m34: [0.08475148145300168, 0.13552256160558787]
  hand_contact:
    pre: [0.9833333333333333, 0.016666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997917100604041, 0.00020828993959591752]
      - [0.009900990099009901, 0.9900990099009901]
      m34:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0, m34: 0}
  hand_weight:
    pre: [0.9833333333333333, 0.016666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m21:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m29:
      - [0.9997917100604041, 0.00020828993959591752]
      - [0.009900990099009901, 0.9900990099009901]
      m34:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m21: 0, m29: 0, m34: 0}
  teabag_cup_distance:
    pre: {mean: 0.03665695123077263, std: 0.008423501170801316}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 0.00030319237334571966, std: 0.0006524362201635915}
      m29: {weight: 1.0, bias: -0.00011114274260511834, std: 0.0003995169607168923}
      m34: {weight: 1.0, bias: -1.6146634173894402e-05, std: 0.0001}
    postcondition:
      m21: [0.02283223853307949, 0.051060399427172984]
      m29: [0.009773069385410418, 0.0632382259932055]
      m34: [0.005672930613236489, 0.06826090546874758]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.002667732913596105, std: 0.0012526130342605623}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 2.2647676253830873e-05, std: 0.0001}
      m29: {weight: 1.0, bias: 7.878374511550506e-05, std: 0.00019087096755363776}
      m34: {weight: 1.0, bias: 6.537582056049842e-06, std: 0.0001}
    postcondition:
      m21: [-0.0012614890005871388, 0.0049816471664327075]
      m29: [-0.0008092619451047201, 0.00629788551159843]
      m34: [0.00012713769619209078, 0.0066397821889386515]
  teabag_kettle_distance:
    pre: {mean: 0.29147627033548074, std: 0.04676456025113173}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -0.00011365733064078732, std: 0.00029229151816232546}
      m29: {weight: 1.0, bias: -1.5104158014082733e-05, std: 0.00027013575185364305}
      m34: {weight: 1.0, bias: -5.80781224090073e-06, std: 0.0001}
    postcondition:
      m21: [0.19359095840353796, 0.27584490413212565]
      m29: [0.15625112819231204, 0.4285114805695658]
      m34: [0.23262914067834878, 0.4303040887420784]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.26957274478906124, std: 0.04714833851706381}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -4.945721719047391e-05, std: 0.00019274064111809535}
      m29: {weight: 1.0, bias: 7.4434600317290255e-06, std: 0.0003025723907257153}
      m34: {weight: 1.0, bias: -1.0361694342866008e-06, std: 0.0001}
    postcondition:
      m21: [0.20951567836524626, 0.22937612546197816]
      m29: [0.129260018410614, 0.41083902320250865]
      m34: [0.20140162912520065, 0.41385122081081405]
  teabag_hand_distance:
    pre: {mean: 0.05061526048911303, std: 0.07178056503765583}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -0.00025896380531365004, std: 0.0004881635819373851}
      m29: {weight: 1.0, bias: -2.9327328219011014e-05, std: 0.0004377304211351293}
      m34: {weight: 1.0, bias: -6.833146803074397e-06, std: 0.0001}
    postcondition:
      m21: [0.1111773105215689, 0.4260077411855939]
      m29: [-0.032206247373150254, 0.09139179074093824]
      m34: [-0.03731664033245003, 0.10369930954043349]
  cup_kettle_distance:
    pre: {mean: 0.30179916759795095, std: 0.048124432807833475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -3.480179986343756e-05, std: 0.0001}
      m29: {weight: 1.0, bias: 3.191961899013066e-06, std: 0.0001}
      m34: {weight: 1.0, bias: 4.467947672485521e-06, std: 0.0001}
    postcondition:
      m21: [0.22011678130571916, 0.23625892854924618]
      m29: [0.16985001911661476, 0.4389193846599272]
      m34: [0.25901438631304413, 0.4267637064172806]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.26900439717406943, std: 0.04719722084848067}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -3.396685096665464e-05, std: 0.0001}
      m29: {weight: 1.0, bias: -4.316325794402756e-06, std: 0.0001}
      m34: {weight: 1.0, bias: 1.095166067740146e-06, std: 0.0001}
    postcondition:
      m21: [0.2103150050330044, 0.22715142190108104]
      m29: [0.12871218485240285, 0.41047266405498617]
      m34: [0.19616721781281193, 0.4162924118093229]
  cup_hand_distance:
    pre: {mean: 0.07786607332369039, std: 0.057846739447353544}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: -2.940457859448853e-05, std: 0.0001}
      m29: {weight: 1.0, bias: 1.554525373143931e-05, std: 0.0001}
      m34: {weight: 1.0, bias: 1.5082731966632734e-05, std: 0.0001}
    postcondition:
      m21: [0.1358144791716795, 0.38631424520652285]
      m29: [0.05976540357972525, 0.06086777423724141]
      m34: [0.04558587244994459, 0.07998241540139736]
  kettle_hand_distance:
    pre: {mean: 0.29096274115772086, std: 0.04646318726285929}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m21: {weight: 1.0, bias: 5.929665092274661e-08, std: 0.0001}
      m29: {weight: 1.0, bias: 4.128529809392981e-09, std: 0.0001}
      m34: {weight: 1.0, bias: -8.832560793869959e-10, std: 0.0001}
    postcondition:
      m21: [0.1651998846872234, 0.42098784695159014]
      m29: [0.14475690183385032, 0.42654779194781595]
      m34: [0.2288858235330813, 0.4326841229356643]
