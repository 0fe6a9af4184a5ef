format: skilligent.affordance/1
name: aff06
action: m06
actions: [m05, m06]
action_prior: [0.14, 0.86]
cluster:
  pattern: +--000000000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 48
  primitives: {m06: 42, m05: 6}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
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
    pre: {mean: 0.011417742340098, std: 0.002472717351181521}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m05: {weight: 1.0, bias: 0.03561165982774505, std: 0.015703210262982468}
      m06: {weight: 1.0, bias: 0.09633562607494514, std: 0.03237150963242704}
    postcondition:
      m05: [-2.647392219994743e-05, 0.09850006015381452]
      m06: [0.011547689064275987, 0.20332836463782056]
  teabag_contact:
    pre: [0.02, 0.98]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8573466476462197, 0.14265335235378032]
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9767495931178796, 0.023250406882120437]
    postcondition: {m05: 0, m06: 0}
  teabag_weight:
    pre: [0.02, 0.98]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8573466476462197, 0.14265335235378032]
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9767495931178796, 0.023250406882120437]
    postcondition: {m05: 0, m06: 0}
  cup_distance:
    pre: {mean: 0.08709965800261314, std: 0.005280134234651768}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m05: {weight: 0.9924487687820291, bias: 0.0014606257630702876, std: 0.0015947032180664686}
      m06: {weight: 0.9907894146731704, bias: 0.0013472379110658632, std: 0.0015947032180664686}
    postcondition:
      m05: [0.06448366637019301, 0.1043251739061771]
      m06: [0.07267264627039753, 0.10361446935838763]
  cup_contact:
    pre: [0.98, 0.02]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m06:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m06: 0}
  cup_weight:
    pre: [0.9245283018867925, 0.018867924528301886, 0.018867924528301886, 0.018867924528301886, 0.018867924528301886]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m05:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m06:
      - [0.9990706319702604, 0.00023234200743494428, 0.00023234200743494428, 0.00023234200743494428, 0.00023234200743494428]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m05: 0, m06: 0}
  kettle_distance:
    pre: {mean: 0.25147559574764516, std: 0.04215115204957687}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m05: {weight: 1.0, bias: -5.841293951832268e-05, std: 0.0003984213207681605}
      m06: {weight: 0.9980609888233126, bias: 0.000494043002142461, std: 0.0003984213207681605}
    postcondition:
      m05: [0.2045117191692982, 0.40829284476217764]
      m06: [0.1326391080309228, 0.3546453750767884]
  kettle_contact:
    pre: [0.98, 0.02]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m06:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m06: 0}
  kettle_weight:
    pre: [0.9423076923076923, 0.019230769230769232, 0.019230769230769232, 0.019230769230769232]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m06:
      - [0.9993028119916338, 0.00023239600278875206, 0.00023239600278875206, 0.00023239600278875206]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0, m06: 0}
  hand_distance:
    pre: {mean: 0.2192962105735483, std: 0.03372883105735721}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m05: {weight: 1.0, bias: 2.6313078293552228e-05, std: 0.0018375466267085713}
      m06: {weight: 0.9978165220793246, bias: 0.0003088591958764083, std: 0.0018375466267085713}
    postcondition:
      m05: [0.13371682930013035, 0.20844972197252887]
      m06: [0.1366948007396551, 0.3153102301264613]
  hand_contact:
    pre: [0.98, 0.02]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m06:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m06: 0}
  hand_weight:
    pre: [0.98, 0.02]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m06:
      - [0.9997674959311789, 0.0002325040688212044]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m06: 0}
  teabag_cup_distance:
    pre: {mean: 0.08028939734192937, std: 0.005146283958295659}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -0.04157583436871548, std: 0.016497462838872653}
      m06: {weight: 0.0, bias: 0.03698546622755087, std: 0.004949577675187579}
    postcondition:
      m05: [-0.02420177656341716, 0.09486067312920235]
      m06: [0.02221016693634283, 0.05176076551875891]
  teabag_kettle_distance:
    pre: {mean: 0.24319980244369144, std: 0.041758332279922705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9921936871701728, bias: 0.015119490275415417, std: 0.003344057361977941}
      m06: {weight: 0.8731484287465574, bias: 0.0544207966845251, std: 0.010126485288098508}
    postcondition:
      m05: [0.20407685516281326, 0.41169684015584673]
      m06: [0.15822403275041674, 0.3623763097443442]
  teabag_hand_distance:
    pre: {mean: 0.2211298683557458, std: 0.03331894401245654}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9521246860463336, bias: 0.027151111953692214, std: 0.008548273225217942}
      m06: {weight: 1.0, bias: 0.04757924763894852, std: 0.019943539314406268}
    postcondition:
      m05: [0.14982265378573315, 0.23526953583529434]
      m06: [0.16228267075705968, 0.38868367384180436]
  cup_kettle_distance:
    pre: {mean: 0.2592660982162861, std: 0.040909910326433846}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -8.660922155382758e-09, std: 0.0001}
      m06: {weight: 1.0, bias: 1.6304462104493612e-05, std: 0.0001}
    postcondition:
      m05: [0.21371120521308512, 0.4091577332059079]
      m06: [0.1428910446393686, 0.3607685093876605]
  cup_hand_distance:
    pre: {mean: 0.25669586449583653, std: 0.032826032365610595}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -9.21051295417937e-09, std: 0.0001}
      m06: {weight: 0.9997330461730977, bias: 6.575498396190984e-05, std: 0.0001}
    postcondition:
      m05: [0.17504273157053768, 0.24718556160768185]
      m06: [0.17521576358460028, 0.3511902921981395]
  kettle_hand_distance:
    pre: {mean: 0.35367309969753585, std: 0.032683313111172875}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.9999999694397204, bias: 1.590338031635478e-08, std: 0.0001}
      m06: {weight: 0.999999132236047, bias: 2.934951465538042e-07, std: 0.0001}
    postcondition:
      m05: [0.24393998274433923, 0.5208535582114273]
      m06: [0.2639153523160433, 0.4352240655061426]
