format: skilligent.affordance/1
name: aff44
action: m03
actions: [m03, m21]
action_prior: [0.7647058823529411, 0.23529411764705882]
cluster:
  pattern: +00+00000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 15
  primitives: {m03: 12, m21: 3}
  fixed:
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, cup_hand_distance, kettle_hand_distance]
    m03: [cup_distance, kettle_distance, cup_hand_distance]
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
    pre: {mean: 0.3692749030994304, std: 0.17366879685308365}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m03: {weight: 0.9430076793045116, bias: 0.07248819436090807, std: 0.009363034844805697}
      m21: {weight: 1.0, bias: 0.03296647960458282, std: 0.0016902735538046332}
    postcondition:
      m03: [0.14017359146122027, 0.8257287385772063]
      m21: [0.0012046876073691093, 0.2753171491514912]
  teabag_contact:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  teabag_weight:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.2446742587448642, std: 0.0944387828797713}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m03: {weight: 0.8847617137997812, bias: 0.09212110307498082, std: 0.007619982727377328}
      m21: {weight: 1.0, bias: 0.03387375107304827, std: 0.001571591942086076}
    postcondition:
      m03: [0.19631106528898037, 0.49041642945121133]
      m21: [0.10689987162154478, 0.13585860593401872]
  cup_contact:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  cup_weight:
    pre: [0.8, 0.05, 0.05, 0.05, 0.05]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.9969325153374233, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718, 0.0007668711656441718]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m21:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m03: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.05030225457801165, std: 0.08055369528115698}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m03: {weight: 1.0, bias: 0.00045427599871745083, std: 0.0006798201127340255}
      m21: {weight: 0.8659780408171484, bias: 0.028696994423717277, std: 0.0006798201127340255}
    postcondition:
      m03: [0.008087043872953826, 0.015818984864421994]
      m21: [0.165194864072192, 0.24814436405279436]
  kettle_contact:
    pre: [0.23529411764705882, 0.7647058823529411]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0007686395080707148, 0.9992313604919293]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m21: 0}
  kettle_weight:
    pre: [0.21052631578947367, 0.05263157894736842, 0.05263157894736842, 0.6842105263157895]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0007674597083653109, 0.0007674597083653109, 0.0007674597083653109, 0.9976976208749041]
      m21:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 3, m21: 0}
  hand_distance:
    pre: {mean: 0.33329850322935506, std: 0.07295812843656943}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m03: {weight: 0.9681159999231235, bias: 0.013167183727966686, std: 0.002801405266086288}
      m21: {weight: 0.8685277797463165, bias: 0.025941961151761256, std: 0.0016327628702873399}
    postcondition:
      m03: [0.22814869605154875, 0.49960826164935446]
      m21: [0.1617723027960951, 0.267827288625845]
  hand_contact:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  hand_weight:
    pre: [0.9411764705882353, 0.058823529411764705]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9992313604919293, 0.0007686395080707148]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.14789805602452516, std: 0.14366849139984528}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -8.593909760428476e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 0.0005170393370886676, std: 0.0013834213511485902}
    postcondition:
      m03: [-0.2749763653899232, 0.6260239620314211]
      m21: [0.020799170005179238, 0.05495633107017414]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.12656339507044848, std: 0.1587282113555344}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -8.004935800112219e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 4.0721576214753394e-05, std: 0.0001}
    postcondition:
      m03: [-0.33855537648046313, 0.6537885654385864]
      m21: [-0.0019220739039967475, 0.006640672442017237]
  teabag_kettle_distance:
    pre: {mean: 0.3908914727104051, std: 0.1374318976110579}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.04428242886332848, std: 0.01205799035013833}
      m21: {weight: 1.0, bias: -0.00035117106189164193, std: 0.00024137132077493994}
    postcondition:
      m03: [0.13178082718980055, 0.8226743832261599]
      m21: [0.14927544153682804, 0.2953755326862257]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3789885583166958, std: 0.13815981301965238}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0027194454074481547, std: 0.002992711921308736}
      m21: {weight: 1.0, bias: -0.00015087935291524524, std: 0.0001}
    postcondition:
      m03: [0.061823326918932386, 0.7779257389891023]
      m21: [0.1573708554346212, 0.2514611421347831]
  teabag_hand_distance:
    pre: {mean: 0.3152166022046067, std: 0.10284795487498348}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 2.1384268781542612e-06, std: 0.0001}
      m21: {weight: 1.0, bias: -0.00038540293062744313, std: 0.0004330802316395731}
    postcondition:
      m03: [-0.010397921070369909, 0.6644762211120689]
      m21: [0.14266998637465922, 0.39242913705838134]
  cup_kettle_distance:
    pre: {mean: 0.26798894101047355, std: 0.055976648044328205}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.8879080648640479, bias: 0.08670929106846458, std: 0.00834920061355138}
      m21: {weight: 1.0, bias: -2.2293599292982913e-05, std: 0.0001}
    postcondition:
      m03: [0.18711695833148212, 0.48567327216694534]
      m21: [0.166733245009984, 0.263456830417507]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2594505962049399, std: 0.05776033157338034}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0028123776121037635, std: 0.002947012792066319}
      m21: {weight: 1.0, bias: -2.1987547962500537e-05, std: 0.0001}
    postcondition:
      m03: [0.10022079029553072, 0.4402703917995536]
      m21: [0.1543611555075764, 0.2556370821687298]
  cup_hand_distance:
    pre: {mean: 0.24005882620502217, std: 0.025932057449117578}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -3.5687865429049705e-08, std: 0.0001}
      m21: {weight: 1.0, bias: 1.0566854830566333e-05, std: 0.0001}
    postcondition:
      m03: [0.15774908932161602, 0.3143769270406054]
      m21: [0.18461216505359915, 0.32749287975447494]
  kettle_hand_distance:
    pre: {mean: 0.36864090898624396, std: 0.04071157138967171}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.0028891362142873106, std: 0.00322160440308675}
      m21: {weight: 1.0, bias: -1.1321339680551526e-08, std: 0.0001}
    postcondition:
      m03: [0.22741123599579388, 0.4966655883649112]
      m21: [0.36711983206025894, 0.39986884800238226]
