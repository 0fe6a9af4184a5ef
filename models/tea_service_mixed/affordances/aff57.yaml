format: skilligent.affordance/1
name: aff57
action: m05
actions: [m05, m09]
action_prior: [0.6923076923076923, 0.3076923076923077]
cluster:
  pattern: -00-00000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 15
  primitives: {m05: 8, m09: 3, m22: 1, m14: 1, m19: 1, m23: 1}
  fixed:
    m05: [cup_distance, kettle_distance, hand_distance, cup_kettle_distance]
    m09: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.3294986212234733, std: 0.11057333023032447}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m05: {weight: 0.9893549081462119, bias: -0.015975644413597508, std: 0.008596321475226775}
      m09: {weight: 0.3624624328541012, bias: 0.1320574231154237, std: 0.0015498882480697656}
    postcondition:
      m05: [-0.04872463264007432, 0.6988649291735713]
      m09: [0.1890015062176837, 0.28455918367588273]
  teabag_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  teabag_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  cup_distance:
    pre: {mean: 0.2239038747397456, std: 0.047375004692049576}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m05: {weight: 0.06770281356233383, bias: 0.15566399592963517, std: 0.0017112388178434773}
      m09: {weight: 1.0, bias: -0.059045104435512495, std: 0.0028553506408328464}
    postcondition:
      m05: [0.16124574599935165, 0.1767413529794482]
      m09: [0.23180707682656795, 0.2420201794736073]
  cup_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  cup_weight:
    pre: [0.8, 0.06666666666666667, 0.06666666666666667, 0.06666666666666667]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m05:
      - [0.9966777408637875, 0.001107419712070875, 0.001107419712070875, 0.001107419712070875]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m09:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 0, m09: 0}
  kettle_distance:
    pre: {mean: 0.015141803609025027, std: 0.0011288154745483449}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m05: {weight: 1.0, bias: -0.001596965307105374, std: 0.0011288154745483449}
      m09: {weight: 1.0, bias: -0.0002759399676548607, std: 0.0011288154745483449}
    postcondition:
      m05: [0.008674560622723957, 0.018022861653191016]
      m09: [0.011906328082631272, 0.018871410741240623]
  kettle_contact:
    pre: [0.07692307692307693, 0.9230769230769231]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0011098779134295228, 0.9988901220865705]
      m09:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m05: 1, m09: 1}
  kettle_weight:
    pre: [0.06666666666666667, 0.26666666666666666, 0.06666666666666667, 0.6]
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
      - [0.001107419712070875, 0.001107419712070875, 0.001107419712070875, 0.9966777408637875]
      m09:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.9925558312655088, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m05: 3, m09: 1}
  hand_distance:
    pre: {mean: 0.20624356100176425, std: 0.029105461539963705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m05: {weight: 1.0, bias: -0.0013285885057766865, std: 0.0045832027872733175}
      m09: {weight: 1.0, bias: -0.0015572668191195516, std: 0.004720959832769886}
    postcondition:
      m05: [0.09762578148095818, 0.29446391933124366]
      m09: [0.22318847437496311, 0.23349143180305518]
  hand_contact:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  hand_weight:
    pre: [0.9230769230769231, 0.07692307692307693]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m05:
      - [0.9988901220865705, 0.0011098779134295228]
      - [0.009900990099009901, 0.9900990099009901]
      m09:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m05: 0, m09: 0}
  teabag_cup_distance:
    pre: {mean: 0.14036705550746476, std: 0.1252058830523643}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -0.00010543738619641849, std: 0.00026677098965085903}
      m09: {weight: 1.0, bias: -1.370421936867927e-07, std: 0.0001}
    postcondition:
      m05: [-0.19525993094921187, 0.5551929055181449]
      m09: [0.016997123768365357, 0.051977410958453055]
  teabag_kettle_distance:
    pre: {mean: 0.3150358740800644, std: 0.11077170816953114}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -0.01691852947657124, std: 0.00893912450163651}
      m09: {weight: 1.0, bias: -0.05002423632070258, std: 0.02920425719975886}
    postcondition:
      m05: [-0.06460923333046875, 0.691672969920485]
      m09: [0.18087725094421703, 0.26693523155309334]
  teabag_hand_distance:
    pre: {mean: 0.33465949600476974, std: 0.1373402957646749}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -0.00021901449555569372, std: 0.0006030701289343434}
      m09: {weight: 1.0, bias: -1.0033606664868373e-06, std: 0.0001}
    postcondition:
      m05: [0.015843441751822562, 0.7571790953603887]
      m09: [0.11146675353574577, 0.28013936750237234]
  cup_kettle_distance:
    pre: {mean: 0.20910010262990927, std: 0.04722934519211267}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 0.0, bias: 0.15616245681024932, std: 0.003324037224771641}
      m09: {weight: 0.0, bias: 0.22368108663786082, std: 0.0003475477477011611}
    postcondition:
      m05: [0.14623473686696967, 0.16609017675352897]
      m09: [0.22256145290206192, 0.22480072037365972]
  cup_hand_distance:
    pre: {mean: 0.23631325738268136, std: 0.047669527682223996}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: -5.452087508392434e-06, std: 0.0001}
      m09: {weight: 1.0, bias: 1.336092499970576e-07, std: 0.0001}
    postcondition:
      m05: [0.10646009091028402, 0.3954860463500048]
      m09: [0.19675919170597136, 0.19765285249137707]
  kettle_hand_distance:
    pre: {mean: 0.20185603924569973, std: 0.028641094973954197}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m05: {weight: 1.0, bias: 0.0009086768344538469, std: 0.0038396131577931526}
      m09: {weight: 1.0, bias: 0.0052191294489633095, std: 0.004722991488179129}
    postcondition:
      m05: [0.09326626733861185, 0.2995997863881251]
      m09: [0.21822825441225233, 0.22969109213326053]
