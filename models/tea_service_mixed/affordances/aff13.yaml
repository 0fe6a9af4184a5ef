format: skilligent.affordance/1
name: aff13
action: m13
actions: [m13, m14, m30]
action_prior: [0.5172413793103449, 0.3448275862068966, 0.13793103448275862]
cluster:
  pattern: -00+00+00+00000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 27
  primitives: {m13: 14, m14: 9, m30: 3, m15: 1}
  fixed:
    m14: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance]
    m13: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance]
    m30: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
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
    pre: {mean: 0.4026806959109178, std: 0.19985543693725116}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m13: {weight: 0.19322495112746663, bias: 0.040592575756534036, std: 0.020981166221458885}
      m14: {weight: 0.07075094789185261, bias: 0.02029696994920983, std: 0.00513267996852861}
      m30: {weight: 1.0, bias: -0.46025633439638414, std: 0.0015498882480697656}
    postcondition:
      m13: [0.08392579368651874, 0.2119198298901691]
      m14: [0.012141277612388632, 0.047773979712144386]
      m30: [0.022495578619436365, 0.033156966899408814]
  teabag_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  teabag_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  cup_distance:
    pre: {mean: 0.27263308108666384, std: 0.04388747469732838}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m13: {weight: 1.0, bias: 0.056264016056260316, std: 0.02674501142029499}
      m14: {weight: 0.9539686555810329, bias: 0.02983325605012154, std: 0.008666064629573972}
      m30: {weight: 1.0, bias: 0.011961071764876319, std: 0.0017112388178434773}
    postcondition:
      m13: [0.23185406015435117, 0.3938853240954677]
      m14: [0.12755694263583153, 0.448109543947404]
      m30: [0.3599240035786438, 0.37195715804432644]
  cup_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  cup_weight:
    pre: [0.9, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m14:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m30:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m13: 0, m14: 0, m30: 0}
  kettle_distance:
    pre: {mean: 0.2409790313508887, std: 0.19617912212514307}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m13: {weight: 1.0, bias: 0.44574510843869913, std: 0.02438222137933455}
      m14: {weight: 0.9397246347943382, bias: 0.06559232594658378, std: 0.008695639002881823}
      m30: {weight: 1.0, bias: 0.16722699172477015, std: 0.0013499517028924362}
    postcondition:
      m13: [0.4400169541700995, 0.5879482063333701]
      m14: [0.3534169871080462, 0.6661762065855641]
      m30: [0.5132042940210524, 0.5251592513141581]
  kettle_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  kettle_weight:
    pre: [0.9, 0.03333333333333333, 0.03333333333333333, 0.03333333333333333]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m13:
      - [0.9980039920159681, 0.0006653359946773121, 0.0006653359946773121, 0.0006653359946773121]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m14:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m30:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m13: 0, m14: 0, m30: 0}
  hand_distance:
    pre: {mean: 0.32431687587339425, std: 0.05975981563004383}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m13: {weight: 0.0, bias: 0.394460514646358, std: 0.04465982941625521}
      m14: {weight: 0.7570068787852475, bias: 0.1463740375937321, std: 0.016928475718222702}
      m30: {weight: 1.0, bias: 0.0909470186858135, std: 0.0017263166711147682}
    postcondition:
      m13: [0.2609990299389475, 0.5279219993537685]
      m14: [0.3139150070245543, 0.5488516822367365]
      m30: [0.41773853144922474, 0.4305496598940873]
  hand_contact:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  hand_weight:
    pre: [0.9642857142857143, 0.03571428571428571]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m13:
      - [0.9993337774816788, 0.0006662225183211193]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m30:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m13: 0, m14: 0, m30: 0}
  teabag_cup_distance:
    pre: {mean: 0.3111539921285748, std: 0.04106493923299682}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.045603273087749e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -3.041180093165612e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -1.3578425067994893e-05, std: 0.0001}
    postcondition:
      m13: [0.24673457917851985, 0.3783960842459334]
      m14: [0.13339255644724357, 0.4465080698040005]
      m30: [0.36780884760550425, 0.36840571431909463]
  teabag_kettle_distance:
    pre: {mean: 0.5273677660359458, std: 0.03407580015950207}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -1.0848401811242819e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -3.0983372699750552e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -1.4646475471669085e-05, std: 0.0001}
    postcondition:
      m13: [0.4773685578503519, 0.5960866062834507]
      m14: [0.3610605029631844, 0.6667808972591038]
      m30: [0.5236568082908019, 0.5242537016495149]
  teabag_hand_distance:
    pre: {mean: 0.44303097582312884, std: 0.028340867785541967}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -5.625971200636951e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -2.592968494659805e-06, std: 0.0001}
      m30: {weight: 1.0, bias: -9.357985246094547e-06, std: 0.0001}
    postcondition:
      m13: [0.3717380182847182, 0.5180878970703129]
      m14: [0.32709528530981996, 0.5584213067058348]
      m30: [0.43472463961290675, 0.4353214441048824]
  cup_kettle_distance:
    pre: {mean: 0.22552044610730293, std: 0.007448575422847575}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: -3.204607347738277e-08, std: 0.0001}
      m14: {weight: 1.0, bias: -9.530493160091346e-09, std: 0.0001}
      m30: {weight: 1.0, bias: 1.409277561870148e-07, std: 0.0001}
    postcondition:
      m13: [0.22289701601681064, 0.23366248694327638]
      m14: [0.22135270699819606, 0.23418880533027417]
      m30: [0.2055943257318998, 0.20619111490473588]
  cup_hand_distance:
    pre: {mean: 0.24866488863957129, std: 0.028735385605743444}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 0.0, std: 0.0001}
      m14: {weight: 1.0, bias: 0.0, std: 0.0001}
      m30: {weight: 1.0, bias: -1.9251078490489792e-06, std: 0.0001}
    postcondition:
      m13: [0.15503066675817045, 0.3345645412164847]
      m14: [0.1626177068802634, 0.35089897102412]
      m30: [0.24213154638458007, 0.24272833555741613]
  kettle_hand_distance:
    pre: {mean: 0.3065682680996318, std: 0.054984232850087675}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m13: {weight: 1.0, bias: 1.4582539158346032e-08, std: 0.0001}
      m14: {weight: 1.0, bias: -1.8189807592260285e-09, std: 0.0001}
      m30: {weight: 1.0, bias: -6.176172364646959e-07, std: 0.0001}
    postcondition:
      m13: [0.15547780349911516, 0.43931671104671494]
      m14: [0.12939758042663782, 0.45890733298659825]
      m30: [0.38631480319460365, 0.38691159236743977]
