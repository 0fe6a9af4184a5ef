format: skilligent.affordance/1
name: aff15
action: m17
actions: [m17, m27]
action_prior: [0.6363636363636364, 0.36363636363636365]
cluster:
  pattern: 000+00-00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m17: 6, m27: 3}
  fixed:
    m17: [teabag_distance, kettle_distance, teabag_hand_distance]
    m27: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.019369146927939156, std: 0.01734199823109806}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m17: {weight: 1.0, bias: 0.0026456734067503286, std: 0.0015498882480697656}
      m27: {weight: 1.0, bias: 0.0013871954996886454, std: 0.0015498882480697656}
    postcondition:
      m17: [0.003929728784233591, 0.016983246159609132]
      m27: [0.03910507043808178, 0.04864094586824632]
  teabag_contact:
    pre: [0.36363636363636365, 0.6363636363636364]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1, m27: 0}
  teabag_weight:
    pre: [0.36363636363636365, 0.6363636363636364]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0014265335235378032, 0.9985734664764623]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 1, m27: 0}
  cup_distance:
    pre: {mean: 0.18675866807986571, std: 0.1470789580322395}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m17: {weight: 0.9852659554853612, bias: 0.014913735947036683, std: 0.0017112388178434773}
      m27: {weight: 1.0, bias: 0.008522274735708183, std: 0.0017112388178434773}
    postcondition:
      m17: [0.10133445344887751, 0.4779373972531441]
      m27: [0.005527200176616607, 0.016747396736009435]
  cup_contact:
    pre: [0.6363636363636364, 0.36363636363636365]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m17: 0, m27: 1}
  cup_weight:
    pre: [0.5384615384615384, 0.07692307692307693, 0.3076923076923077, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m27:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.002481389578163772, 0.9925558312655088, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m17: 0, m27: 2}
  kettle_distance:
    pre: {mean: 0.45276058578926726, std: 0.10895648716307439}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m17: {weight: 1.0, bias: -0.012685690993049392, std: 0.001465265879545104}
      m27: {weight: 0.9725904276862156, bias: -0.025031204139629077, std: 0.0011288154745483449}
    postcondition:
      m17: [0.2814890472884478, 0.7206379971897311]
      m27: [0.20283676697605302, 0.39053422729454756]
  kettle_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  kettle_weight:
    pre: [0.7692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m17:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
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
    pre: {mean: 0.3384626010381298, std: 0.16312385469837062}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m17: {weight: 1.0, bias: -0.03994212470878267, std: 0.007950709834781052}
      m27: {weight: 1.0, bias: -0.058344115204264434, std: 0.0017263166711147682}
    postcondition:
      m17: [0.2519456157636303, 0.5571628206597921]
      m27: [0.06287129613515606, 0.07323070800311839]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m17:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m27:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m17: 0, m27: 0}
  teabag_cup_distance:
    pre: {mean: 0.20005393709173755, std: 0.12896935559495665}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.01167883838338142, std: 0.005826106837085098}
      m27: {weight: 1.0, bias: -1.620937806196913e-06, std: 0.0001}
    postcondition:
      m17: [0.10893430535315021, 0.4734190236694634]
      m27: [0.04081627496887571, 0.041512801194235664]
  teabag_kettle_distance:
    pre: {mean: 0.444044368718009, std: 0.12130334426517538}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.009852077868353145, std: 0.004903442316496861}
      m27: {weight: 1.0, bias: -0.03414159733402552, std: 0.0021933298465186845}
    postcondition:
      m17: [0.28272683342225446, 0.7270796052661764]
      m27: [0.17626212280817527, 0.36069970598155304]
  teabag_hand_distance:
    pre: {mean: 0.32611952396096433, std: 0.18494591790204118}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: -0.03820291302392679, std: 0.009831191223087624}
      m27: {weight: 1.0, bias: -0.055918574082320566, std: 0.00041535880741387085}
    postcondition:
      m17: [0.24920295495818529, 0.5684400412289334]
      m27: [0.02701275421108075, 0.029769596920119663]
  cup_kettle_distance:
    pre: {mean: 0.2821213548674885, std: 0.05902877714243546}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 2.5126445091228078e-09, std: 0.0001}
      m27: {weight: 0.9692803923061698, bias: -0.029101694411818497, std: 0.0010683663394629567}
    postcondition:
      m17: [0.08999176990115965, 0.4276740507948066]
      m27: [0.1956204132320753, 0.38337773329419716]
  cup_hand_distance:
    pre: {mean: 0.21383714667088208, std: 0.07120356488552743}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 0.0, std: 0.0001}
      m27: {weight: 0.0, bias: 0.06765687010215184, std: 0.00014939077447837578}
    postcondition:
      m17: [0.16233803170295308, 0.35403154454336977]
      m27: [0.06704303535003392, 0.06827070485426975]
  kettle_hand_distance:
    pre: {mean: 0.31581104156142104, std: 0.052356070356638}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m17: {weight: 1.0, bias: 1.315852455700354e-08, std: 0.0001}
      m27: {weight: 1.0, bias: 7.602469080196054e-09, std: 0.0001}
    postcondition:
      m17: [0.20516964776824403, 0.4739425868080204]
      m27: [0.18289952541790216, 0.3537423226371316]
