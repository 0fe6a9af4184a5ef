format: skilligent.affordance/1
name: aff09
action: m09
actions: [m09, m22]
action_prior: [0.5757575757575758, 0.42424242424242425]
cluster:
  pattern: -00-00-00+00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 31
  primitives: {m09: 18, m22: 13}
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002472717351181521}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0015947032180664686}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3, 4]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0003984213207681605}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0018375466267085713}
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
    pre: {mean: 0.2628546594516335, std: 0.0927478355508315}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m09: {weight: 0.7943136361401817, bias: 0.010240402045165957, std: 0.01814349164096553}
      m22: {weight: 0.07370970613643857, bias: 0.028040004133490816, std: 0.006494018022234871}
    postcondition:
      m09: [0.19104404374609785, 0.3643800409323533]
      m22: [0.016945916405259446, 0.06280397766910337]
  teabag_contact:
    pre: [0.9696969696969697, 0.030303030303030304]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  teabag_weight:
    pre: [0.9696969696969697, 0.030303030303030304]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  cup_distance:
    pre: {mean: 0.24383776744365934, std: 0.09438021654733764}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m09: {weight: 1.0, bias: -0.0535640451956422, std: 0.013435107729993862}
      m22: {weight: 0.0, bias: 0.001628233991084032, std: 0.0015947032180664686}
    postcondition:
      m09: [0.17246336833681541, 0.3619985372863438]
      m22: [-0.0032272981622590066, 0.006483766144427071]
  cup_contact:
    pre: [0.9696969696969697, 0.030303030303030304]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  cup_weight:
    pre: [0.8888888888888888, 0.027777777777777776, 0.027777777777777776, 0.027777777777777776, 0.027777777777777776]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m09:
      - [0.9978991596638652, 0.0005252100840336133, 0.0005252100840336133, 0.0005252100840336133, 0.0005252100840336133]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m22:
      - [0.9971509971509972, 0.0007122507122507123, 0.0007122507122507123, 0.0007122507122507123, 0.0007122507122507123]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m09: 0, m22: 0}
  kettle_distance:
    pre: {mean: 0.1736149270603014, std: 0.051395305332611996}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m09: {weight: 0.0, bias: 0.015604330075047211, std: 0.0036517674207737125}
      m22: {weight: 1.0, bias: -0.006310964776710634, std: 0.0034574283966509398}
    postcondition:
      m09: [0.004578706881519061, 0.02662995326857536]
      m22: [0.19255519211364475, 0.25670904409514145]
  kettle_contact:
    pre: [0.9696969696969697, 0.030303030303030304]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  kettle_weight:
    pre: [0.9142857142857143, 0.02857142857142857, 0.02857142857142857, 0.02857142857142857]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m09:
      - [0.9984235417761427, 0.0005254860746190225, 0.0005254860746190225, 0.0005254860746190225]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m22:
      - [0.9978617248752674, 0.0007127583749109052, 0.0007127583749109052, 0.0007127583749109052]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m09: 0, m22: 0}
  hand_distance:
    pre: {mean: 0.28114213171567914, std: 0.07112394667267427}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m09: {weight: 1.0, bias: 0.01136163236101332, std: 0.0026648306304240185}
      m22: {weight: 1.0, bias: 0.044771944050575385, std: 0.007523392367640463}
    postcondition:
      m09: [0.24578127681518913, 0.4442961779493636]
      m22: [0.14136086234774298, 0.3649858523385338]
  hand_contact:
    pre: [0.9696969696969697, 0.030303030303030304]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  hand_weight:
    pre: [0.9696969696969697, 0.030303030303030304]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m09:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9992862241256246, 0.0007137758743754461]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m09: 0, m22: 0}
  teabag_cup_distance:
    pre: {mean: 0.038098517302951176, std: 0.0049060863101816725}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -4.330585950035191e-05, std: 0.00015529103142020178}
      m22: {weight: 0.8489320731587726, bias: 0.00613131295189722, std: 0.005112935635712279}
    postcondition:
      m09: [0.02222801929917385, 0.05383397771220684]
      m22: [0.019105664797597552, 0.05789998958736782]
  teabag_kettle_distance:
    pre: {mean: 0.2568904981857699, std: 0.030672119699065394}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -9.901082718226219e-06, std: 0.0001}
      m22: {weight: 0.8012462594462496, bias: 0.05040588515277984, std: 0.007171642345619257}
    postcondition:
      m09: [0.18750075225408747, 0.3574634502608245]
      m22: [0.1903543366792968, 0.2875053592638142]
  teabag_hand_distance:
    pre: {mean: 0.2785916708425975, std: 0.04702676504617781}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9996921689924523, bias: 9.442487286853707e-05, std: 0.0001}
      m22: {weight: 0.8079762511493845, bias: 0.05864681666726552, std: 0.01189367129172405}
    postcondition:
      m09: [0.1515118716410466, 0.4183928637919546]
      m22: [0.14982848034590251, 0.4034391879401534]
  cup_kettle_distance:
    pre: {mean: 0.24710427289661338, std: 0.031296503882989754}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9999939526429299, bias: 2.675736220955935e-07, std: 0.0001}
      m22: {weight: 0.9975893322052056, bias: 0.0005469508130000167, std: 0.0001}
    postcondition:
      m09: [0.1684379851141829, 0.35764965473151983]
      m22: [0.19301623936267465, 0.2570573036333246]
  cup_hand_distance:
    pre: {mean: 0.26344257236403124, std: 0.03770302990850233}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 0.9999467365513912, bias: 1.225969004540565e-05, std: 0.0001}
      m22: {weight: 0.9998563958696848, bias: 3.103052664762962e-05, std: 0.0001}
    postcondition:
      m09: [0.15825357535723283, 0.3818822306436792]
      m22: [0.14233737301860358, 0.3661838508961497]
  kettle_hand_distance:
    pre: {mean: 0.3280483007335688, std: 0.04704643760131129}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m09: {weight: 1.0, bias: -2.2014281226649204e-07, std: 0.0001}
      m22: {weight: 0.9999982119922489, bias: 4.5210604427286657e-07, std: 0.0001}
    postcondition:
      m09: [0.2513843043829984, 0.44631866643961415]
      m22: [0.15082610177714703, 0.4476609050685453]
