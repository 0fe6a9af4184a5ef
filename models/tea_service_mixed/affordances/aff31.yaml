format: skilligent.affordance/1
name: aff31
action: m06
actions: [m06]
action_prior: [1.0]
cluster:
  pattern: -00+00+0--00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 4
  primitives: {m06: 4}
  fixed:
    m06: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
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
    pre: {mean: 0.43351052295680526, std: 0.0661767859798478}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m06: {weight: 0.7729770696998473, bias: 0.03368491993747304, std: 0.003031025523370934}
    postcondition:
      m06: [0.21330597582034033, 0.5242512514930051]
  teabag_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_distance:
    pre: {mean: 0.16743184962271895, std: 0.0015881129394689382}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m06: {weight: 1.0, bias: 0.03189965283936141, std: 0.001571591942086076}
    postcondition:
      m06: [0.19443736768619094, 0.2042256372379698]
  cup_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  cup_weight:
    pre: [0.5555555555555556, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111, 0.1111111111111111]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0}
  kettle_distance:
    pre: {mean: 0.011969520990047725, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m06: {weight: 1.0, bias: 0.0034700267770819966, std: 0.0006798201127340255}
    postcondition:
      m06: [0.013313868896491344, 0.0175652266377681]
  kettle_contact:
    pre: [0.16666666666666666, 0.8333333333333334]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m06: 1}
  kettle_weight:
    pre: [0.125, 0.125, 0.125, 0.625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.001988071570576541, 0.001988071570576541, 0.7972166998011929, 0.1988071570576541]
    postcondition: {m06: 2}
  hand_distance:
    pre: {mean: 0.2434206785202949, std: 0.026465103180815318}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m06: {weight: 0.6386500755282147, bias: 0.05681328925123582, std: 0.018190392053078756}
    postcondition:
      m06: [0.1366937143898908, 0.28785413355681205]
  hand_contact:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  hand_weight:
    pre: [0.8333333333333334, 0.16666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0}
  teabag_cup_distance:
    pre: {mean: 0.29276172946443924, std: 0.07148157402917608}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.837113069134977e-05, std: 0.0001}
    postcondition:
      m06: [0.07610193818660294, 0.5093847784808928]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.28891702069569253, std: 0.072594706265471}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.8645450956839005e-05, std: 0.0001}
    postcondition:
      m06: [0.06888285240805556, 0.5089138980814157]
  teabag_kettle_distance:
    pre: {mean: 0.4287717037385496, std: 0.06873088550400203}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.7796638380574648, bias: 0.03261259468865024, std: 0.00364547430432667}
    postcondition:
      m06: [0.2041262589281867, 0.5296945148235854]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3965730545000552, std: 0.07502000099469522}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.9613860574104075, bias: -0.10008738624856096, std: 0.0023188029963951903}
    postcondition:
      m06: [0.06247248570247654, 0.4998723524824229]
  teabag_hand_distance:
    pre: {mean: 0.41190045910107803, std: 0.029792393517555322}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -8.250394175027265e-06, std: 0.0001}
    postcondition:
      m06: [0.32160306681260986, 0.5021813506011962]
  cup_kettle_distance:
    pre: {mean: 0.15863164945154978, std: 0.0025610129679860157}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.18618967017042476, std: 0.0003061825887603387}
    postcondition:
      m06: [0.18516750741781732, 0.1872118329230322]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.10931643705457719, std: 0.0038674017917036357}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.008000367176303848, std: 0.0031363562994091176}
    postcondition:
      m06: [-0.0015147696925655197, 0.017515504045173214]
  cup_hand_distance:
    pre: {mean: 0.2496810728735426, std: 0.028750570958131383}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m06: [0.16254505838557332, 0.3368170873615119]
  kettle_hand_distance:
    pre: {mean: 0.24363543788999786, std: 0.02713508081765895}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.7103719888959302, bias: 0.03574128209181186, std: 0.01749682556112387}
    postcondition:
      m06: [0.12991348280207152, 0.28771266254044947]
