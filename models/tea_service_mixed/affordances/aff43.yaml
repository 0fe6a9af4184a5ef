format: skilligent.affordance/1
name: aff43
action: m17
actions: [m17]
action_prior: [1.0]
cluster:
  pattern: 00+000-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 20
  primitives: {m17: 20}
  fixed:
    m17: [teabag_distance, kettle_distance, hand_distance, teabag_cup_horizontal_distance, teabag_kettle_distance,
      teabag_kettle_horizontal_distance, teabag_hand_distance]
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
    pre: {mean: 0.00779738659328503, std: 0.0016902735538046332}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m17: {weight: 1.0, bias: 0.002849832043807346, std: 0.0017286324051417785}
    postcondition:
      m17: [0.001614383624345515, 0.019680053649839234]
  teabag_contact:
    pre: [0.045454545454545456, 0.9545454545454546]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00047596382674916705, 0.9995240361732508]
    postcondition: {m17: 1}
  teabag_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.04759638267491671, 0.9524036173250833]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1}
  cup_distance:
    pre: {mean: 0.2991266344594175, std: 0.05060052054805874}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m17: {weight: 0.9855541987208468, bias: 0.006563006926497028, std: 0.001571591942086076}
    postcondition:
      m17: [0.15004106167064613, 0.45269597326377753]
  cup_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  cup_weight:
    pre: [0.84, 0.04, 0.04, 0.04, 0.04]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m17:
      - [0.9980988593155891, 0.0004752851711026615, 0.0004752851711026615, 0.0004752851711026615, 0.0004752851711026615]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m17: 0}
  kettle_distance:
    pre: {mean: 0.5201570799430318, std: 0.04457079620164418}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m17: {weight: 1.0, bias: -0.016399620937903536, std: 0.0018183342002874203}
    postcondition:
      m17: [0.3671551713635612, 0.6403597466466955]
  kettle_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  kettle_weight:
    pre: [0.875, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.998573466476462, 0.00047551117451260095, 0.00047551117451260095, 0.00047551117451260095]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0}
  hand_distance:
    pre: {mean: 0.44531484474927413, std: 0.03468294159618698}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m17: {weight: 1.0, bias: -0.03825993330768908, std: 0.0061089647843955795}
    postcondition:
      m17: [0.2865303039951921, 0.527579518887978]
  hand_contact:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  hand_weight:
    pre: [0.9545454545454546, 0.045454545454545456]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9995240361732508, 0.00047596382674916705]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0}
  teabag_cup_distance:
    pre: {mean: 0.2999508895227464, std: 0.05043094026559011}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0038326667326435567, std: 0.005630960102322808}
    postcondition:
      m17: [0.1552139250192675, 0.4523531874915124]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.29627267218665726, std: 0.05115503684760515}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.0016158236337359064, std: 0.006111277115154579}
    postcondition:
      m17: [0.14577766546595208, 0.44353603163989064]
  teabag_kettle_distance:
    pre: {mean: 0.5213687700477552, std: 0.044555083989282956}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.01330182201595046, std: 0.005706362045291009}
    postcondition:
      m17: [0.3746856240341989, 0.6414482720294103]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.5093038679030487, std: 0.04568450269048085}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.0013986829188905342, std: 0.006091321355412441}
    postcondition:
      m17: [0.3744772666803558, 0.6413331032879606]
  teabag_hand_distance:
    pre: {mean: 0.44814948949958416, std: 0.03415251180325053}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.036388866257189276, std: 0.0067111776450250625}
    postcondition:
      m17: [0.2924785413662827, 0.531042705118507]
  cup_kettle_distance:
    pre: {mean: 0.2383155325880802, std: 0.03256687556147099}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 5.1694120539735876e-09, std: 0.0001}
    postcondition:
      m17: [0.13961335870206054, 0.3370177168129241]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.22912697750604977, std: 0.03368166323000647}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 5.395247364148315e-09, std: 0.0001}
    postcondition:
      m17: [0.12704618882498098, 0.3312077769776133]
  cup_hand_distance:
    pre: {mean: 0.24733940273394425, std: 0.03267453903787804}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m17: [0.14831092698334314, 0.34636787848454537]
  kettle_hand_distance:
    pre: {mean: 0.32117821800600976, std: 0.06403765276406664}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 1.5818778725806836e-08, std: 0.0001}
    postcondition:
      m17: [0.12709652585435147, 0.5152599417952255]
