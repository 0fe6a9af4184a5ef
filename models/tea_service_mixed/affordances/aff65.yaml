format: skilligent.affordance/1
name: aff65
action: m06
actions: [m06, m07]
action_prior: [0.5, 0.5]
cluster:
  pattern: +00+0000-+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 8
  primitives: {m06: 4, m07: 4}
  fixed:
    m06: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
    m07: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.2294845786100531, std: 0.09506108675083985}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m06: {weight: 1.0, bias: 0.03127758459838002, std: 0.008613390418574987}
      m07: {weight: 0.9256774864811814, bias: 0.04126414439208217, std: 0.0016902735538046332}
    postcondition:
      m06: [0.07588233102384359, 0.3317452909476698]
      m07: [0.008340966684768747, 0.6044763530167541]
  teabag_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_distance:
    pre: {mean: 0.18343015304984844, std: 0.017384336591947352}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m06: {weight: 1.0, bias: 0.032123239661389816, std: 0.00301688619810947}
      m07: {weight: 1.0, bias: 0.02315980893787741, std: 0.004049776157870379}
    postcondition:
      m06: [0.19438937086645514, 0.20442490255289364]
      m07: [0.20805904699229671, 0.23741338898628267]
  cup_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_weight:
    pre: [0.6923076923076923, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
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
      m07:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0, m07: 0}
  kettle_distance:
    pre: {mean: 0.015026701988448944, std: 0.000930687350010664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m06: {weight: 1.0, bias: 0.0013042909991280859, std: 0.0006798201127340255}
      m07: {weight: 1.0, bias: -8.402319496772026e-05, std: 0.0006798201127340255}
    postcondition:
      m06: [0.013095950858592715, 0.018043061385962213]
      m07: [0.013385314612179398, 0.018023016705382186]
  kettle_contact:
    pre: [0.1, 0.9]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
      m07:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m06: 1, m07: 1}
  kettle_weight:
    pre: [0.08333333333333333, 0.08333333333333333, 0.4166666666666667, 0.4166666666666667]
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
      m07:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.001988071570576541, 0.7972166998011929, 0.1988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 2, m07: 1}
  hand_distance:
    pre: {mean: 0.19849455527299684, std: 0.03678301768226295}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m06: {weight: 1.0, bias: 0.037792194749143256, std: 0.016329292206036638}
      m07: {weight: 0.9649409188456013, bias: 0.017312558608576778, std: 0.0016327628702873399}
    postcondition:
      m06: [0.10379672079184836, 0.34922557773261137]
      m07: [0.0984513753430086, 0.33811053333516516]
  hand_contact:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  hand_weight:
    pre: [0.9, 0.1]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.10274501406050122, std: 0.12608719309444405}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 1.2561191069324767e-06, std: 0.0001}
      m07: {weight: 1.0, bias: -4.742966958383443e-06, std: 0.0001}
    postcondition:
      m06: [0.021071244613081706, 0.05239548814530202]
      m07: [-0.31470707049525165, 0.65221342028317]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.07676777784306235, std: 0.13980631672798768}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -3.528750484105346e-07, std: 0.0001}
      m07: {weight: 1.0, bias: -4.983063892084199e-06, std: 0.0001}
    postcondition:
      m06: [-0.0028573451531660617, 0.0073313844489008555]
      m07: [-0.3805081364015521, 0.6830945366001857]
  teabag_kettle_distance:
    pre: {mean: 0.21871459294166173, std: 0.10044009737512923}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.032065862590159026, std: 0.008429012758499055}
      m07: {weight: 1.0, bias: 0.01938545889829451, std: 0.008373850685943134}
    postcondition:
      m06: [0.06299209199550301, 0.31824603811468]
      m07: [-0.018154446858423268, 0.6146773314917943]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.12748975933752643, std: 0.10940087428131128}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.011542572953573452, std: 0.0048029888738952775}
      m07: {weight: 1.0, bias: 0.00012137439902046862, std: 0.0006666291099855298}
    postcondition:
      m06: [-0.0030203432813584122, 0.026105489188505318]
      m07: [-0.3369176920967486, 0.6418064575146659]
  teabag_hand_distance:
    pre: {mean: 0.3008057122958662, std: 0.1178104595652983}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -9.70579708908792e-07, std: 0.0001}
      m07: {weight: 1.0, bias: -3.140868662508678e-06, std: 0.0001}
    postcondition:
      m06: [0.04494133888120014, 0.4581132376655035]
      m07: [-0.09185034131002351, 0.792010391050042]
  cup_kettle_distance:
    pre: {mean: 0.16968451691618078, std: 0.0177382196578963}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.18623216215057778, std: 0.00020401725481169745}
      m07: {weight: 0.0, bias: 0.20915347697722467, std: 0.004579072926120627}
    postcondition:
      m06: [0.1854798117585111, 0.18698451254264445]
      m07: [0.19526888326858255, 0.22303807068586678]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.057302411286365124, std: 0.04786274376108343}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.011540654230394893, std: 0.0060649722291931905}
      m07: {weight: 1.0, bias: 0.00034321793355798335, std: 0.0004183509847995946}
    postcondition:
      m06: [-0.00684569234500588, 0.02992700080579567]
      m07: [-0.001639535944205614, 0.027826381899845293]
  cup_hand_distance:
    pre: {mean: 0.23768536306503713, std: 0.038406976938524684}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 1.5418213773071843e-07, std: 0.0001}
      m07: {weight: 1.0, bias: -1.2527268389295187e-09, std: 0.0001}
    postcondition:
      m06: [0.10472826654359643, 0.39406484399686714]
      m07: [0.14037754861718515, 0.31157109896132157]
  kettle_hand_distance:
    pre: {mean: 0.19531263566807955, std: 0.03603188305100069}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.02991341915430242, std: 0.014107476372081214}
      m07: {weight: 1.0, bias: 0.008990446479535362, std: 0.0016520895497314139}
    postcondition:
      m06: [0.09099080756310568, 0.34705393902278586]
      m07: [0.09578320160448725, 0.3252303257496151]
