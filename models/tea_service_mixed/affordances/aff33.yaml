format: skilligent.affordance/1
name: aff33
action: m09
actions: [m09, m22]
action_prior: [0.7142857142857143, 0.2857142857142857]
cluster:
  pattern: -00-00000+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 21
  primitives: {m09: 14, m22: 5, m14: 2}
  fixed:
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m22: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, cup_hand_distance]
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
    pre: {mean: 0.2705810817335988, std: 0.09638604447202712}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m09: {weight: 0.3921165599343176, bias: 0.12060158264675766, std: 0.0016902735538046332}
      m22: {weight: 0.19298490018605735, bias: 0.009370623486823697, std: 0.0061566436754409365}
    postcondition:
      m09: [0.20977982935918485, 0.2843148653832087]
      m22: [-0.003968419891813686, 0.07106880964138962]
  teabag_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  teabag_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  cup_distance:
    pre: {mean: 0.24910005554237008, std: 0.08524406703697138}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m09: {weight: 1.0, bias: -0.06230522180769316, std: 0.0021335203745899488}
      m22: {weight: 0.0, bias: 0.003355177132068328, std: 0.004070291442304292}
    postcondition:
      m09: [0.23077803494575463, 0.24064365043701283]
      m22: [-0.010700095198850674, 0.01741044946298733]
  cup_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  cup_weight:
    pre: [0.8333333333333334, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664, 0.041666666666666664]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m09:
      - [0.9973404255319149, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767, 0.0006648936170212767]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m22:
      - [0.9933774834437088, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m09: 0, m22: 0}
  kettle_distance:
    pre: {mean: 0.07166596644856935, std: 0.09633567323326728}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m09: {weight: 1.0, bias: -0.00018784302814126328, std: 0.0006798201127340255}
      m22: {weight: 1.0, bias: -0.00035698886651809315, std: 0.0013580665411042872}
    postcondition:
      m09: [0.013176287765389207, 0.01771130635981296]
      m22: [0.2240473758161434, 0.23236280695179037]
  kettle_contact:
    pre: [0.2857142857142857, 0.7142857142857143]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0006662225183211193, 0.9993337774816788]
      m22:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 1, m22: 0}
  kettle_weight:
    pre: [0.2608695652173913, 0.6521739130434783, 0.043478260869565216, 0.043478260869565216]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.0006653359946773121, 0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m22:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 1, m22: 0}
  hand_distance:
    pre: {mean: 0.22874887484720788, std: 0.047562903708642204}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m09: {weight: 1.0, bias: 0.06328459953310984, std: 0.025941726656335942}
      m22: {weight: 0.9293111883658703, bias: 0.07469782574780483, std: 0.011086790916576595}
    postcondition:
      m09: [0.21621037558544182, 0.4193349933818266]
      m22: [0.1649309004733115, 0.27567200726474095]
  hand_contact:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  hand_weight:
    pre: [0.9523809523809523, 0.047619047619047616]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  teabag_cup_distance:
    pre: {mean: 0.037857637927255904, std: 0.0049238233215085705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 1.0872365280499365e-07, std: 0.0001}
      m22: {weight: 1.0, bias: -0.001108714062381238, std: 0.0018710028354287566}
    postcondition:
      m09: [0.025785443170909757, 0.05104158666930141]
      m22: [0.008575814333108372, 0.06180973108913844]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0023413512574861285, std: 0.0010332893697775536}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 1.327243605300405e-06, std: 0.0001}
      m22: {weight: 1.0, bias: -7.618382925344744e-05, std: 0.0003874974699692395}
    postcondition:
      m09: [-0.0008520343518953195, 0.005610949469517229]
      m22: [-0.0011394780454540643, 0.005463850178690076]
  teabag_kettle_distance:
    pre: {mean: 0.28872616039976, std: 0.04184844210035025}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.23324828203021677, std: 0.011335518110729303}
      m22: {weight: 1.0, bias: 7.15067450831608e-05, std: 0.0001}
    postcondition:
      m09: [0.19889060741005754, 0.267605956650376]
      m22: [0.19850682738511696, 0.2743695368462241]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.06590218834826582, std: 0.09518000179632403}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.2095057140056256, std: 0.002197673578737419}
      m22: {weight: 1.0, bias: -0.0001308190348280891, std: 0.00019233141951236025}
    postcondition:
      m09: [0.20283136173638322, 0.21618006627486797]
      m22: [0.21574206495939088, 0.225496102406428]
  teabag_hand_distance:
    pre: {mean: 0.2602186924407697, std: 0.033274812970675124}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -4.77217910793296e-06, std: 0.0001}
      m22: {weight: 1.0, bias: 0.0003099189578849804, std: 0.00041484813958218695}
    postcondition:
      m09: [0.1812549855133682, 0.3590888410635573]
      m22: [0.1444689555240643, 0.32082350632316026]
  cup_kettle_distance:
    pre: {mean: 0.26874579349566136, std: 0.024554866341209288}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.222441931540209, std: 0.00043487827508887565}
      m22: {weight: 1.0, bias: -4.383404317997997e-06, std: 0.0001}
    postcondition:
      m09: [0.22105598826241968, 0.22382787481799832]
      m22: [0.22437903378881427, 0.2334947654633345]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.06518434343860113, std: 0.09487584848027317}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.0, bias: 0.20971490505109694, std: 0.0003344777334886564}
      m22: {weight: 1.0, bias: -1.1711713450895943e-05, std: 0.0001}
    postcondition:
      m09: [0.20861430276476983, 0.21081550733742405]
      m22: [0.21476938092503883, 0.22424670916898504]
  cup_hand_distance:
    pre: {mean: 0.24578971077476675, std: 0.028838254478017928}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 2.385799145941471e-08, std: 0.0001}
      m22: {weight: 1.0, bias: -3.596963687223509e-05, std: 0.0001}
    postcondition:
      m09: [0.1700544333419451, 0.3383652139667334]
      m22: [0.17019158908686613, 0.27416339466806894]
  kettle_hand_distance:
    pre: {mean: 0.24999136494335317, std: 0.03465368569755199}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: 0.0671263745187891, std: 0.024283353622335368}
      m22: {weight: 1.0, bias: -3.82613112637209e-08, std: 0.0001}
    postcondition:
      m09: [0.2140937586481393, 0.41289631875948263]
      m22: [0.06866836522917788, 0.45160141238156115]
