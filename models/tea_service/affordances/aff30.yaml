format: skilligent.affordance/1
name: aff30
action: m03
actions: [m03, m26]
action_prior: [0.5454545454545454, 0.45454545454545453]
cluster:
  pattern: 000+00-00-00000000
  bands: [0.00950847182348823, 0.5, 0.5, 0.008216680677335652, 0.5, 0.5, 0.007168842723560883, 0.5, 0.5,
    0.009154058907004103, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 9
  primitives: {m03: 5, m26: 4}
  fixed:
    m03: [teabag_distance]
    m26: [teabag_distance, cup_distance, hand_distance, teabag_cup_distance, cup_hand_distance]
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
    pre: {mean: 0.014867516693622419, std: 0.011096814458009837}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002241168301703248}
    post:
      m03: {weight: 1.0, bias: 0.002576426160581415, std: 0.002241168301703248}
      m26: {weight: 0.9400786835789368, bias: 0.0036364146839287298, std: 0.002241168301703248}
    postcondition:
      m03: [0.001528308888572881, 0.0212223383552902]
      m26: [-0.013848277754501169, 0.06333682711275637]
  teabag_contact:
    pre: [0.45454545454545453, 0.5454545454545454]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
      m26:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  teabag_weight:
    pre: [0.45454545454545453, 0.5454545454545454]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
      m26:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  cup_distance:
    pre: {mean: 0.11821976498960123, std: 0.11298831293926141}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001936690208596171}
    post:
      m03: {weight: 0.9965747390180286, bias: 0.013496519624180314, std: 0.001936690208596171}
      m26: {weight: 1.0, bias: 0.009808828970454594, std: 0.001936690208596171}
    postcondition:
      m03: [0.12251989856036807, 0.3256493571757142]
      m26: [0.004997319465426533, 0.01832951424665512]
  cup_contact:
    pre: [0.5454545454545454, 0.45454545454545453]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0019960079840319364, 0.9980039920159681]
    postcondition: {m03: 0, m26: 1}
  cup_weight:
    pre: [0.5, 0.4166666666666667, 0.08333333333333333]
    sensor:
    - [0.99, 0.005, 0.005]
    - [0.005, 0.99, 0.005]
    - [0.005, 0.005, 0.99]
    post:
      m03:
      - [0.9966777408637875, 0.0016611295681063125, 0.0016611295681063125]
      - [0.00980392156862745, 0.9803921568627451, 0.00980392156862745]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
      m26:
      - [0.9803921568627451, 0.00980392156862745, 0.00980392156862745]
      - [0.0019920318725099606, 0.9960159362549802, 0.0019920318725099606]
      - [0.00980392156862745, 0.00980392156862745, 0.9803921568627451]
    postcondition: {m03: 0, m26: 1}
  kettle_distance:
    pre: {mean: 0.39889118637552234, std: 0.07345420528006313}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001689712434363246}
    post:
      m03: {weight: 1.0, bias: -0.01589632393730043, std: 0.001689712434363246}
      m26: {weight: 1.0, bias: -0.03195254192987214, std: 0.0016951182858356059}
    postcondition:
      m03: [0.2922180398443177, 0.5809052247643108]
      m26: [0.22314746264871516, 0.3768129015773541]
  kettle_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  kettle_weight:
    pre: [0.7692307692307693, 0.07692307692307693, 0.07692307692307693, 0.07692307692307693]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m26:
      - [0.9940357852882705, 0.001988071570576541, 0.001988071570576541, 0.001988071570576541]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m26: 0}
  hand_distance:
    pre: {mean: 0.27451409875699784, std: 0.1448057352063385}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002157632376174572}
    post:
      m03: {weight: 1.0, bias: -0.05264674458491181, std: 0.012385195322442099}
      m26: {weight: 1.0, bias: -0.057356397911410215, std: 0.002157632376174572}
    postcondition:
      m03: [0.16789779436543426, 0.5139678435929549]
      m26: [0.06156806910847381, 0.07508367056493026]
  hand_contact:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  hand_weight:
    pre: [0.9090909090909091, 0.09090909090909091]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9980039920159681, 0.0019960079840319364]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.12769179997496272, std: 0.10200535723533218}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.012532049716386, std: 0.00415741100193528}
      m26: {weight: 1.0, bias: -0.0007286232646790303, std: 0.0008489130064951688}
    postcondition:
      m03: [0.13480199926887443, 0.3134149162274186]
      m26: [-0.016483530075651898, 0.060698363354224724]
  teabag_kettle_distance:
    pre: {mean: 0.3994417599950749, std: 0.07177736459341255}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.013618313906279367, std: 0.0045218373317868175}
      m26: {weight: 1.0, bias: -0.034662642366460134, std: 0.010083907635763431}
    postcondition:
      m03: [0.3128054775638225, 0.5656013508015005]
      m26: [0.2080448398303047, 0.38806347519225987]
  teabag_hand_distance:
    pre: {mean: 0.2765260883555824, std: 0.14648280614015793}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.05187172042574771, std: 0.012257456848816756}
      m26: {weight: 0.9404431283662816, bias: -0.04955138933672139, std: 0.0010842498461222144}
    postcondition:
      m03: [0.18033939685350034, 0.5087485289798812]
      m26: [-0.011646153445922708, 0.15078412956849585]
  cup_kettle_distance:
    pre: {mean: 0.2858737240858289, std: 0.047143214727866076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.1140455347113942e-08, std: 0.0001}
      m26: {weight: 1.0, bias: -0.0339452894563128, std: 0.011298015696470539}
    postcondition:
      m03: [0.19578743723412778, 0.30410222153908006]
      m26: [0.2087236325387971, 0.3849555013194359]
  cup_hand_distance:
    pre: {mean: 0.2065340162547065, std: 0.07814660355780058}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 0.0, std: 0.0001}
      m26: {weight: 0.0, bias: 0.06813701974840752, std: 0.000640823682128168}
    postcondition:
      m03: [0.24180247448194125, 0.30250310201623365]
      m26: [0.0661788258977346, 0.07009521359908044]
  kettle_hand_distance:
    pre: {mean: 0.32059906018692325, std: 0.04908072403112289}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 2.878456191179879e-08, std: 0.0001}
      m26: {weight: 1.0, bias: 2.5100799980193322e-09, std: 0.0001}
    postcondition:
      m03: [0.30620145501673424, 0.41097721035863055]
      m26: [0.19998292461955078, 0.34623959148396244]
