format: skilligent.affordance/1
name: aff22
action: m26
actions: [m03, m26]
action_prior: [0.20408163265306123, 0.7959183673469388]
cluster:
  pattern: 000000-00-00000000
  bands: [0.010490851241868548, 0.5, 0.5, 0.006765752756848859, 0.5, 0.5, 0.0016903585061068017, 0.5,
    0.5, 0.0077960500829525785, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 47
  primitives: {m26: 38, m03: 9}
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
    pre: {mean: 0.03298672836148453, std: 0.01513007036031089}
    sensor: {weight: 1.0, bias: 0.0, std: 0.002472717351181521}
    post:
      m03: {weight: 1.0, bias: 0.0038006086053907575, std: 0.002472717351181521}
      m26: {weight: 0.9644458185281317, bias: 0.0014262255172158545, std: 0.002472717351181521}
    postcondition:
      m03: [0.0006357348251056581, 0.022775034270605052]
      m26: [0.009850904061743718, 0.06808787971560257]
  teabag_contact:
    pre: [0.7959183673469388, 0.20408163265306123]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m26:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  teabag_weight:
    pre: [0.7959183673469388, 0.20408163265306123]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.000999000999000999, 0.999000999000999]
      m26:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 1, m26: 0}
  cup_distance:
    pre: {mean: 0.06541057905092278, std: 0.12280320725760849}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015947032180664686}
    post:
      m03: {weight: 0.9534950024320896, bias: 0.017460306102280238, std: 0.002292428739144793}
      m26: {weight: 1.0, bias: 0.00040802377638206176, std: 0.0025537890747926503}
    postcondition:
      m03: [0.18009681176968892, 0.4492131787307133]
      m26: [-0.003905571157519859, 0.018884187270808688]
  cup_contact:
    pre: [0.20408163265306123, 0.7959183673469388]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0002563445270443476, 0.9997436554729557]
    postcondition: {m03: 0, m26: 1}
  cup_weight:
    pre: [0.19230769230769232, 0.019230769230769232, 0.7115384615384616, 0.038461538461538464, 0.038461538461538464]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m03:
      - [0.9960159362549802, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803, 0.0009960159362549803]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m26:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.0002699784017278618, 0.0002699784017278618, 0.9989200863930886, 0.0002699784017278618, 0.0002699784017278618]
      - [0.004901960784313726, 0.004901960784313726, 0.004901960784313726, 0.9803921568627453, 0.004901960784313726]
      - [0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.9803921568627451]
    postcondition: {m03: 0, m26: 2}
  kettle_distance:
    pre: {mean: 0.3797913021918831, std: 0.08456454375572767}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0003984213207681605}
    post:
      m03: {weight: 1.0, bias: -0.015729907163616594, std: 0.0019159416625008092}
      m26: {weight: 1.0, bias: -0.030329604729768082, std: 0.004485306934389006}
    postcondition:
      m03: [0.43075686614612463, 0.6061843243777315]
      m26: [0.18640218399177025, 0.4393800108217778]
  kettle_contact:
    pre: [0.9795918367346939, 0.02040816326530612]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  kettle_weight:
    pre: [0.9411764705882353, 0.0196078431372549, 0.0196078431372549, 0.0196078431372549]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m03:
      - [0.9970089730807578, 0.0009970089730807579, 0.0009970089730807579, 0.0009970089730807579]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m26:
      - [0.9992313604919294, 0.000256213169356905, 0.000256213169356905, 0.000256213169356905]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m03: 0, m26: 0}
  hand_distance:
    pre: {mean: 0.18909946662448135, std: 0.1320540796236632}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0018375466267085713}
    post:
      m03: {weight: 1.0, bias: -0.03690796038392687, std: 0.0033070959250111457}
      m26: {weight: 1.0, bias: -0.05780527966532136, std: 0.0018375466267085713}
    postcondition:
      m03: [0.34604752130901173, 0.49383260328211775]
      m26: [0.062307003936006015, 0.07345310658783553]
  hand_contact:
    pre: [0.9795918367346939, 0.02040816326530612]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  hand_weight:
    pre: [0.9795918367346939, 0.02040816326530612]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m03:
      - [0.999000999000999, 0.000999000999000999]
      - [0.009900990099009901, 0.9900990099009901]
      m26:
      - [0.9997436554729557, 0.0002563445270443476]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m03: 0, m26: 0}
  teabag_cup_distance:
    pre: {mean: 0.0898357084190491, std: 0.11150914092855009}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9207883184408492, bias: 0.02986388335466534, std: 0.0061845437600246906}
      m26: {weight: 1.0, bias: 2.6303908051984847e-05, std: 0.0003400385896871842}
    postcondition:
      m03: [0.18940192838331796, 0.4458712411735629]
      m26: [0.010562909285949527, 0.06367499989671992]
  teabag_kettle_distance:
    pre: {mean: 0.3652085566284654, std: 0.09359110114566505}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9812401889089623, bias: -0.0019924496045725906, std: 0.006335952903018894}
      m26: {weight: 1.0, bias: -0.026447199390904744, std: 0.006239777221201108}
    postcondition:
      m03: [0.4379545115527169, 0.6085908272729724]
      m26: [0.1589547833530236, 0.4379948021659086]
  teabag_hand_distance:
    pre: {mean: 0.16365769616669373, std: 0.14731963150247976}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: -0.034519456316927, std: 0.006381320475954981}
      m26: {weight: 0.9819156247546453, bias: -0.05532966739345638, std: 0.0014451006203872615}
    postcondition:
      m03: [0.3423406600654487, 0.5084518463439546]
      m26: [-0.02653730633126381, 0.09947915631773643]
  cup_kettle_distance:
    pre: {mean: 0.3244630598577455, std: 0.05409672633154913}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 1.0, bias: 1.2791341550781135e-08, std: 0.0001}
      m26: {weight: 1.0, bias: -0.030803554645870257, std: 0.005074734416560246}
    postcondition:
      m03: [0.12669757671065673, 0.3795443712652843]
      m26: [0.1770048541619339, 0.44410778194339795]
  cup_hand_distance:
    pre: {mean: 0.14815171779218256, std: 0.051276672880680316}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9999999999999999, bias: 4.0091387000352874e-17, std: 0.0001}
      m26: {weight: 0.12916545539603755, bias: 0.05097498700821569, std: 0.0004786951324099118}
    postcondition:
      m03: [0.13540453774461134, 0.35936661787680235]
      m26: [0.0655015060159864, 0.06864914774679451]
  kettle_hand_distance:
    pre: {mean: 0.30086221264450386, std: 0.048228564878053354}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m03: {weight: 0.9999999255660342, bias: 5.7155166149285776e-08, std: 0.0001}
      m26: {weight: 1.0, bias: -3.241902585563625e-09, std: 0.0001}
    postcondition:
      m03: [0.2533107829458218, 0.4422934405529166]
      m26: [0.1558960944993008, 0.42359365006685507]
