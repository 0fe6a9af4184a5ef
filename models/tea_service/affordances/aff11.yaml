format: skilligent.affordance/1
name: aff11
action: m11
actions: [m11, m16]
action_prior: [0.7611940298507462, 0.23880597014925373]
cluster:
  pattern: -00-00000-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 65
  primitives: {m11: 50, m16: 15}
  fixed:
    m11: [cup_distance, kettle_distance, teabag_cup_distance]
    m16: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.002241168301703248}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.001936690208596171}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.001689712434363246}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.002157632376174572}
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
    pre: {mean: 0.33258017855551114, std: 0.04037723215272413}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m11: {weight: 0.46367846126305623, bias: 0.034442485118770245, std: 0.02192056273076811}
      m16: {weight: 0.39256960598736945, bias: 0.12639822690444244, std: 0.003989894408872976}
    postcondition:
      m11: [0.10496986170824121, 0.27757846776409323]
      m16: [0.20427606746290375, 0.2948461320660565]
  teabag_contact:
    pre: [0.9850746268656716, 0.014925373134328358]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0, m16: 0}
  teabag_weight:
    pre: [0.9850746268656716, 0.014925373134328358]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0, m16: 0}
  cup_distance:
    pre: {mean: 0.31721793048835883, std: 0.033376385427084064}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m11: {weight: 0.15843110937262342, bias: 0.12238437927345915, std: 0.007435667733497533}
      m16: {weight: 1.0, bias: -0.056835877946773944, std: 0.00573273716962214}
    postcondition:
      m11: [0.14443449309301534, 0.202720023139673]
      m16: [0.22818671764157306, 0.2532042194473457]
  cup_contact:
    pre: [0.9850746268656716, 0.014925373134328358]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0, m16: 0}
  cup_weight:
    pre: [0.9705882352941176, 0.014705882352941176, 0.014705882352941176]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m11:
      - [0.999607996863975, 0.00019600156801254413, 0.00019600156801254413]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m16:
      - [0.9987515605493131, 0.0006242197253433207, 0.0006242197253433207]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m11: 0, m16: 0}
  kettle_distance:
    pre: {mean: 0.013412628134714544, std: 0.001689712434363246}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m11: {weight: 1.0, bias: 0.0013614112165145405, std: 0.001689712434363246}
      m16: {weight: 1.0, bias: -8.279359270648642e-05, std: 0.001689712434363246}
    postcondition:
      m11: [0.008314754968362217, 0.020022571484914074]
      m16: [0.010148844887483547, 0.02054666502713886]
  kettle_contact:
    pre: [0.014925373134328358, 0.9850746268656716]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00019603999215840032, 0.9998039600078417]
      m16:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0006246096189881324, 0.9993753903810118]
    postcondition: {m11: 1, m16: 1}
  kettle_weight:
    pre: [0.014492753623188406, 0.2318840579710145, 0.014492753623188406, 0.7391304347826086]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m11:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.0001959631589261219, 0.0001959631589261219, 0.0001959631589261219, 0.9994121105232217]
      m16:
      - [0.970873786407767, 0.009708737864077669, 0.009708737864077669, 0.009708737864077669]
      - [0.000623830318153462, 0.9981285090455393, 0.000623830318153462, 0.000623830318153462]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m11: 3, m16: 1}
  hand_distance:
    pre: {mean: 0.33396331080009595, std: 0.04386227461552552}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m11: {weight: 0.06874855095150187, bias: 0.1970765187683245, std: 0.03746300689725353}
      m16: {weight: 0.8677543409912571, bias: -0.013065683485180085, std: 0.011831700231403836}
    postcondition:
      m11: [0.1086864580346045, 0.3334934981569905]
      m16: [0.1607144925612558, 0.30406163509695]
  hand_contact:
    pre: [0.9850746268656716, 0.014925373134328358]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0, m16: 0}
  hand_weight:
    pre: [0.9850746268656716, 0.014925373134328358]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m11:
      - [0.9998039600078417, 0.00019603999215840032]
      - [0.009900990099009901, 0.9900990099009901]
      m16:
      - [0.9993753903810118, 0.0006246096189881324]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m11: 0, m16: 0}
  teabag_cup_distance:
    pre: {mean: 0.037847527193033415, std: 0.004490631824452692}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 5.911177799053299e-06, std: 0.0001}
      m16: {weight: 1.0, bias: 1.822096816983624e-05, std: 0.0001}
    postcondition:
      m11: [0.0241862127241365, 0.05162180241207319]
      m16: [0.025060343829021232, 0.05033402451156941]
  teabag_kettle_distance:
    pre: {mean: 0.3243290749321413, std: 0.04144299488824013}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.4333291358683602, bias: 0.03356539210267697, std: 0.02262553129553975}
      m16: {weight: 0.0, bias: 0.23584824250151978, std: 0.014110342581795384}
    postcondition:
      m11: [0.09233100114258605, 0.26251020894698984]
      m16: [0.19374162944302836, 0.2779548555600112]
  teabag_hand_distance:
    pre: {mean: 0.2703383942877675, std: 0.04008358310193662}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 2.7176591905382352e-05, std: 0.000359014197041215}
      m16: {weight: 1.0, bias: -2.7902928761980306e-08, std: 0.0001}
    postcondition:
      m11: [0.14973168537670725, 0.38684601592015366]
      m16: [0.1522130203722592, 0.4023085139390343]
  cup_kettle_distance:
    pre: {mean: 0.30924186027167644, std: 0.03528076608946849}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.1419441369358879, bias: 0.1146195256813927, std: 0.0076217908904584915}
      m16: {weight: 0.0, bias: 0.22725349422402355, std: 0.003639691651315191}
    postcondition:
      m11: [0.13211427629134415, 0.18718144914451706]
      m16: [0.21638465611822527, 0.23812233232982183]
  cup_hand_distance:
    pre: {mean: 0.25772608412774306, std: 0.03344521152048243}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 1.0, bias: 1.60370624438938e-05, std: 0.0001}
      m16: {weight: 1.0, bias: -7.150266362387914e-07, std: 0.0001}
    postcondition:
      m11: [0.15602991840679958, 0.3540301872535895]
      m16: [0.1659234730365418, 0.3676077208989544]
  kettle_hand_distance:
    pre: {mean: 0.3310486261583163, std: 0.04608655927698296}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m11: {weight: 0.027371049828905633, bias: 0.2098920501929522, std: 0.038065431568225866}
      m16: {weight: 0.8941038763694388, bias: -0.013823697120787107, std: 0.01267632198136677}
    postcondition:
      m11: [0.10580805319225584, 0.33305383621935913]
      m16: [0.15495950724044577, 0.3053363288010847]
