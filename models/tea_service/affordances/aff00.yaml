format: skilligent.affordance/1
name: aff00
action: m00
actions: [m00, m20, m21]
action_prior: [0.7301587301587301, 0.09523809523809523, 0.1746031746031746]
cluster:
  pattern: -00-00+00+00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 60
  primitives: {m00: 45, m21: 10, m20: 5}
  fixed:
    m00: [teabag_distance]
    m21: [teabag_distance, cup_distance, kettle_distance, teabag_cup_distance, teabag_kettle_distance,
      cup_kettle_distance]
    m20: [cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance, cup_kettle_distance,
      cup_hand_distance, kettle_hand_distance]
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
    pre: {mean: 0.3975643057083868, std: 0.13703532094170207}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m00: {weight: 0.00024370924320967524, bias: 0.02754653427698648, std: 0.002241168301703248}
      m20: {weight: 1.0, bias: -0.11637017172939887, std: 0.012181138660569309}
      m21: {weight: 0.16173479048978773, bias: 0.016712326952926532, std: 0.007653483970216593}
    postcondition:
      m00: [0.020871402944623012, 0.034451813789443536]
      m20: [0.08112697101423445, 0.23132956931341558]
      m21: [0.006358036850041222, 0.06726954882939615]
  teabag_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m20: 0, m21: 0}
  teabag_weight:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m20: 0, m21: 0}
  cup_distance:
    pre: {mean: 0.3011021148314078, std: 0.08872837193466522}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m00: {weight: 1.0, bias: -0.07949588533983933, std: 0.04854049776554869}
      m20: {weight: 1.0, bias: -0.1266513036990222, std: 0.013792090074071619}
      m21: {weight: 1.0, bias: -0.11115120862646699, std: 0.0023751694276773153}
    postcondition:
      m00: [0.11461445420459437, 0.4221446603365726]
      m20: [0.08877021716879493, 0.17115195838335936]
      m21: [-0.004168899277924796, 0.007600485032979746]
  cup_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m20: 0, m21: 0}
  cup_weight:
    pre: [0.9682539682539683, 0.015873015873015872, 0.015873015873015872]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m00:
      - [0.9995654063450674, 0.000217296827466319, 0.000217296827466319]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m20:
      - [0.9966777408637875, 0.0016611295681063125, 0.0016611295681063125]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m21:
      - [0.9981851179673321, 0.0009074410163339384, 0.0009074410163339384]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m00: 0, m20: 0, m21: 0}
  kettle_distance:
    pre: {mean: 0.31849049597727314, std: 0.09579854752803406}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m00: {weight: 1.0, bias: 0.14843836401566432, std: 0.04393898943435246}
      m20: {weight: 1.0, bias: 0.15678232995446556, std: 0.00972325168444607}
      m21: {weight: 1.0, bias: 0.010465688547900165, std: 0.001689712434363246}
    postcondition:
      m00: [0.33824070434691555, 0.6959920583319694]
      m20: [0.19962330787615765, 0.24973381357995347]
      m21: [0.22034640179805529, 0.23647254033742918]
  kettle_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m20: 0, m21: 0}
  kettle_weight:
    pre: [0.953125, 0.015625, 0.015625, 0.015625]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m00:
      - [0.9993482511405606, 0.00021724961981316537, 0.00021724961981316537, 0.00021724961981316537]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m20:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m21:
      - [0.9972801450589303, 0.0009066183136899366, 0.0009066183136899366, 0.0009066183136899366]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m00: 0, m20: 0, m21: 0}
  hand_distance:
    pre: {mean: 0.30095252816717477, std: 0.04908460254551421}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m00: {weight: 1.0, bias: 0.1027541884592292, std: 0.031799936605850156}
      m20: {weight: 1.0, bias: 0.017524000387565047, std: 0.002157632376174572}
      m21: {weight: 0.9926252320528443, bias: 0.04481559047838256, std: 0.009561205897628156}
    postcondition:
      m00: [0.30051400328937905, 0.55805848208296]
      m20: [0.24921205199878124, 0.2708079382036362]
      m21: [0.15635476385616304, 0.36025997273701266]
  hand_contact:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m20: 0, m21: 0}
  hand_weight:
    pre: [0.9838709677419355, 0.016129032258064516]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m00:
      - [0.99978265594436, 0.00021734405564007825]
      - [0.009900990099009901, 0.9900990099009901]
      m20:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m21:
      - [0.9990917347865577, 0.0009082652134423252]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m00: 0, m20: 0, m21: 0}
  teabag_cup_distance:
    pre: {mean: 0.21355740781833868, std: 0.11168222459583255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.4483988118012424e-05, std: 0.0001}
      m20: {weight: 1.0, bias: 2.3674765562253786e-05, std: 0.0001}
      m21: {weight: 1.0, bias: -0.0003550749692977521, std: 0.006384480322411282}
    postcondition:
      m00: [0.12116514065715914, 0.4235468714292967]
      m20: [0.026719076230725586, 0.05133043354730013]
      m21: [0.010193234165238194, 0.06145001931066582]
  teabag_kettle_distance:
    pre: {mean: 0.45109875333057553, std: 0.13515472146862353}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.5141706241577562e-05, std: 0.0001}
      m20: {weight: 1.0, bias: 3.236387383377948e-05, std: 0.0001}
      m21: {weight: 1.0, bias: 0.004965660924819889, std: 0.00896299526999397}
    postcondition:
      m00: [0.3460538838583538, 0.6992149580567577]
      m20: [0.20607050515698783, 0.27069108869646163]
      m21: [0.21205254171972515, 0.26886932306975464]
  teabag_hand_distance:
    pre: {mean: 0.40304727635935417, std: 0.07966822780482107}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.0913537564691575e-05, std: 0.0001}
      m20: {weight: 1.0, bias: 3.267802699817857e-05, std: 0.0001}
      m21: {weight: 0.8456776292189819, bias: 0.04941699220930436, std: 0.012894440301580021}
    postcondition:
      m00: [0.3175767233340737, 0.5654484990021321]
      m20: [0.2671369473541469, 0.3826781286307744]
      m21: [0.15134749911031017, 0.4024447569993369]
  cup_kettle_distance:
    pre: {mean: 0.2584474092079331, std: 0.03898673263407503}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: 9.752452209256369e-08, std: 0.0001}
      m20: {weight: 1.0, bias: 4.779989803416207e-08, std: 0.0001}
      m21: {weight: 1.0, bias: 4.765227969030783e-06, std: 0.0001}
    postcondition:
      m00: [0.14819053762135387, 0.38876500253943563]
      m20: [0.21994359976140715, 0.23483697582207635]
      m21: [0.22282213384607524, 0.23486701411036331]
  cup_hand_distance:
    pre: {mean: 0.26120696010045197, std: 0.035871253976106986}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -1.9556285311016374e-06, std: 0.0001}
      m20: {weight: 1.0, bias: 9.515213579280868e-08, std: 0.0001}
      m21: {weight: 1.0, bias: -5.1876536431572084e-06, std: 0.0001}
    postcondition:
      m00: [0.15270315504416654, 0.3601253485059024]
      m20: [0.3075804029048106, 0.30879525552720266]
      m21: [0.15657330590174365, 0.36196623930043215]
  kettle_hand_distance:
    pre: {mean: 0.3329921959834929, std: 0.049290323465873837}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m00: {weight: 1.0, bias: -7.867514536432887e-07, std: 0.0001}
      m20: {weight: 1.0, bias: 1.0261085103824285e-08, std: 0.0001}
      m21: {weight: 1.0, bias: 1.448932696046512e-09, std: 0.0001}
    postcondition:
      m00: [0.2483010202931233, 0.45784519350079356]
      m20: [0.2532348158183167, 0.269453300290972]
      m21: [0.15460003066639916, 0.4022972334041156]
