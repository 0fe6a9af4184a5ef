format: skilligent.affordance/1
name: aff48
action: m12
actions: [m12, m21]
action_prior: [0.7441860465116279, 0.2558139534883721]
cluster:
  pattern: +00+00+00000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 43
  primitives: {m12: 31, m21: 10, m03: 2}
  fixed:
    m12: [cup_distance, kettle_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_horizontal_distance]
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
    pre: {mean: 0.30313632319692607, std: 0.17367199496834776}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m12: {weight: 0.9696346311717803, bias: 0.031755387117387686, std: 0.004786321729459112}
      m21: {weight: 0.9700586037040713, bias: 0.030768801048808553, std: 0.005400124327526998}
    postcondition:
      m12: [-0.056476091559249486, 0.8307835314140628]
      m21: [0.02118975387881815, 0.24720670514564752]
  teabag_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999687597625742, 0.0003124023742580444]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999687597625742, 0.0003124023742580444]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.19820261672692868, std: 0.06349521663137907}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m12: {weight: 1.0, bias: 0.02324151940605501, std: 0.001571591942086076}
      m21: {weight: 1.0, bias: 0.02785301731316625, std: 0.005361949635559305}
    postcondition:
      m12: [0.251925355144206, 0.2621523205245365]
      m21: [0.09391057575404307, 0.1375135417775439]
  cup_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999687597625742, 0.0003124023742580444]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  cup_weight:
    pre: [0.9130434782608695, 0.021739130434782608, 0.021739130434782608, 0.021739130434782608, 0.021739130434782608]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m12:
      - [0.9987515605493136, 0.0003121098626716605, 0.0003121098626716605, 0.0003121098626716605, 0.0003121098626716605]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m21:
      - [0.996376811594203, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755, 0.0009057971014492755]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m12: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.066216853083488, std: 0.08997787163959348}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m12: {weight: 0.013793480487685335, bias: 0.06888458852104089, std: 0.0007511858946284652}
      m21: {weight: 0.9716851581541863, bias: 0.01278751802465689, std: 0.004393218292445007}
    postcondition:
      m12: [0.06540887801502418, 0.07280998949114362]
      m21: [0.14540292825763057, 0.30957243648086524]
  kettle_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999687597625742, 0.0003124023742580444]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  kettle_weight:
    pre: [0.9333333333333333, 0.022222222222222223, 0.022222222222222223, 0.022222222222222223]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m12:
      - [0.9990633780830473, 0.0003122073056509523, 0.0003122073056509523, 0.0003122073056509523]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9972801450589303, 0.0009066183136899366, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m12: 0, m21: 0}
  hand_distance:
    pre: {mean: 0.2665849178041633, std: 0.05464512834739404}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m12: {weight: 0.9951459423014186, bias: -0.003018773479591207, std: 0.0016327628702873399}
      m21: {weight: 1.0, bias: -0.004296657270861088, std: 0.0016327628702873399}
    postcondition:
      m12: [0.11581488656318589, 0.4354592673201562]
      m21: [0.10625637703706355, 0.33505326441542255]
  hand_contact:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999687597625742, 0.0003124023742580444]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  hand_weight:
    pre: [0.9767441860465116, 0.023255813953488372]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m12:
      - [0.999687597625742, 0.0003124023742580444]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m12: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.12409987085343421, std: 0.13046724067834725}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -9.574734203676671e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 3.506509103307909e-05, std: 0.00047708039441608866}
    postcondition:
      m12: [-0.2695119920890125, 0.5738000677048938]
      m21: [0.023534780718803563, 0.050801892700128554]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0994248965974505, std: 0.14501637335372336}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -1.509859848097419e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 7.828755603694537e-05, std: 0.0002525577158655989}
    postcondition:
      m12: [-0.3373399060031281, 0.5989876477181291]
      m21: [-0.0005582663628435325, 0.004881633126450364]
  teabag_kettle_distance:
    pre: {mean: 0.3309174219569326, std: 0.14249833137914925}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -5.350092691924768e-07, std: 0.0001}
      m21: {weight: 1.0, bias: -4.0771017801355394e-05, std: 0.00026043728302953435}
    postcondition:
      m12: [-0.09782696263417512, 0.8204388553598188]
      m21: [0.1560895092668967, 0.3172516242373835]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3160158528966959, std: 0.1446824152865793}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.865678576955124e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 2.406590214731885e-05, std: 0.00018075202032541695}
    postcondition:
      m12: [-0.11709479813895113, 0.8118657854601861]
      m21: [0.13095831506695466, 0.30661198258724115]
  teabag_hand_distance:
    pre: {mean: 0.3141345394731356, std: 0.09624839927353518}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 5.8812772317077155e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00015221763513235953, std: 0.0002478035754762237}
    postcondition:
      m12: [0.00958593555346815, 0.6463446715234609]
      m21: [0.14707251476635733, 0.3951778556234461]
  cup_kettle_distance:
    pre: {mean: 0.2283632075598187, std: 0.013454995003602976}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.6746194318427373e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -3.2604740104302808e-06, std: 0.0001}
    postcondition:
      m12: [0.2181189392769251, 0.2385587607802495]
      m21: [0.14453661149125202, 0.31231771673352154]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.21888552289966512, std: 0.01398028359681352}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -3.5706708529191456e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -3.3154457002138036e-06, std: 0.0001}
    postcondition:
      m12: [0.20820080742262906, 0.2295780400830558]
      m21: [0.13172103001752172, 0.3059970614414203]
  cup_hand_distance:
    pre: {mean: 0.24324643973761395, std: 0.030514206917527566}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: 6.17478301285922e-09, std: 0.0001}
      m21: {weight: 1.0, bias: 6.354851933651484e-06, std: 0.0001}
    postcondition:
      m12: [0.15563317531095094, 0.320076320334824]
      m21: [0.1517727659323343, 0.3681613514017205]
  kettle_hand_distance:
    pre: {mean: 0.2964353363932007, std: 0.05677859009641539}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m12: {weight: 1.0, bias: -2.5139705363749673e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 6.4840413094291446e-09, std: 0.0001}
    postcondition:
      m12: [0.12582668989144757, 0.44122654482041507]
      m21: [0.17179238517466303, 0.5010967719935655]
