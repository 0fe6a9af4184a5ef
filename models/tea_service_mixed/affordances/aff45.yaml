format: skilligent.affordance/1
name: aff45
action: m31
actions: [m00, m21, m31]
action_prior: [0.14285714285714285, 0.11428571428571428, 0.7428571428571429]
cluster:
  pattern: +00+00-00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 33
  primitives: {m31: 25, m00: 4, m21: 3, m01: 1}
  fixed:
    m31: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance]
    m00: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_horizontal_distance,
      cup_hand_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.18547646687537123, std: 0.12372817606975792}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m00: {weight: 1.0, bias: 0.15041892492566727, std: 0.015965271854438995}
      m21: {weight: 0.8375327582242723, bias: 0.08444743146068957, std: 0.018290656450526317}
      m31: {weight: 0.7141785689218862, bias: 0.23216398272837593, std: 0.0405440048275571}
    postcondition:
      m00: [0.5795370368626819, 0.7096488846849315]
      m21: [0.07616413823181786, 0.27633715617732313]
      m31: [0.1888575725329921, 0.4828516414143361]
  teabag_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m21: 0, m31: 0}
  teabag_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m21: 0, m31: 0}
  cup_distance:
    pre: {mean: 0.15640324621899557, std: 0.07819687160612399}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m00: {weight: 0.9084872295234074, bias: 0.07396695699664418, std: 0.006401323677288749}
      m21: {weight: 0.0, bias: 0.15841812185923593, std: 0.013543105327886842}
      m31: {weight: 1.0, bias: 0.19266011875197936, std: 0.03702079223832921}
    postcondition:
      m00: [0.3663080026770748, 0.42403672549315546]
      m21: [0.11682344552233521, 0.20001279819613665]
      m31: [0.1858973040431554, 0.4650895145652503]
  cup_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m21: 0, m31: 0}
  cup_weight:
    pre: [0.8918918918918919, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m00:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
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
      m31:
      - [0.9984639016897079, 0.00038402457757296456, 0.00038402457757296456, 0.00038402457757296456, 0.00038402457757296456]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m00: 0, m21: 0, m31: 0}
  kettle_distance:
    pre: {mean: 0.26605184850379116, std: 0.059967764608673625}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m00: {weight: 0.0, bias: 0.17558887651071742, std: 0.025508089639671543}
      m21: {weight: 1.0, bias: -0.06976411167088582, std: 0.01741167543326583}
      m31: {weight: 0.024623151269698572, bias: 0.13096065287861022, std: 0.030613640832655106}
    postcondition:
      m00: [0.09822561346870114, 0.2529521395527337]
      m21: [0.2059403003587873, 0.31122766386223744]
      m31: [0.04399280128372603, 0.22970260957457972]
  kettle_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m21: 0, m31: 0}
  kettle_weight:
    pre: [0.9166666666666666, 0.027777777777777776, 0.027777777777777776, 0.027777777777777776]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m31:
      - [0.9988474836726852, 0.00038417210910487895, 0.00038417210910487895, 0.00038417210910487895]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m21: 0, m31: 0}
  hand_distance:
    pre: {mean: 0.223230288194115, std: 0.0536050394776665}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m00: {weight: 1.0, bias: 0.057609694243925216, std: 0.042003683367958664}
      m21: {weight: 1.0, bias: 0.029011308201370472, std: 0.015585577633572597}
      m31: {weight: 0.39507348830703654, bias: 0.27950741966808484, std: 0.049504417192267974}
    postcondition:
      m00: [0.2703767765940368, 0.5301265597775207]
      m21: [0.146777625230737, 0.26161742750513145]
      m31: [0.20818359387894853, 0.5166749627691154]
  hand_contact:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m21: 0, m31: 0}
  hand_weight:
    pre: [0.9705882352941176, 0.029411764705882353]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
      m31:
      - [0.9996155324875048, 0.00038446751249519417]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m21: 0, m31: 0}
  teabag_cup_distance:
    pre: {mean: 0.06878497156429086, std: 0.08729983149097299}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.09838403597462e-05, std: 0.0001}
      m21: {weight: 1.0, bias: -8.20427295672085e-05, std: 0.0001}
      m31: {weight: 1.0, bias: -0.00036517853777472353, std: 0.002621527597419656}
    postcondition:
      m00: [0.2530550796428658, 0.3376697445331347]
      m21: [0.003202669074662365, 0.06697536840340561]
      m31: [0.014409501500031681, 0.05798912717946402]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.038473496007577754, std: 0.0973711147776695}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.119582444819578e-05, std: 0.0001}
      m21: {weight: 1.0, bias: -4.287571445996907e-05, std: 0.0001}
      m31: {weight: 1.0, bias: 6.184973595741735e-05, std: 0.00021319525579037023}
    postcondition:
      m00: [0.24889458725619495, 0.33460871496622213]
      m21: [-0.0027550203927541603, 0.007850609203085761]
      m31: [-0.001087532527175554, 0.005717509930369111]
  teabag_kettle_distance:
    pre: {mean: 0.31718645137176604, std: 0.11329682769512714}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.1943592651358914e-05, std: 0.0001}
      m21: {weight: 1.0, bias: -3.076554917841312e-05, std: 0.0001}
      m31: {weight: 1.0, bias: 0.00015389841607563182, std: 0.0010352237995208975}
    postcondition:
      m00: [0.47948167268790737, 0.6944735428831447]
      m21: [0.3139208254271686, 0.36448561974112326]
      m31: [0.13373844552077685, 0.40931385323008085]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.3036910572773088, std: 0.11540886045697629}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.2314754272574335e-05, std: 0.0001}
      m21: {weight: 1.0, bias: -2.3476635288085152e-05, std: 0.0001}
      m31: {weight: 1.0, bias: -8.763174494914594e-05, std: 0.00020054568304854158}
    postcondition:
      m00: [0.46677565406261756, 0.6859335311846857]
      m21: [0.319073934659948, 0.3351997952672972]
      m31: [0.11093514726493975, 0.40338280353039807]
  teabag_hand_distance:
    pre: {mean: 0.2777307224695291, std: 0.07627661401324928}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -8.561562694950342e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 6.284199080596371e-05, std: 0.0001}
      m31: {weight: 1.0, bias: 0.0007589890981069714, std: 0.004069924031406639}
    postcondition:
      m00: [0.3245604707356838, 0.5709630448674107]
      m21: [0.15595908653869467, 0.3010907064387418]
      m31: [0.1363709538020218, 0.3780202786401302]
  cup_kettle_distance:
    pre: {mean: 0.27833367777158846, std: 0.048944858957145475}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 8.102780518770558e-08, std: 0.0001}
      m21: {weight: 1.0, bias: -1.5947836887186817e-06, std: 0.0001}
      m31: {weight: 1.0, bias: -1.7002938793769794e-05, std: 0.0001}
    postcondition:
      m00: [0.23558769432624946, 0.4017928844085522]
      m21: [0.33277619157188637, 0.3334940785778829]
      m31: [0.12389527241157763, 0.40667125497137313]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.27036468981179007, std: 0.05047581564111377}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 2.1082791651361177e-08, std: 0.0001}
      m21: {weight: 1.0, bias: -1.559136184881016e-06, std: 0.0001}
      m31: {weight: 1.0, bias: -1.7529946541842144e-05, std: 0.0001}
    postcondition:
      m00: [0.22687447281145529, 0.3970213018144791]
      m21: [0.3263710939916804, 0.3270931501435467]
      m31: [0.11097103094801936, 0.4028881143945117]
  cup_hand_distance:
    pre: {mean: 0.24267559243635894, std: 0.030797976501261023}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.938169992013461e-06, std: 0.0001}
      m21: {weight: 1.0, bias: 2.0134933064371494e-06, std: 0.0001}
      m31: {weight: 1.0, bias: 8.609547558314779e-06, std: 0.0001}
    postcondition:
      m00: [0.16021533472020177, 0.30054746425793644]
      m21: [0.21438299028500535, 0.21499372353437896]
      m31: [0.1519392447307057, 0.3440801005306577]
  kettle_hand_distance:
    pre: {mean: 0.37323237298290146, std: 0.034851368375829264}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -5.639519139177818e-07, std: 0.0001}
      m21: {weight: 1.0, bias: 3.1666359997147474e-08, std: 0.0001}
      m31: {weight: 1.0, bias: 2.776942391813364e-08, std: 0.0001}
    postcondition:
      m00: [0.2633912837366708, 0.5134554897181782]
      m21: [0.4222212279562077, 0.42282737583456514]
      m31: [0.2718957994436415, 0.4578776418590793]
