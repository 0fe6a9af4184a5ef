format: skilligent.affordance/1
name: aff19
action: m24
actions: [m24, m25]
action_prior: [0.9, 0.1]
cluster:
  pattern: 0000+0000000000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 38
  primitives: {m24: 35, m25: 3}
  fixed:
    m24: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance]
    m25: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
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
    pre: {mean: 0.037582222341874014, std: 0.008835337280105585}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m24: {weight: 1.0, bias: -9.418015988879641e-05, std: 0.0016902735538046332}
      m25: {weight: 1.0, bias: -0.0007117329221175082, std: 0.0016902735538046332}
    postcondition:
      m24: [0.012679908705041109, 0.0640614540683079]
      m25: [-0.015860956588919835, 0.0690070206523491]
  teabag_contact:
    pre: [0.975, 0.025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  teabag_weight:
    pre: [0.975, 0.025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  cup_distance:
    pre: {mean: 0.0014678210197313943, std: 0.001571591942086076}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m24: {weight: 1.0, bias: -8.745525789120802e-05, std: 0.001571591942086076}
      m25: {weight: 1.0, bias: 0.0001634894989737482, std: 0.001571591942086076}
    postcondition:
      m24: [-0.0033950866670973807, 0.006181261205270809]
      m25: [-0.003280797599895197, 0.00624658346821982]
  cup_contact:
    pre: [0.975, 0.025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.027770063871146906, 0.9722299361288531]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.24937655860349128, 0.7506234413965087]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1, m25: 1}
  cup_weight:
    pre: [0.9069767441860465, 0.023255813953488372, 0.023255813953488372, 0.023255813953488372, 0.023255813953488372]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m24:
      - [0.9988901220865707, 0.00027746947835738075, 0.00027746947835738075, 0.00027746947835738075, 0.00027746947835738075]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
      m25:
      - [0.9900990099009903, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757, 0.0024752475247524757]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m24: 0, m25: 0}
  kettle_distance:
    pre: {mean: 0.2276764408990275, std: 0.0032865752602589853}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m24: {weight: 1.0, bias: 3.816202603335515e-05, std: 0.0006798201127340255}
      m25: {weight: 1.0, bias: -7.65416834933863e-05, std: 0.0006798201127340255}
    postcondition:
      m24: [0.21706598529772841, 0.23830468226800094]
      m25: [0.22457485489870307, 0.23130789018361045]
  kettle_contact:
    pre: [0.975, 0.025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  kettle_weight:
    pre: [0.9285714285714286, 0.023809523809523808, 0.023809523809523808, 0.023809523809523808]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9991673605328895, 0.0002775464890369137, 0.0002775464890369137, 0.0002775464890369137]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m25:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0, m25: 0}
  hand_distance:
    pre: {mean: 0.25687783766022176, std: 0.03316027979475723}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m24: {weight: 0.9992076685592591, bias: 0.0002912033107187152, std: 0.0016327628702873399}
      m25: {weight: 0.9967810553876156, bias: 0.00085535691844472, std: 0.0016327628702873399}
    postcondition:
      m24: [0.15400283846812934, 0.35975952126164923]
      m25: [0.17403614450596316, 0.34173938513416124]
  hand_contact:
    pre: [0.975, 0.025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  hand_weight:
    pre: [0.975, 0.025]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997222993612885, 0.00027770063871146905]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03667309861066673, std: 0.007766495837241009}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 3.401063437872008e-05, std: 0.0008152070639644605}
      m25: {weight: 1.0, bias: -0.000671258892240049, std: 0.0013924946461746784}
    postcondition:
      m24: [0.01487254606429821, 0.06007723439709847]
      m25: [-0.010418249422492035, 0.0645070391941112]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.002520381408813511, std: 0.0013492172881139168}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 4.480100842438195e-05, std: 0.00036518699745860875}
      m25: {weight: 1.0, bias: 3.2166611015695895e-05, std: 0.0005483043322683554}
    postcondition:
      m24: [-0.0016108976114380478, 0.006807120936768383]
      m25: [-0.002951815643021602, 0.007288562622710285]
  teabag_kettle_distance:
    pre: {mean: 0.23912113649916203, std: 0.008452808228224709}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 8.140555663179807e-05, std: 0.0007377085281399655}
      m25: {weight: 1.0, bias: 0.0009988036165001029, std: 0.000880653383461516}
    postcondition:
      m24: [0.21719659385175302, 0.2630376506274065]
      m25: [0.200492797573343, 0.258406878369643]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.2188202531210175, std: 0.0034437123080877045}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -4.245439330052915e-05, std: 0.000640248792161397}
      m25: {weight: 1.0, bias: 0.0008802104262844538, std: 0.0007855620271894236}
    postcondition:
      m24: [0.20788018638031508, 0.2299363433330041]
      m25: [0.2117633957886476, 0.22459332163062828]
  teabag_hand_distance:
    pre: {mean: 0.27562784300827053, std: 0.03442147783950294}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00023437428840327894, std: 0.0005543779335101046}
      m25: {weight: 1.0, bias: 0.0015204077146189858, std: 0.0018025669977900477}
    postcondition:
      m24: [0.17479931957423736, 0.3796478995415672]
      m25: [0.12298524466208102, 0.3995454373550351]
  cup_kettle_distance:
    pre: {mean: 0.22807500321309035, std: 0.0032887477673530993}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -7.197468074277965e-05, std: 0.0003988400568860991}
      m25: {weight: 1.0, bias: 5.750327772696684e-06, std: 0.0008097175596797874}
    postcondition:
      m24: [0.21740031889092723, 0.23853363619683174]
      m25: [0.22433798629686655, 0.23266471051578078]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2186117418158906, std: 0.0034384637072641193}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -7.350261541220759e-05, std: 0.0004187366582401253}
      m25: {weight: 1.0, bias: 1.3035456268748838e-05, std: 0.0008287670589939153}
    postcondition:
      m24: [0.20743761440116076, 0.22956419592011218]
      m25: [0.21476237155461897, 0.2233583105860097]
  cup_hand_distance:
    pre: {mean: 0.257806322922897, std: 0.03327543280604611}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 5.096830587298294e-05, std: 0.0001592723072373188}
      m25: {weight: 1.0, bias: 0.00021909828816346621, std: 0.0002146994552798963}
    postcondition:
      m24: [0.15461625332546453, 0.3609707814853767]
      m25: [0.1748731915733742, 0.34266570672689745]
  kettle_hand_distance:
    pre: {mean: 0.2844506965228901, std: 0.04387417460551094}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -2.771639061118135e-10, std: 0.0001}
      m25: {weight: 1.0, bias: -2.276363838168057e-09, std: 0.0001}
    postcondition:
      m24: [0.1563342968432384, 0.4160581477719959]
      m25: [0.07911958816602563, 0.4490528588829066]
