format: skilligent.affordance/1
name: aff71
action: m28
actions: [m28]
action_prior: [1.0]
cluster:
  pattern: +000--000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m28: 4}
  fixed:
    m28: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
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
    pre: {mean: 0.04331765924412462, std: 0.0015498882480697656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m28: {weight: 1.0, bias: 0.007319299032747348, std: 0.0015498882480697656}
    postcondition:
      m28: [0.04454926159681247, 0.056724654956931464]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_distance:
    pre: {mean: 0.005278058922750435, std: 0.00329314537675355}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m28: {weight: 1.0, bias: 0.003771620099098632, std: 0.0017112388178434773}
    postcondition:
      m28: [0.0029983415769854575, 0.015101016466712674]
  cup_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8003992015968063, 0.1996007984031936]
    postcondition: {m28: 0}
  cup_weight:
    pre: [0.125, 0.125, 0.625, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.7972166998011929, 0.001988071570576541, 0.1988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  kettle_distance:
    pre: {mean: 0.27005391799821404, std: 0.033107987411795256}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m28: {weight: 0.9930704801368598, bias: 0.0006443056884734705, std: 0.0011288154745483449}
    postcondition:
      m28: [0.1706141612285917, 0.36703959816700843]
  kettle_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  kettle_weight:
    pre: [0.625, 0.125, 0.125, 0.125]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  hand_distance:
    pre: {mean: 0.06824160135377488, std: 0.0017263166711147682}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m28: {weight: 1.0, bias: 0.0008486322124565127, std: 0.0017263166711147682}
    postcondition:
      m28: [0.0628590465804317, 0.07532142055203109]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_cup_distance:
    pre: {mean: 0.04164547653099969, std: 0.0009602633482737147}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 9.542872890511145e-07, std: 0.0001}
    postcondition:
      m28: [0.03877899991827701, 0.04451386171830047]
  teabag_kettle_distance:
    pre: {mean: 0.24952516635099808, std: 0.03760271412274241}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.0014336340319745025, std: 0.003901135383814279}
    postcondition:
      m28: [0.1439321685442002, 0.35225089609384697]
  teabag_hand_distance:
    pre: {mean: 0.026369449506804414, std: 0.0008016817911145278}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.006916831048930249, std: 0.0003816551743881303}
    postcondition:
      m28: [0.01606338518804358, 0.022841851727704754]
  cup_kettle_distance:
    pre: {mean: 0.2671922931864261, std: 0.03544056421876532}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.002092159190115593, std: 0.0035878883636299395}
    postcondition:
      m28: [0.1665668624105055, 0.3636334055821156]
  cup_hand_distance:
    pre: {mean: 0.06715528595067069, std: 0.0005773396011671392}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007020436999622907, std: 0.000528470599217744}
    postcondition:
      m28: [0.05971113244332768, 0.06055856545876791]
  kettle_hand_distance:
    pre: {mean: 0.24391139538144263, std: 0.03236051742254018}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m28: [0.14734890220951352, 0.34047388855337174]
