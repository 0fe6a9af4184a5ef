format: skilligent.affordance/1
name: aff15
action: m17
actions: [m17, m27]
action_prior: [0.7333333333333333, 0.26666666666666666]
cluster:
  pattern: 000+00-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 13
  primitives: {m17: 10, m27: 3}
  fixed:
    m17: [teabag_distance, kettle_distance]
    m27: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_horizontal_distance,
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
    pre: {mean: 0.013203062753495394, std: 0.01131411134537023}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m17: {weight: 1.0, bias: 0.002188100361624857, std: 0.0016902735538046332}
      m27: {weight: 1.0, bias: 0.0015474783440504528, std: 0.0016902735538046332}
    postcondition:
      m17: [0.0011571569956649423, 0.019069812091386414]
      m27: [-0.007921802324790103, 0.07260740833051231]
  teabag_contact:
    pre: [0.26666666666666666, 0.7333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0009082652134423252, 0.9990917347865577]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1, m27: 0}
  teabag_weight:
    pre: [0.26666666666666666, 0.7333333333333333]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0009082652134423252, 0.9990917347865577]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1, m27: 0}
  cup_distance:
    pre: {mean: 0.21288041945831754, std: 0.1302737485248126}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m17: {weight: 0.9917922323496822, bias: 0.011793095733326686, std: 0.002024240866049078}
      m27: {weight: 1.0, bias: 0.008239183209664944, std: 0.001571591942086076}
    postcondition:
      m17: [0.11341405029931842, 0.45818185008118184]
      m27: [0.0022821210454163554, 0.017343651301189165]
  cup_contact:
    pre: [0.7333333333333333, 0.26666666666666666]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m17: 0, m27: 1}
  cup_weight:
    pre: [0.6111111111111112, 0.05555555555555555, 0.2222222222222222, 0.05555555555555555, 0.05555555555555555]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m17:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m27:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0024752475247524757, 0.0024752475247524757, 0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m17: 0, m27: 2}
  kettle_distance:
    pre: {mean: 0.45764670202923774, std: 0.10266476631535182}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m17: {weight: 1.0, bias: -0.01319771079785626, std: 0.0014837695410420757}
      m27: {weight: 1.0, bias: -0.03501671537778577, std: 0.0012436258356323291}
    postcondition:
      m17: [0.30386156808949394, 0.676457131755975]
      m27: [0.1500180057628629, 0.3905062429310205]
  kettle_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  kettle_weight:
    pre: [0.8235294117647058, 0.058823529411764705, 0.058823529411764705, 0.058823529411764705]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9972801450589303, 0.0009066183136899366, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m27:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0, m27: 0}
  hand_distance:
    pre: {mean: 0.3666854749521852, std: 0.14232008056739298}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m17: {weight: 1.0, bias: -0.03981503996474297, std: 0.007630858724822194}
      m27: {weight: 1.0, bias: -0.05881134420152745, std: 0.0016327628702873399}
    postcondition:
      m17: [0.24404643907091228, 0.5537305134319448]
      m27: [0.06285637599412414, 0.0727716104139495]
  hand_contact:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  hand_weight:
    pre: [0.9333333333333333, 0.06666666666666667]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.2202412441527813, std: 0.11896267947287299}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.010208387086822146, std: 0.005110629753083669}
      m27: {weight: 1.0, bias: -0.0002843032307404981, std: 0.0005679745982317604}
    postcondition:
      m17: [0.11780374781098599, 0.4570374240988625]
      m27: [-0.006073926893270701, 0.06618144396854682]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.21042762018646438, std: 0.12937028418261415}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0011557319728072446, std: 0.003643677032450009}
      m27: {weight: 1.0, bias: -3.3591057523675084e-05, std: 0.00012414438785672243}
    postcondition:
      m17: [0.10522598468696781, 0.4435641650408621]
      m27: [-0.0022962646610195257, 0.0043395048879457864]
  teabag_kettle_distance:
    pre: {mean: 0.4558971560185896, std: 0.10685660275232892}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.010656627131049107, std: 0.003966641225468435}
      m27: {weight: 1.0, bias: -0.038339125718704785, std: 0.0055483234370530335}
    postcondition:
      m17: [0.30589390171921355, 0.6821049278876654]
      m27: [0.1786606613816687, 0.3313961597787739]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.4308486696804378, std: 0.12890744473019985}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0012888434143460636, std: 0.0037044415694569757}
      m27: {weight: 1.0, bias: -0.005935248830160389, std: 0.0002866704706018089}
    postcondition:
      m17: [0.30590487265580657, 0.6810356819096948]
      m27: [0.12815089607218272, 0.3127908510419267]
  teabag_hand_distance:
    pre: {mean: 0.36464816493405644, std: 0.15235758701932256}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.038368695851786955, std: 0.0093464099561633}
      m27: {weight: 0.0, bias: 0.049850477182896515, std: 0.030180747330111408}
    postcondition:
      m17: [0.2433553904112212, 0.5635814826252377]
      m27: [-0.04162050626446261, 0.14132146063025564]
  cup_kettle_distance:
    pre: {mean: 0.25728335569761623, std: 0.0513219590556973}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -5.6489918576208e-10, std: 0.0001}
      m27: {weight: 0.9984495059406837, bias: -0.03979741918617554, std: 0.001093544465089288}
    postcondition:
      m17: [0.10029302245027891, 0.38602477080238584]
      m27: [0.14756120068772538, 0.3806298971552122]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23237270042047042, std: 0.04412799744367263}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -6.655399481525492e-10, std: 0.0001}
      m27: {weight: 1.0, bias: -0.005581268272223938, std: 0.00028180524440591845}
    postcondition:
      m17: [0.08673964133188891, 0.38134234631082387]
      m27: [0.12647568833612355, 0.3159852155175296]
  cup_hand_distance:
    pre: {mean: 0.23224927294724262, std: 0.06514413294287774}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0, std: 0.0001}
      m27: {weight: 0.0, bias: 0.06723695576433521, std: 0.00017813759576514168}
    postcondition:
      m17: [0.1836557375704409, 0.3449703625893828]
      m27: [0.06654761742154602, 0.06792629410712439]
  kettle_hand_distance:
    pre: {mean: 0.30942923904181474, std: 0.05761116592361162}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 1.6593855101110223e-08, std: 0.0001}
      m27: {weight: 1.0, bias: -1.0449246486595362e-08, std: 0.0001}
    postcondition:
      m17: [0.18842454638103445, 0.47052742129774383]
      m27: [0.12679683050597518, 0.35841677198769983]
