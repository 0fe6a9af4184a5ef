format: skilligent.affordance/1
name: aff47
action: m07
actions: [m06, m07]
action_prior: [0.5, 0.5]
cluster:
  pattern: +00+0000-000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 6
  primitives: {m07: 3, m06: 3}
  fixed:
    m07: [teabag_distance, cup_distance, kettle_distance, teabag_kettle_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m06: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.22250647086364492, std: 0.05693231715377878}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m06: {weight: 1.0, bias: 0.03517982206783107, std: 0.0075850562548903325}
      m07: {weight: 0.9369634564996252, bias: 0.029681661760818333, std: 0.0022973458423949018}
    postcondition:
      m06: [0.08877096467598489, 0.3431171750136191]
      m07: [0.15958872664609075, 0.39495733619395074]
  teabag_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_distance:
    pre: {mean: 0.18286524433754825, std: 0.017995092104809936}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m06: {weight: 1.0, bias: 0.03306274915784121, std: 0.001571591942086076}
      m07: {weight: 1.0, bias: 0.013731746460637684, std: 0.0027341102099902965}
    postcondition:
      m06: [0.19467031291339962, 0.20438074725196095]
      m07: [0.20223003287155364, 0.22376887555023647]
  cup_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  cup_weight:
    pre: [0.6363636363636364, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m06:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m07:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m06: 0, m07: 0}
  kettle_distance:
    pre: {mean: 0.014541399109238162, std: 0.0015618488783634445}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m06: {weight: 1.0, bias: 0.0025223921741677514, std: 0.0006798201127340255}
      m07: {weight: 1.0, bias: -6.576814869407172e-05, std: 0.0006798201127340255}
    postcondition:
      m06: [0.013505544843955716, 0.017820216924792052]
      m07: [0.013712013985449432, 0.018041068733702814]
  kettle_contact:
    pre: [0.125, 0.875]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
      m07:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.002493765586034913, 0.9975062344139651]
    postcondition: {m06: 1, m07: 1}
  kettle_weight:
    pre: [0.1, 0.1, 0.4, 0.4]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m06:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.002481389578163772, 0.002481389578163772, 0.7468982630272953, 0.2481389578163772]
      m07:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.002481389578163772, 0.7468982630272953, 0.2481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m06: 2, m07: 1}
  hand_distance:
    pre: {mean: 0.21780307216289477, std: 0.030266115919529775}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m06: {weight: 1.0, bias: -0.0030840587522766396, std: 0.0016327628702873399}
      m07: {weight: 0.9572885151865409, bias: 0.012963631276530782, std: 0.0016327628702873399}
    postcondition:
      m06: [0.20062726140651982, 0.2233026603171125]
      m07: [0.08622554126775878, 0.3619753261434485]
  hand_contact:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  hand_weight:
    pre: [0.875, 0.125]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m06:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m07:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m06: 0, m07: 0}
  teabag_cup_distance:
    pre: {mean: 0.06880317492351, std: 0.0721300539269815}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.3140784481853926e-07, std: 0.0001}
      m07: {weight: 1.0, bias: -3.383426487237051e-06, std: 0.0001}
    postcondition:
      m06: [0.0233019204588628, 0.053151727298414914]
      m07: [-0.20636434201654896, 0.40511636428464715]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.037092767833988155, std: 0.08515974166935618}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 1.4717432311329558e-06, std: 0.0001}
      m07: {weight: 1.0, bias: -3.4250454511947893e-06, std: 0.0001}
    postcondition:
      m06: [-0.000782503053807883, 0.004418438956614166]
      m07: [-0.2912604741914208, 0.4359917030201271]
  teabag_kettle_distance:
    pre: {mean: 0.21106758610221296, std: 0.059249311968281905}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: 0.03446315223161023, std: 0.008830424154239888}
      m07: {weight: 1.0, bias: 0.012832853963025479, std: 0.004181532522932648}
    postcondition:
      m06: [0.07473600612594972, 0.33061852570778244]
      m07: [0.13482161702440085, 0.3986862079399902]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.08879028426347728, std: 0.07215064748484648}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.009214754372633348, std: 0.002944542956558931}
      m07: {weight: 1.0, bias: 0.0006991979832286348, std: 0.00035952736239401237}
    postcondition:
      m06: [0.00028032529308720695, 0.018149183452179488]
      m07: [-0.2611923910074615, 0.4106367583503733]
  teabag_hand_distance:
    pre: {mean: 0.308114598075507, std: 0.09071825216744833}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -1.976585170649729e-05, std: 0.0001}
      m07: {weight: 1.0, bias: -1.8157369478614498e-06, std: 0.0001}
    postcondition:
      m06: [0.19571353488138446, 0.35963427047387553]
      m07: [-0.05738387383292787, 0.7344512976023875]
  cup_kettle_distance:
    pre: {mean: 0.16994132898131484, std: 0.017612480749680044}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.18621172639818462, std: 0.0001243712636274056}
      m07: {weight: 1.0, bias: 0.013715938333950572, std: 0.0032857552674339895}
    postcondition:
      m06: [0.18564094707239887, 0.18678250572397037]
      m07: [0.18971741982838464, 0.20971554855218694]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.05568490285258404, std: 0.051995975704716965}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 0.0, bias: 0.009632846046229228, std: 0.002578043027199964}
      m07: {weight: 1.0, bias: 0.0005221280409244503, std: 0.0004948610595481054}
    postcondition:
      m06: [0.001807722398754692, 0.017457969693703765]
      m07: [-0.005420093158998818, 0.023072866581208922]
  cup_hand_distance:
    pre: {mean: 0.2640620764753108, std: 0.03690931026410951}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -2.0501536838561188e-07, std: 0.0001}
      m07: {weight: 1.0, bias: -4.406330134099079e-09, std: 0.0001}
    postcondition:
      m06: [0.26494455260878114, 0.2655514475325874]
      m07: [0.0861150816749815, 0.4396368052414962]
  kettle_hand_distance:
    pre: {mean: 0.2166906503067163, std: 0.031334398422650615}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m06: {weight: 1.0, bias: -0.008138225722914755, std: 0.0007851814722539606}
      m07: {weight: 1.0, bias: 0.0028932768868190906, std: 0.0019486489564716457}
    postcondition:
      m06: [0.197232526364144, 0.21723285975776513]
      m07: [0.07709430742238477, 0.36471301001038003]
