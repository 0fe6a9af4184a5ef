format: skilligent.affordance/1
name: aff08
action: m08
actions: [m03, m08]
action_prior: [0.08928571428571429, 0.9107142857142857]
cluster:
  pattern: +00+00000+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 55
  primitives: {m08: 50, m03: 4, m21: 1}
  fixed:
    m08: [teabag_distance, cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
    m03: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, kettle_hand_distance]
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
    pre: {mean: 0.2864106198575279, std: 0.0750740355640824}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m03: {weight: 1.0, bias: 0.06721585641725221, std: 0.016298152815512258}
      m08: {weight: 0.8730189079507052, bias: 0.12007068188456073, std: 0.008122902518502183}
    postcondition:
      m03: [0.2629787614606199, 0.4345280251533559]
      m08: [0.1625043133921065, 0.5784015104953655]
  teabag_contact:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m08: 0}
  teabag_weight:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m08: 0}
  cup_distance:
    pre: {mean: 0.2093900399420502, std: 0.02003616050588661}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m03: {weight: 0.3738888498605191, bias: 0.23965060217594186, std: 0.001571591942086076}
      m08: {weight: 0.0, bias: 0.2977777250021693, std: 0.0025437249021779294}
    postcondition:
      m03: [0.3334627871580544, 0.3522095728237457]
      m08: [0.2875401319585615, 0.30801531804577714]
  cup_contact:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m08: 0}
  cup_weight:
    pre: [0.9322033898305084, 0.01694915254237288, 0.01694915254237288, 0.01694915254237288, 0.01694915254237288]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m08:
      - [0.999216300940439, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218, 0.00019592476489028218]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0, m08: 0}
  kettle_distance:
    pre: {mean: 0.015247453344045068, std: 0.001005019092531001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m03: {weight: 1.0, bias: 0.0015056804999157881, std: 0.0006798201127340255}
      m08: {weight: 1.0, bias: -2.678080521329392e-05, std: 0.0006798201127340255}
    postcondition:
      m03: [0.010500849663528388, 0.016519786481847036]
      m08: [0.01310854307015913, 0.017851652530908122]
  kettle_contact:
    pre: [0.017857142857142856, 0.9821428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
      m08:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
    postcondition: {m03: 1, m08: 1}
  kettle_weight:
    pre: [0.017241379310344827, 0.8793103448275862, 0.017241379310344827, 0.08620689655172414]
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
      - [0.0019880715705765406, 0.0019880715705765406, 0.0019880715705765406, 0.9940357852882703]
      m08:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.00019596315892612192, 0.9994121105232218, 0.00019596315892612192, 0.00019596315892612192]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 3, m08: 1}
  hand_distance:
    pre: {mean: 0.23063429580528247, std: 0.04012532158772911}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m03: {weight: 1.0, bias: 0.0092941003592307, std: 0.0016327628702873399}
      m08: {weight: 0.8005389708371452, bias: 0.08485370914107077, std: 0.008064940662324743}
    postcondition:
      m03: [0.3154255503015177, 0.3658076570112458]
      m08: [0.1880580106926662, 0.33801611775673995]
  hand_contact:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m08: 0}
  hand_weight:
    pre: [0.9821428571428571, 0.017857142857142856]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m08:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m08: 0}
  teabag_cup_distance:
    pre: {mean: 0.1445065967952131, std: 0.12287222574826902}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.060919668003854e-06, std: 0.0001}
      m08: {weight: 1.0, bias: -9.217979100593978e-06, std: 0.0001}
    postcondition:
      m03: [0.019222679705841912, 0.0533591382310745]
      m08: [-0.22168399820576143, 0.5279934356374141]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.12402169162998253, std: 0.1376482956192017}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 8.413860847790921e-06, std: 0.0001}
      m08: {weight: 1.0, bias: -9.211623871495004e-06, std: 0.0001}
    postcondition:
      m03: [-0.0010998559664281305, 0.006513254969661649]
      m08: [-0.28619786357052146, 0.5536345685410177]
  teabag_kettle_distance:
    pre: {mean: 0.2787190492041679, std: 0.07979065725138025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.0, bias: 0.343877833478233, std: 0.023792254665591747}
      m08: {weight: 0.8543135860126782, bias: 0.12021616700297821, std: 0.008297167871335628}
    postcondition:
      m03: [0.2717684366544343, 0.41598723030203166]
      m08: [0.14207787083945306, 0.5744982624755173]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.1434175217579277, std: 0.13138611938113218}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0013582045727370956, std: 0.004992835867638337}
      m08: {weight: 1.0, bias: 9.88732507458506e-05, std: 0.004981643011175986}
    postcondition:
      m03: [0.2430408670894489, 0.29039231967230567]
      m08: [-0.26234641912303824, 0.5294340449490756]
  teabag_hand_distance:
    pre: {mean: 0.33846427268443274, std: 0.09981684363936288}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -1.0185475535849642e-05, std: 0.0001}
      m08: {weight: 1.0, bias: 2.561758557409255e-05, std: 0.00012537962804389194}
    postcondition:
      m03: [0.1036193324336285, 0.3657493274287411]
      m08: [0.04819372788686044, 0.645389213817587]
  cup_kettle_distance:
    pre: {mean: 0.19700476899010727, std: 0.022817303818472932}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.0, bias: 0.33778089663829275, std: 0.004007455099229743}
      m08: {weight: 0.0, bias: 0.28288340082687735, std: 0.003047328355747343}
    postcondition:
      m03: [0.32562778428125894, 0.34993400899532656]
      m08: [0.27363780258201925, 0.29212899907173545]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.027637430074486696, std: 0.06817404078414571}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0013664116524104847, std: 0.004996769074875754}
      m08: {weight: 1.0, bias: 0.0017078319205218698, std: 0.0028509425855541746}
    postcondition:
      m03: [0.2412716266950241, 0.2878741471084648]
      m08: [-0.0043588284636595295, 0.024921053496929742]
  cup_hand_distance:
    pre: {mean: 0.253202776983919, std: 0.03383430919317544}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -6.055775883945236e-07, std: 0.0001}
      m08: {weight: 1.0, bias: 1.4064223879807769e-05, std: 0.0001}
    postcondition:
      m03: [0.11393074281166049, 0.3469417120398377]
      m08: [0.1544143149234325, 0.35566191852905826]
  kettle_hand_distance:
    pre: {mean: 0.2267338544224667, std: 0.04168008524206988}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0055209557508315715, std: 0.0016629234477372598}
      m08: {weight: 0.8168983354465259, bias: 0.07610791775834315, std: 0.008026294670762444}
    postcondition:
      m03: [0.31569077506417154, 0.36357467088984163]
      m08: [0.17774332757305905, 0.33087483036051185]
