format: skilligent.affordance/1
name: aff57
action: m05
actions: [m05, m09]
action_prior: [0.6363636363636364, 0.36363636363636365]
cluster:
  pattern: -00-00000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 11
  primitives: {m05: 6, m09: 3, m22: 1, m23: 1}
  fixed:
    m05: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance, cup_kettle_horizontal_distance]
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.2817197093451223, std: 0.09683360461498693}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m05: {weight: 0.9887556207626275, bias: -0.017096683600059337, std: 0.012194190086520803}
      m09: {weight: 0.3893375464971238, bias: 0.12496136061582346, std: 0.0016902735538046332}
    postcondition:
      m05: [-0.10111478797212459, 0.6169032282888568]
      m09: [0.18537978677145275, 0.28951991340462724]
  teabag_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  teabag_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  cup_distance:
    pre: {mean: 0.227023332188261, std: 0.05283926546536363}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m05: {weight: 0.052960076728724666, bias: 0.15857982587175448, std: 0.001571591942086076}
      m09: {weight: 1.0, bias: -0.05905776864667158, std: 0.0029210789148381338}
    postcondition:
      m05: [0.16193366163425857, 0.17562073745846804]
      m09: [0.23215180267838945, 0.24167938271810888]
  cup_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  cup_weight:
    pre: [0.7142857142857143, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142, 0.07142857142857142]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m05:
      - [0.994318181818182, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457, 0.0014204545454545457]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m09:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m05: 0, m09: 0}
  kettle_distance:
    pre: {mean: 0.015119573733061963, std: 0.0006798201127340255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m05: {weight: 1.0, bias: -0.0014853852843540805, std: 0.0006798201127340255}
      m09: {weight: 1.0, bias: -0.0001740065471850545, std: 0.0006798201127340255}
    postcondition:
      m05: [0.01017980256734813, 0.016719119901797152]
      m09: [0.012803677199583106, 0.01782636602871169]
  kettle_contact:
    pre: [0.09090909090909091, 0.9090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
      m09:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m05: 1, m09: 1}
  kettle_weight:
    pre: [0.07692307692307693, 0.3076923076923077, 0.07692307692307693, 0.5384615384615384]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.001422475106685633, 0.001422475106685633, 0.001422475106685633, 0.995732574679943]
      m09:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.9925558312655088, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 3, m09: 1}
  hand_distance:
    pre: {mean: 0.20257609000441604, std: 0.033122344270774415}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m05: {weight: 1.0, bias: -0.0003423848322853436, std: 0.0040986459455472635}
      m09: {weight: 1.0, bias: -0.001561032755808674, std: 0.004768383783489118}
    postcondition:
      m05: [0.08147905581322258, 0.29566279019817326]
      m09: [0.2233912100959693, 0.23329003306697632]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.08485526984650302, std: 0.10078482050403555}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -2.695770733861467e-06, std: 0.0001}
      m09: {weight: 1.0, bias: 2.709273326286417e-07, std: 0.0001}
    postcondition:
      m05: [-0.24789168076307128, 0.4680235147211333]
      m09: [0.016951175747586998, 0.051906534187036814]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.05807195495588115, std: 0.11328522104407937}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -3.3511435510671266e-06, std: 0.0001}
      m09: {weight: 1.0, bias: 3.203957245634844e-09, std: 0.0001}
    postcondition:
      m05: [-0.31641152710521814, 0.4890645796974187]
      m09: [-0.0010254936223316523, 0.004137720006927661]
  teabag_kettle_distance:
    pre: {mean: 0.2671628248950213, std: 0.0967486900955051}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -0.01805933854628636, std: 0.01289396504461324}
      m09: {weight: 0.0, bias: 0.22465204759146093, std: 0.01542585581518723}
    postcondition:
      m05: [-0.11772071810363227, 0.6089657219066514]
      m09: [0.17789833432898555, 0.2714057608539363]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.1265610714679268, std: 0.13905891234557435}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.002521708238349995, std: 0.0016869911186014805}
      m09: {weight: 0.0, bias: 0.21099203039231293, std: 0.0007694273556428059}
    postcondition:
      m05: [-0.22076676751186378, 0.5984512203151853]
      m09: [0.20862103423333855, 0.2133630265512873]
  teabag_hand_distance:
    pre: {mean: 0.2831543806489678, std: 0.12331314247424072}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -5.861910416238292e-07, std: 0.0001}
      m09: {weight: 1.0, bias: 6.267241662027967e-07, std: 0.0001}
    postcondition:
      m05: [-0.06820016331079531, 0.7227985499388045]
      m09: [0.11405682750127691, 0.275671591820677]
  cup_kettle_distance:
    pre: {mean: 0.21232155843433348, std: 0.052689398720824204}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.0, bias: 0.15601181461168878, std: 0.002573713289165582}
      m09: {weight: 0.0, bias: 0.2237441514768471, std: 0.000555062555945767}
    postcondition:
      m05: [0.1481997935393739, 0.16382383568400366]
      m09: [0.22200815824701217, 0.225480144706682]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.07079471546487918, std: 0.04818708177543459}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.0025052364390316315, std: 0.0016735892760332508}
      m09: {weight: 0.0, bias: 0.20986676877335986, std: 0.0005740216651206103}
    postcondition:
      m05: [0.09426632145630515, 0.11645058789672386]
      m09: [0.20807503812340902, 0.2116584994233107]
  cup_hand_distance:
    pre: {mean: 0.2307595911658576, std: 0.04580811937478941}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 4.5549235651772456e-08, std: 0.0001}
      m09: {weight: 1.0, bias: -2.120738975171695e-08, std: 0.0001}
    postcondition:
      m05: [0.10080550993646961, 0.3942703265919909]
      m09: [0.19674860223264035, 0.1976574114877474]
  kettle_hand_distance:
    pre: {mean: 0.19854203051565034, std: 0.031004228130564294}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.001586150663926043, std: 0.003678529088436996}
      m09: {weight: 1.0, bias: 0.005122393708738154, std: 0.004551735911090764}
    postcondition:
      m05: [0.07856884714469774, 0.30134807934708663]
      m09: [0.2181705120014556, 0.22983720818205816]
