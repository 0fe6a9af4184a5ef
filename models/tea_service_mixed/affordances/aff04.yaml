format: skilligent.affordance/1
name: aff04
action: m04
actions: [m04, m05, m09]
action_prior: [0.703125, 0.15625, 0.140625]
cluster:
  pattern: -00-00000-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 62
  primitives: {m04: 44, m05: 9, m09: 8, m22: 1}
  fixed:
    m04: [cup_distance, kettle_distance, hand_distance, cup_kettle_horizontal_distance]
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, kettle_hand_distance]
    m05: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance,
      cup_hand_distance]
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
    pre: {mean: 0.42068692831262683, std: 0.11995528400935647}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m04: {weight: 1.0, bias: -0.14197231187542697, std: 0.03532056733078353}
      m05: {weight: 0.8395902522516149, bias: -0.01419163991388502, std: 0.039779497997295195}
      m09: {weight: 0.3526502722868926, bias: 0.13393232215420842, std: 0.0016902735538046332}
    postcondition:
      m04: [-0.08490318946948405, 0.6613313763040928]
      m05: [0.06477906254782956, 0.7134214537123347]
      m09: [0.19577890384318844, 0.284611078510527]
  teabag_contact:
    pre: [0.9841269841269841, 0.015873015873015872]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
      m05:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m05: 0, m09: 0}
  teabag_weight:
    pre: [0.9841269841269841, 0.015873015873015872]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
      m05:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m05: 0, m09: 0}
  cup_distance:
    pre: {mean: 0.3124978608380465, std: 0.04212907911471478}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m04: {weight: 0.3260511673300215, bias: 0.0737362315825443, std: 0.020203110857046718}
      m05: {weight: 0.0, bias: 0.1670640992787456, std: 0.001571591942086076}
      m09: {weight: 1.0, bias: -0.060456578896826915, std: 0.004169066904529957}
    postcondition:
      m04: [0.1073341073141896, 0.25232301605548235]
      m05: [0.1607943011833096, 0.17333389737418162]
      m09: [0.23096353384952445, 0.24080282548787696]
  cup_contact:
    pre: [0.9841269841269841, 0.015873015873015872]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
      m05:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m05: 0, m09: 0}
  cup_weight:
    pre: [0.9393939393939394, 0.015151515151515152, 0.015151515151515152, 0.015151515151515152, 0.015151515151515152]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m04:
      - [0.9991119005328598, 0.00022202486678507996, 0.00022202486678507996, 0.00022202486678507996, 0.00022202486678507996]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m05:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m09:
      - [0.9955752212389382, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487, 0.001106194690265487]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m04: 0, m05: 0, m09: 0}
  kettle_distance:
    pre: {mean: 0.013276600754610434, std: 0.0014956152006388443}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m04: {weight: 1.0, bias: 0.0011342690651080889, std: 0.001047446565619909}
      m05: {weight: 1.0, bias: 0.0003695775691742737, std: 0.001500828589040834}
      m09: {weight: 1.0, bias: -0.00031824632671011784, std: 0.0006798201127340255}
    postcondition:
      m04: [0.010692273717690472, 0.017466728975298496]
      m05: [0.009151312230355008, 0.01732209755480353]
      m09: [0.012927951965366913, 0.017555125316110462]
  kettle_contact:
    pre: [0.015873015873015872, 0.9841269841269841]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00022217285047767163, 0.9997778271495223]
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m09:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
    postcondition: {m04: 1, m05: 1, m09: 1}
  kettle_weight:
    pre: [0.015384615384615385, 0.13846153846153847, 0.015384615384615385, 0.8307692307692308]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m04:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.00022207417277370642, 0.00022207417277370642, 0.00022207417277370642, 0.9993337774816788]
      m05:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579, 0.9970089730807578]
      m09:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.001107419712070875, 0.9966777408637875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m04: 3, m05: 3, m09: 1}
  hand_distance:
    pre: {mean: 0.33301939368116174, std: 0.05051697720747295}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m04: {weight: 0.3641121884626089, bias: 0.09519626563271398, std: 0.03790943127152049}
      m05: {weight: 0.628504114241797, bias: 0.053926334582242975, std: 0.016300809903263668}
      m09: {weight: 0.7785593547707558, bias: 0.011463288847983623, std: 0.007793452864444833}
    postcondition:
      m04: [0.10294187773870819, 0.34600468937960527]
      m05: [0.12389957035313602, 0.3237878339706739]
      m09: [0.1597208091490437, 0.3028849574566048]
  hand_contact:
    pre: [0.9841269841269841, 0.015873015873015872]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
      m05:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m05: 0, m09: 0}
  hand_weight:
    pre: [0.9841269841269841, 0.015873015873015872]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m04:
      - [0.9997778271495223, 0.00022217285047767163]
      - [0.009900990099009901, 0.9900990099009901]
      m05:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m04: 0, m05: 0, m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.13799902681211768, std: 0.12334857252624978}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 1.0, bias: 2.0250947287078075e-05, std: 0.0001}
      m05: {weight: 1.0, bias: -8.385121564992283e-06, std: 0.0001}
      m09: {weight: 1.0, bias: -6.383840456498664e-05, std: 0.00015603415197799108}
    postcondition:
      m04: [-0.22849194658023977, 0.49780034223276626]
      m05: [-0.10550005197041454, 0.5961719778376456]
      m09: [0.01855278726431661, 0.05280649601845411]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.11645581034963738, std: 0.13807052116771845}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 1.0, bias: 1.5159827493626828e-05, std: 0.0001}
      m05: {weight: 1.0, bias: -7.282729960608737e-06, std: 0.0001}
      m09: {weight: 1.0, bias: -6.48205042116923e-07, std: 0.0001}
    postcondition:
      m04: [-0.29449052317278895, 0.5206332917060943]
      m05: [-0.16211722248793825, 0.630634832293573]
      m09: [-0.001711831915087018, 0.0069444773324730735]
  teabag_kettle_distance:
    pre: {mean: 0.41428132289544073, std: 0.12297714376097006}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.9934821295304335, bias: -0.14612019615955904, std: 0.037725878931848957}
      m05: {weight: 0.8421437345791692, bias: -0.022310755093288337, std: 0.04187717646531714}
      m09: {weight: 0.0, bias: 0.22715856927338945, std: 0.013202126078944047}
    postcondition:
      m04: [-0.1009537948741373, 0.6529363328559814]
      m05: [0.04928127720356895, 0.7080879293031577]
      m09: [0.18714407037225583, 0.2671730681745231]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.32043632260679983, std: 0.1727462294391461}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.9777610734553912, bias: -0.13033764815057583, std: 0.041909954397796476}
      m05: {weight: 0.9162719970321146, bias: -0.04357203413929109, std: 0.043067298085442775}
      m09: {weight: 0.0, bias: 0.21015141128458506, std: 0.0018067842830913254}
    postcondition:
      m04: [-0.19001470718028804, 0.628220265660496]
      m05: [-0.06396412788666778, 0.7358287013514839]
      m09: [0.2046587704138454, 0.21564405215532473]
  teabag_hand_distance:
    pre: {mean: 0.33218826798343287, std: 0.09565911948118923}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 1.0, bias: -2.732313196356715e-06, std: 0.0001}
      m05: {weight: 1.0, bias: -6.7323572101781375e-06, std: 0.0001}
      m09: {weight: 1.0, bias: 6.844751345413957e-05, std: 0.0001571128041790298}
    postcondition:
      m04: [0.04002390623262303, 0.6259358622057494]
      m05: [0.12710294506804565, 0.6585078827358882]
      m09: [0.14224834782715118, 0.3771235230077515]
  cup_kettle_distance:
    pre: {mean: 0.3051809015139283, std: 0.04433658354180742}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.3290112459342572, bias: 0.06177494110261748, std: 0.022279750399514367}
      m05: {weight: 0.0, bias: 0.15463080750121383, std: 0.00301248953975601}
      m09: {weight: 0.0, bias: 0.2227965036568767, std: 0.0004934290616482386}
    postcondition:
      m04: [0.0880410226276451, 0.24559684994560962]
      m05: [0.14549068179695207, 0.1637709332054756]
      m09: [0.22124083886758122, 0.22435216844617217]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.21071654816986649, std: 0.09218626420814618}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.0, bias: 0.10813335677750448, std: 0.019576425082783542}
      m05: {weight: 0.0, bias: 0.10331347829925037, std: 0.004140214478493082}
      m09: {weight: 0.0, bias: 0.2100726535269381, std: 0.0004534200777292066}
    postcondition:
      m04: [0.04880076634818478, 0.16746594720682417]
      m05: [0.09075824915107081, 0.11586870744742994]
      m09: [0.20863316473139434, 0.21151214232248186]
  cup_hand_distance:
    pre: {mean: 0.25238958299870595, std: 0.031866383381625216}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 1.0, bias: 7.824152080292514e-07, std: 0.0001}
      m05: {weight: 1.0, bias: 2.665489927235044e-08, std: 0.0001}
      m09: {weight: 1.0, bias: 2.0179949149871923e-06, std: 0.0001}
    postcondition:
      m04: [0.15038578725430835, 0.3579107735633919]
      m05: [0.174992569953916, 0.30592381991103446]
      m09: [0.17302704117292625, 0.3392647789925607]
  kettle_hand_distance:
    pre: {mean: 0.3313021444852688, std: 0.05173353292335301}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m04: {weight: 0.31123933318878877, bias: 0.1133021602766572, std: 0.03837687611120105}
      m05: {weight: 0.5992882187181426, bias: 0.059983576343753696, std: 0.017477820909112204}
      m09: {weight: 0.0, bias: 0.22987143874745194, std: 0.023906391179736284}
    postcondition:
      m04: [0.10265591773068951, 0.34454284251442147]
      m05: [0.12211346309093506, 0.3222519030535952]
      m09: [0.15741612997779514, 0.30232674751710875]
