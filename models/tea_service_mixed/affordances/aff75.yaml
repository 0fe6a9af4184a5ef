format: skilligent.affordance/1
name: aff75
action: m28
actions: [m28]
action_prior: [1.0]
cluster:
  pattern: -000--000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 7
  primitives: {m28: 7}
  fixed:
    m28: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.019178885786685942, std: 0.0019968360481587956}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m28: {weight: 1.0, bias: -0.009109934415756324, std: 0.0016902735538046332}
    postcondition:
      m28: [0.0034945577908011586, 0.016643344951058073]
  teabag_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  cup_distance:
    pre: {mean: 0.010216329325090567, std: 0.0020820016167006094}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m28: {weight: 1.0, bias: -0.0025019993914668, std: 0.001811668418281889}
    postcondition:
      m28: [0.002414476661560384, 0.013014183205687153]
  cup_contact:
    pre: [0.1111111111111111, 0.8888888888888888]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.8751560549313359, 0.12484394506866417]
    postcondition: {m28: 0}
  cup_weight:
    pre: [0.08333333333333333, 0.08333333333333333, 0.5833333333333334, 0.08333333333333333, 0.16666666666666666]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m28:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.8536931818181819, 0.0014204545454545457, 0.14204545454545456, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.4950980392156863, 0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.49019607843137253]
    postcondition: {m28: 0}
  kettle_distance:
    pre: {mean: 0.3037771859088866, std: 0.05035153487766836}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m28: {weight: 0.9914247973246224, bias: 0.0007359538311991169, std: 0.0006798201127340255}
    postcondition:
      m28: [0.15059875424694688, 0.4532176233585753]
  kettle_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  kettle_weight:
    pre: [0.7272727272727273, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m28:
      - [0.9962640099626402, 0.0012453300124533003, 0.0012453300124533003, 0.0012453300124533003]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m28: 0}
  hand_distance:
    pre: {mean: 0.06788403985032154, std: 0.0016327628702873399}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m28: {weight: 1.0, bias: -3.575594284766345e-05, std: 0.0016327628702873399}
    postcondition:
      m28: [0.06255626987578149, 0.07314029793916628]
  hand_contact:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  hand_weight:
    pre: [0.8888888888888888, 0.1111111111111111]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m28:
      - [0.9987515605493134, 0.0012484394506866417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m28: 0}
  teabag_cup_distance:
    pre: {mean: 0.017635096365911755, std: 0.0012904859910844624}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -4.664594944844191e-05, std: 0.0001965413917667247}
    postcondition:
      m28: [0.013639849260595256, 0.02153705157233137]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0008339127640175087, std: 0.0004275934848243628}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: 0.0004797743323478577, std: 0.0004016319075756801}
    postcondition:
      m28: [0.00044327425957455294, 0.0021840999331561796]
  teabag_kettle_distance:
    pre: {mean: 0.31424432364455346, std: 0.050710251651236334}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007001414371273036, std: 0.006803853947102591}
    postcondition:
      m28: [0.15694869363884928, 0.45753712490771176]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.269835489060213, std: 0.05210899749199218}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.004184889285206573, std: 0.007900558143503211}
    postcondition:
      m28: [0.11228301970171256, 0.4190181798483003]
  teabag_hand_distance:
    pre: {mean: 0.0848364814714214, std: 0.0015646399283780648}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007079028931808219, std: 0.0005586882237892305}
    postcondition:
      m28: [0.07395267395459575, 0.08156223112463061]
  cup_kettle_distance:
    pre: {mean: 0.3056690328596069, std: 0.051585896789910705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007333603972665034, std: 0.006372635566974755}
    postcondition:
      m28: [0.14568167846282257, 0.450989179311061]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.27000260845371027, std: 0.05209869115271633}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.004823704871390421, std: 0.007223574304933882}
    postcondition:
      m28: [0.11205482360807142, 0.41830298355656836]
  cup_hand_distance:
    pre: {mean: 0.06742569287580215, std: 0.0005622701707869082}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -0.007103474137213845, std: 0.0007003213972378026}
    postcondition:
      m28: [0.05972016907513344, 0.06092426840204317]
  kettle_hand_distance:
    pre: {mean: 0.28010019162923083, std: 0.052335016041678124}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m28: {weight: 1.0, bias: -1.8160273213790086e-08, std: 0.0001}
    postcondition:
      m28: [0.12148604050495113, 0.43871430643296405]
