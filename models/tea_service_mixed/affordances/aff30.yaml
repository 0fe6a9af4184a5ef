format: skilligent.affordance/1
name: aff30
action: m18
actions: [m00, m18]
action_prior: [0.3684210526315789, 0.631578947368421]
cluster:
  pattern: +00-00-00-00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 17
  primitives: {m18: 11, m00: 6}
  fixed:
    m18: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_hand_distance]
    m00: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, kettle_hand_distance]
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
    pre: {mean: 0.17124503327719764, std: 0.2283927943252467}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m00: {weight: 1.0, bias: 0.07382737499566346, std: 0.041473059518564205}
      m18: {weight: 1.0, bias: 0.00709602877767826, std: 0.0015498882480697656}
    postcondition:
      m00: [0.4023159384904653, 0.6875119706752]
      m18: [0.010101627149497923, 0.019480628258466796]
  teabag_contact:
    pre: [0.3684210526315789, 0.631578947368421]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0008326394671107411, 0.9991673605328892]
    postcondition: {m00: 0, m18: 1}
  teabag_weight:
    pre: [0.3684210526315789, 0.631578947368421]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m18:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0008326394671107411, 0.9991673605328892]
    postcondition: {m00: 0, m18: 1}
  cup_distance:
    pre: {mean: 0.2886122821942667, std: 0.06643483778664043}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m00: {weight: 1.0, bias: -0.04522011821639538, std: 0.040777319844706846}
      m18: {weight: 0.062365643252053425, bias: 0.09680418063780888, std: 0.010895958441145423}
    postcondition:
      m00: [0.18098384081522512, 0.42025433949638347]
      m18: [0.07752825862932439, 0.1481856358371711]
  cup_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m18:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m18: 0}
  cup_weight:
    pre: [0.8571428571428571, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m18:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m18: 0}
  kettle_distance:
    pre: {mean: 0.43147843113608164, std: 0.0697549450468094}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m00: {weight: 0.0, bias: 0.15112311917801477, std: 0.01834489839039147}
      m18: {weight: 0.3541083334870624, bias: 0.07598323002196351, std: 0.026339085070001652}
    postcondition:
      m00: [0.09617606351403069, 0.20607017484199885]
      m18: [0.13718889790621916, 0.34469474579896975]
  kettle_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m18:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m18: 0}
  kettle_weight:
    pre: [0.8571428571428571, 0.047619047619047616, 0.047619047619047616, 0.047619047619047616]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9957325746799431, 0.001422475106685633, 0.001422475106685633, 0.001422475106685633]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m18:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m18: 0}
  hand_distance:
    pre: {mean: 0.3560878003034099, std: 0.05123751945904893}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m00: {weight: 1.0, bias: -0.0377835033118143, std: 0.025676270182776663}
      m18: {weight: 0.0, bias: 0.2283234868385363, std: 0.02287252456431887}
    postcondition:
      m00: [0.21107127654828572, 0.36493515577835134]
      m18: [0.15968542048809137, 0.2969615531889812]
  hand_contact:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m18:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m18: 0}
  hand_weight:
    pre: [0.9473684210526315, 0.05263157894736842]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9985734664764623, 0.0014265335235378032]
      - [0.009900990099009901, 0.9900990099009901]
      m18:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m18: 0}
  teabag_cup_distance:
    pre: {mean: 0.26407368341851534, std: 0.058766463407709024}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1673858909845106e-05, std: 0.0001}
      m18: {weight: 0.0, bias: 0.10597683548095013, std: 0.011493074813533342}
    postcondition:
      m00: [0.12724460064830673, 0.43311055056111475]
      m18: [0.0716795262236617, 0.14027414473823857]
  teabag_kettle_distance:
    pre: {mean: 0.4858248661818254, std: 0.059513155681918326}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2083228480804417e-05, std: 0.0001}
      m18: {weight: 0.0, bias: 0.22732570319181553, std: 0.03499366876381355}
    postcondition:
      m00: [0.4291087451066322, 0.6161935962815714]
      m18: [0.12290563730480793, 0.33174576907882314]
  teabag_hand_distance:
    pre: {mean: 0.40274581551431193, std: 0.06123195483666619}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.4826942441385e-06, std: 0.0001}
      m18: {weight: 0.0, bias: 0.22873139230272174, std: 0.021995608441582073}
    postcondition:
      m00: [0.37500108716419334, 0.5340619359192446]
      m18: [0.16309633086752137, 0.29436645373792214]
  cup_kettle_distance:
    pre: {mean: 0.24640100060349268, std: 0.03037586484061899}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 7.99257125390825e-08, std: 0.0001}
      m18: {weight: 1.0, bias: 4.791948716619355e-09, std: 0.0001}
    postcondition:
      m00: [0.1882213616838858, 0.3188639939475365]
      m18: [0.13959517237612326, 0.34541600501129854]
  cup_hand_distance:
    pre: {mean: 0.2692233488803744, std: 0.029419390024684005}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.8880757104526118e-06, std: 0.0001}
      m18: {weight: 1.0, bias: 1.0285595506622578e-09, std: 0.0001}
    postcondition:
      m00: [0.14182457205047444, 0.38770788974331377]
      m18: [0.20376293018319505, 0.33954402044314946]
  kettle_hand_distance:
    pre: {mean: 0.32939366090789285, std: 0.030285731091775046}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -9.160215222459023e-07, std: 0.0001}
      m18: {weight: 1.0, bias: -2.715408403181579e-10, std: 0.0001}
    postcondition:
      m00: [0.2868145078277421, 0.336753161978556]
      m18: [0.23802632164180074, 0.43997071961259926]
