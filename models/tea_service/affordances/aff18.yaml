format: skilligent.affordance/1
name: aff18
action: m18
actions: [m18, m19]
action_prior: [0.717948717948718, 0.28205128205128205]
cluster:
  pattern: 000000+--000000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 37
  primitives: {m18: 27, m19: 10}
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
    pre: {mean: 0.2468096800395633, std: 0.012702627549883378}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m18: {weight: 0.9729924124596901, bias: 0.005218756290430509, std: 0.002472717351181521}
      m19: {weight: 1.0, bias: 0.00275178341800352, std: 0.002472717351181521}
    postcondition:
      m18: [0.20375069491877656, 0.2844820395399572]
      m19: [0.22107717817862838, 0.28496277012751914]
  teabag_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  teabag_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  cup_distance:
    pre: {mean: 0.2362617960859033, std: 0.0015947032180664686}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m18: {weight: 1.0, bias: -0.0011867405080266474, std: 0.0015947032180664686}
      m19: {weight: 1.0, bias: 0.0021342011299016308, std: 0.0017888046362168394}
    postcondition:
      m18: [0.2305262477667267, 0.24021502087238145]
      m19: [0.22950875963471315, 0.245687109591839]
  cup_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  cup_weight:
    pre: [0.9047619047619048, 0.023809523809523808, 0.023809523809523808, 0.023809523809523808, 0.023809523809523808]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m18:
      - [0.998573466476462, 0.0003566333808844507, 0.0003566333808844507, 0.0003566333808844507, 0.0003566333808844507]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m19:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m18: 0, m19: 0}
  kettle_distance:
    pre: {mean: 0.014940881357710293, std: 0.0012371876778844158}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m18: {weight: 1.0, bias: 0.004711426700332835, std: 0.0008945134437919327}
      m19: {weight: 0.0, bias: 0.03171482009273167, std: 0.012163039624633132}
    postcondition:
      m18: [0.01754945952326253, 0.02231443469219087]
      m19: [-0.004617954228710287, 0.06804759441417363]
  kettle_contact:
    pre: [0.02564102564102564, 0.9743589743589743]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9642984648339878, 0.03570153516601214]
      m19:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.9091734786557675, 0.09082652134423251]
    postcondition: {m18: 0, m19: 0}
  kettle_weight:
    pre: [0.024390243902439025, 0.926829268292683, 0.024390243902439025, 0.024390243902439025]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m18:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.9636104174099178, 0.03567606136282554, 0.00035676061362825543, 0.00035676061362825543]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m19:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.9075249320036265, 0.09066183136899365, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m18: 0, m19: 0}
  hand_distance:
    pre: {mean: 0.28214178899303866, std: 0.046584523204594504}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m18: {weight: 0.9968744096972646, bias: 0.0015589975333009478, std: 0.0018375466267085713}
      m19: {weight: 0.9918153283125715, bias: 0.001506387745554641, std: 0.0018375466267085713}
    postcondition:
      m18: [0.14036547288782456, 0.4126326519195118]
      m19: [0.1595490343773374, 0.4370829175229508]
  hand_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  hand_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m18:
      - [0.9996429846483398, 0.00035701535166012135]
      - [0.009900990099009901, 0.9900990099009901]
      m19:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m18: 0, m19: 0}
  teabag_cup_distance:
    pre: {mean: 0.037557931096202986, std: 0.004827027307785282}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: -7.78461343980012e-07, std: 0.0001}
      m19: {weight: 1.0, bias: -1.575887151304134e-05, std: 0.0001}
    postcondition:
      m18: [0.021460418819808234, 0.05184190225601182]
      m19: [0.030750346334423067, 0.04922635543848135]
  teabag_kettle_distance:
    pre: {mean: 0.23369698418556278, std: 0.0118687775090402}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.8368328695820959, bias: 0.04232424410874997, std: 0.00268045329342454}
      m19: {weight: 0.1654411684016565, bias: 0.1887606289309989, std: 0.012996252085169871}
    postcondition:
      m18: [0.2039754789601341, 0.26906879303116676]
      m19: [0.18914324018684275, 0.2671640524696328]
  teabag_hand_distance:
    pre: {mean: 0.26700913190196773, std: 0.03787923298965814}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9971237380308099, bias: 0.0008308617664967268, std: 0.00034665039038289793}
      m19: {weight: 0.999788879475294, bias: 5.9179743730139456e-05, std: 0.0001}
    postcondition:
      m18: [0.13791474142001056, 0.3927466479006402]
      m19: [0.21146043009289345, 0.3319916621064783]
  cup_kettle_distance:
    pre: {mean: 0.2235835132111286, std: 0.0017692495590180546}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 1.0, bias: 0.0053117359248387504, std: 0.0026180384490091337}
      m19: {weight: 0.0, bias: 0.21465119243110492, std: 0.014260353307167557}
    postcondition:
      m18: [0.22037102913984077, 0.23700924322741027]
      m19: [0.17209697773306398, 0.25720540712914586]
  cup_hand_distance:
    pre: {mean: 0.2539082046272667, std: 0.03156212129887881}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9999780517012775, bias: 4.782185650826488e-06, std: 0.0001}
      m19: {weight: 0.999930901070043, bias: 1.526715027095893e-05, std: 0.0001}
    postcondition:
      m18: [0.14971693627637583, 0.35987186597775744]
      m19: [0.19232567048523905, 0.31069667863985473]
  kettle_hand_distance:
    pre: {mean: 0.2787038067715967, std: 0.04620085031729746}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m18: {weight: 0.9805265251275295, bias: 0.01445231618282158, std: 0.002465910495152215}
      m19: {weight: 0.8376331080245437, bias: 0.04466925778397977, std: 0.01309141550383588}
    postcondition:
      m18: [0.1487983112111872, 0.4141295379314032]
      m19: [0.16991663795116335, 0.41522509892935683]
