format: skilligent.affordance/1
name: aff19
action: m24
actions: [m24, m25]
action_prior: [0.8974358974358975, 0.10256410256410256]
cluster:
  pattern: 0000+0000000000000
  bands: [0.006575618941748816, 0.5, 0.5, 0.0072601714339606445, 0.5, 0.5, 0.004789158460568673, 0.5,
    0.5, 0.007324141347723839, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 37
  primitives: {m24: 34, m25: 3}
  fixed:
    m24: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance]
    m25: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_kettle_distance,
      teabag_hand_distance, cup_kettle_distance, cup_hand_distance]
variables:
- {name: teabag_distance, kind: continuous, noise: 0.0015498882480697656}
- name: teabag_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: teabag_weight
  kind: discrete
  states: [0, 1]
  noise: 0.01
- {name: cup_distance, kind: continuous, noise: 0.0017112388178434773}
- name: cup_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: cup_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: kettle_distance, kind: continuous, noise: 0.0011288154745483449}
- name: kettle_contact
  kind: discrete
  states: [0, 1]
  noise: 0.01
- name: kettle_weight
  kind: discrete
  states: [0, 1, 2, 3]
  noise: 0.01
- {name: hand_distance, kind: continuous, noise: 0.0017263166711147682}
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
    pre: {mean: 0.03774939447443107, std: 0.008883785206441324}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0015498882480697656}
    post:
      m24: {weight: 1.0, bias: -0.0003067614020225837, std: 0.0015498882480697656}
      m25: {weight: 1.0, bias: -8.424793578410324e-05, std: 0.0015498882480697656}
    postcondition:
      m24: [0.008355757122891723, 0.06647333673096298]
      m25: [0.025476686527083136, 0.050490225847783315]
  teabag_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  teabag_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  cup_distance:
    pre: {mean: 0.0017008156730785437, std: 0.0017112388178434773}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017112388178434773}
    post:
      m24: {weight: 1.0, bias: -0.0002496925668842368, std: 0.0017112388178434773}
      m25: {weight: 1.0, bias: 0.000383856904193966, std: 0.0017112388178434773}
    postcondition:
      m24: [-0.003753902828231075, 0.006717379943964663]
      m25: [-0.0037156672334323895, 0.007191062150067697]
  cup_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.028563267637817767, 0.9714367323621822]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.24937655860349128, 0.7506234413965087]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 1, m25: 1}
  cup_weight:
    pre: [0.926829268292683, 0.024390243902439025, 0.024390243902439025, 0.024390243902439025]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9991435912075366, 0.0002854695974878676, 0.0002854695974878676, 0.0002854695974878676]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m25:
      - [0.9925558312655088, 0.002481389578163772, 0.002481389578163772, 0.002481389578163772]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m24: 0, m25: 0}
  kettle_distance:
    pre: {mean: 0.2276659388989991, std: 0.0027271264706430977}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0011288154745483449}
    post:
      m24: {weight: 1.0, bias: 1.392009879844633e-05, std: 0.0011288154745483449}
      m25: {weight: 1.0, bias: -6.254258519017286e-05, std: 0.0011288154745483449}
    postcondition:
      m24: [0.21912996202333507, 0.23643294653484476]
      m25: [0.21662719981974068, 0.23627676643191722]
  kettle_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  kettle_weight:
    pre: [0.926829268292683, 0.024390243902439025, 0.024390243902439025, 0.024390243902439025]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m24:
      - [0.9991435912075366, 0.0002854695974878676, 0.0002854695974878676, 0.0002854695974878676]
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
    pre: {mean: 0.25902716642829, std: 0.03135300974560729}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0017263166711147682}
    post:
      m24: {weight: 0.9996039030737631, bias: 0.000285904281260671, std: 0.0017263166711147682}
      m25: {weight: 0.9987081894802963, bias: 0.0003748370530222052, std: 0.0017263166711147682}
    postcondition:
      m24: [0.1636335891236793, 0.3550320358968302]
      m25: [0.17512973498590498, 0.34023445106430394]
  hand_contact:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  hand_weight:
    pre: [0.9743589743589743, 0.02564102564102564]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m24:
      - [0.9997143673236218, 0.00028563267637817766]
      - [0.009900990099009901, 0.9900990099009901]
      m25:
      - [0.9975062344139651, 0.002493765586034913]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m24: 0, m25: 0}
  teabag_cup_distance:
    pre: {mean: 0.03676115089852165, std: 0.007821395020704128}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -0.00013091907637789152, std: 0.000850360474537227}
      m25: {weight: 1.0, bias: -4.893323078828995e-05, std: 0.0001}
    postcondition:
      m24: [0.010780416694161101, 0.06248004037668621]
      m25: [0.02516372510349639, 0.04826078473095968]
  teabag_kettle_distance:
    pre: {mean: 0.2397075275139351, std: 0.008769984381980145}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.0003289250124749046, std: 0.0011430349762259883}
      m25: {weight: 1.0, bias: 0.00034600174346432105, std: 0.0012010253135045306}
    postcondition:
      m24: [0.21407230582880413, 0.26607672983944775]
      m25: [0.22933668547250047, 0.249907559400735]
  teabag_hand_distance:
    pre: {mean: 0.2790364541345789, std: 0.03332721385659036}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.0003629135566835651, std: 0.0006629361856285337}
      m25: {weight: 1.0, bias: 0.00032870524610513024, std: 0.00037974851500626806}
    postcondition:
      m24: [0.17791276412122692, 0.3808072219785632]
      m25: [0.1915121091348575, 0.3681107014975048]
  cup_kettle_distance:
    pre: {mean: 0.22783720467092558, std: 0.003393208027832552}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.0001250470040529139, std: 0.0010987226751933013}
      m25: {weight: 1.0, bias: 0.0005306229690799913, std: 0.0011937514472538692}
    postcondition:
      m24: [0.2194220927622729, 0.23667275626617054]
      m25: [0.21565835673824413, 0.23914671418558703]
  cup_hand_distance:
    pre: {mean: 0.2600709405395834, std: 0.031478191066365215}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: 0.00015988948981236843, std: 0.0004015885472818672}
      m25: {weight: 1.0, bias: 0.00038668436507131404, std: 0.0004759209381897767}
    postcondition:
      m24: [0.16435797016789744, 0.3563799875778023]
      m25: [0.17535823082034954, 0.34242564520400187]
  kettle_hand_distance:
    pre: {mean: 0.2941856469920592, std: 0.04678286372569324}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m24: {weight: 1.0, bias: -1.9745804174748784e-10, std: 0.0001}
      m25: {weight: 1.0, bias: 0.0, std: 0.0001}
    postcondition:
      m24: [0.1611258414530561, 0.4329445244304837]
      m25: [0.08627725311153614, 0.43750455487009066]
