format: skilligent.affordance/1
name: aff00
action: m22
actions: [m01, m14, m22]
action_prior: [0.3333333333333333, 0.1388888888888889, 0.5277777777777778]
cluster:
  pattern: -00-00-00+00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 34
  primitives: {m22: 18, m01: 11, m14: 4, m00: 1}
  fixed:
    m01: [cup_distance, kettle_distance, hand_distance]
    m14: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, cup_kettle_distance, cup_kettle_horizontal_distance,
      cup_hand_distance]
    m22: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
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
    pre: {mean: 0.22868834697947138, std: 0.14392783349398366}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m01: {weight: 0.9713645674506117, bias: -0.03140631376652703, std: 0.028507228165310837}
      m14: {weight: 0.0, bias: 0.02775083100118384, std: 0.0016902735538046332}
      m22: {weight: 0.19083670334827046, bias: 0.00732945573574282, std: 0.010124505558118821}
    postcondition:
      m01: [0.008203768885630403, 0.7062393596398209]
      m14: [0.022591968444953623, 0.032909693557414056]
      m22: [-0.008238761916395776, 0.0778133063698537]
  teabag_contact:
    pre: [0.9714285714285714, 0.02857142857142857]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m14: 0, m22: 0}
  teabag_weight:
    pre: [0.9714285714285714, 0.02857142857142857]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m14: 0, m22: 0}
  cup_distance:
    pre: {mean: 0.20470715047346397, std: 0.09418224032000705}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m01: {weight: 0.6312789184850875, bias: 0.07373098301108745, std: 0.02569859530625544}
      m14: {weight: 0.0, bias: 0.1988309239221609, std: 0.008397118511180461}
      m22: {weight: 0.0, bias: 0.0037133184472603184, std: 0.004879971011884986}
    postcondition:
      m01: [0.16547844963562147, 0.38298139601697395]
      m14: [0.1725050833190982, 0.2251567645252236]
      m22: [-0.012538318718221138, 0.019964955612741777]
  cup_contact:
    pre: [0.9714285714285714, 0.02857142857142857]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m14: 0, m22: 0}
  cup_weight:
    pre: [0.8947368421052632, 0.02631578947368421, 0.02631578947368421, 0.02631578947368421, 0.02631578947368421]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m01:
      - [0.9966777408637875, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563, 0.0008305647840531563]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m14:
      - [0.9920634920634922, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845, 0.0019841269841269845]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m22:
      - [0.9978991596638652, 0.0005252100840336133, 0.0005252100840336133, 0.0005252100840336133, 0.0005252100840336133]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m01: 0, m14: 0, m22: 0}
  kettle_distance:
    pre: {mean: 0.23650884286523893, std: 0.0927033802984092}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m01: {weight: 0.0, bias: 0.015506661611914168, std: 0.003926150432234962}
      m14: {weight: 0.4731039514527287, bias: 0.21723589623957773, std: 0.005348204683891504}
      m22: {weight: 0.07339971643867721, bias: 0.2086913584448329, std: 0.0025420700470424806}
    postcondition:
      m01: [0.0032559616901541855, 0.02775736153367415]
      m14: [0.4054632001768203, 0.44458731676178526]
      m22: [0.2178985258133344, 0.2358206655138892]
  kettle_contact:
    pre: [0.9714285714285714, 0.02857142857142857]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m14: 0, m22: 0}
  kettle_weight:
    pre: [0.918918918918919, 0.02702702702702703, 0.02702702702702703, 0.02702702702702703]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m01:
      - [0.9975062344139651, 0.0008312551953449709, 0.0008312551953449709, 0.0008312551953449709]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m14:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m22:
      - [0.9984235417761427, 0.0005254860746190225, 0.0005254860746190225, 0.0005254860746190225]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m01: 0, m14: 0, m22: 0}
  hand_distance:
    pre: {mean: 0.26632515969542947, std: 0.06808395548104715}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m01: {weight: 0.7824496534044257, bias: 0.09667650055027331, std: 0.007938180857506817}
      m14: {weight: 0.731055031705143, bias: 0.13125286342818474, std: 0.0021688506315619325}
      m22: {weight: 0.7971529850819808, bias: 0.08014080828844056, std: 0.021305573272447444}
    postcondition:
      m01: [0.2625604063631015, 0.4203517097973125]
      m14: [0.22195098045583683, 0.5533457798529906]
      m22: [0.13533124168183447, 0.3743371115035669]
  hand_contact:
    pre: [0.9714285714285714, 0.02857142857142857]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m14: 0, m22: 0}
  hand_weight:
    pre: [0.9714285714285714, 0.02857142857142857]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m01:
      - [0.9991673605328892, 0.0008326394671107411]
      - [0.009900990099009901, 0.9900990099009901]
      m14:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
      m22:
      - [0.9994739610731194, 0.0005260389268805891]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m01: 0, m14: 0, m22: 0}
  teabag_cup_distance:
    pre: {mean: 0.0804019720326235, std: 0.07967816834184638}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -6.206103338063878e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -3.4137658088892464e-06, std: 0.0001}
      m22: {weight: 1.0, bias: -0.0037422015788002067, std: 0.00709685840958466}
    postcondition:
      m01: [-0.19659206049048847, 0.4111581822136353]
      m14: [0.17375934760549366, 0.23158870332564402]
      m22: [0.0005234661664249782, 0.06558917329120106]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.052667464730470244, std: 0.09241888295150644}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -8.660239185531466e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -3.26932204497421e-06, std: 0.0001}
      m22: {weight: 1.0, bias: -0.00016775223602010384, std: 0.0006844726303424217}
    postcondition:
      m01: [-0.26682309887808675, 0.4325199023761904]
      m14: [0.16770660352016642, 0.227044659222293]
      m22: [-0.0015392116221652867, 0.005324046201437125]
  teabag_kettle_distance:
    pre: {mean: 0.2984846041423565, std: 0.09831852681531268}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.5405612504356478e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -3.4313658413692716e-06, std: 0.0001}
      m22: {weight: 1.0, bias: 0.0006894043486523323, std: 0.0014989276879167365}
    postcondition:
      m01: [0.0036592363235152248, 0.7027080063505837]
      m14: [0.4079744211892495, 0.45353005247997086]
      m22: [0.20410456798609328, 0.2685831259835297]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2826794315077329, std: 0.09968072328479753}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.4360505399589481e-05, std: 0.0001}
      m14: {weight: 1.0, bias: -3.2807556191588594e-06, std: 0.0001}
      m22: {weight: 1.0, bias: -0.00015304669332447736, std: 0.0008043059998838841}
    postcondition:
      m01: [-0.019746154728967014, 0.6961618509551571]
      m14: [0.39263635052062823, 0.4397662608302259]
      m22: [0.2088629092688716, 0.22895973059198596]
  teabag_hand_distance:
    pre: {mean: 0.30311165104733184, std: 0.08155602387864329}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -4.910462261036914e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -2.526577708966693e-06, std: 0.0001}
      m22: {weight: 1.0, bias: 0.0017977263676276422, std: 0.0035795207634747145}
    postcondition:
      m01: [0.016133214895833914, 0.6313874258016667]
      m14: [0.23946230369359692, 0.5647785578432364]
      m22: [0.13661017033953013, 0.4039602953130944]
  cup_kettle_distance:
    pre: {mean: 0.2423328025732971, std: 0.02877394623956293}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 9.819820955118836e-07, std: 0.0001}
      m14: {weight: 1.0, bias: -3.6420013047044897e-09, std: 0.0001}
      m22: {weight: 1.0, bias: -1.4798666259875483e-05, std: 0.0001}
    postcondition:
      m01: [0.16119396153357243, 0.38028157001300933]
      m14: [0.22597985522578679, 0.23210902088252655]
      m22: [0.22006328757571492, 0.23576268136187895]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.23334222226651644, std: 0.029683520544340862}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 1.0044442200485282e-06, std: 0.0001}
      m14: {weight: 1.0, bias: -3.799592335207436e-09, std: 0.0001}
      m22: {weight: 1.0, bias: -1.1700064277046938e-05, std: 0.0001}
    postcondition:
      m01: [0.14982507473260565, 0.37553585482282537]
      m14: [0.21643325400547306, 0.22282209293161756]
      m22: [0.2102887309099314, 0.22661104252307485]
  cup_hand_distance:
    pre: {mean: 0.26070617182430406, std: 0.037107786765045656}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: 7.278750967106133e-08, std: 0.0001}
      m14: {weight: 1.0, bias: 0.0, std: 0.0001}
      m22: {weight: 1.0, bias: 1.161492142085558e-05, std: 0.00021368068865673065}
    postcondition:
      m01: [0.13673525112186252, 0.37853756926461674]
      m14: [0.2314403922553002, 0.3385867880194042]
      m22: [0.14220610110448784, 0.37217819520386464]
  kettle_hand_distance:
    pre: {mean: 0.30587251785474145, std: 0.04220686569123632}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m01: {weight: 1.0, bias: -1.6727507601288494e-07, std: 0.0001}
      m14: {weight: 1.0, bias: 7.895554016146278e-09, std: 0.0001}
      m22: {weight: 1.0, bias: -7.561290052415792e-08, std: 0.0001}
    postcondition:
      m01: [0.2708848498578883, 0.42095822450217935]
      m14: [0.20082842793309005, 0.3987570964395597]
      m22: [0.17811823968703383, 0.387379756091296]
