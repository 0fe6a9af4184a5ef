format: skilligent.affordance/1
name: aff22
action: m27
actions: [m27, m33]
action_prior: [0.8695652173913043, 0.13043478260869565]
cluster:
  pattern: 000000-00-00000000000
  bands: [0.007171223351733246, 0.5, 0.5, 0.006667699917043202, 0.5, 0.5, 0.002884232470207396, 0.5, 0.5,
    0.006927226185898736, 0.5, 0.5, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
  count: 45
  primitives: {m27: 39, m33: 5, m17: 1}
  fixed:
    m27: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_hand_distance]
    m33: [teabag_distance, cup_distance, kettle_distance, hand_distance, teabag_cup_distance, teabag_cup_horizontal_distance,
      teabag_kettle_distance, teabag_kettle_horizontal_distance, teabag_hand_distance, cup_kettle_distance,
      cup_kettle_horizontal_distance, kettle_hand_distance]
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
    pre: {mean: 0.0394073549592136, std: 0.0081893675507631}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016902735538046332}
    post:
      m27: {weight: 1.0, bias: -0.00020027733842768665, std: 0.0016902735538046332}
      m33: {weight: 1.0, bias: 6.280618308903695e-05, std: 0.0016902735538046332}
    postcondition:
      m27: [0.012036386935091448, 0.06607562446972565]
      m33: [0.025971784020695464, 0.0553252601905967]
  teabag_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0, m33: 0}
  teabag_weight:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0, m33: 0}
  cup_distance:
    pre: {mean: 0.008213021506899466, std: 0.004438099078019001}
    sensor: {weight: 1.0, bias: 0.0, std: 0.001571591942086076}
    post:
      m27: {weight: 1.0, bias: -0.0006905272440893296, std: 0.001571591942086076}
      m33: {weight: 1.0, bias: 0.00037360669235426676, std: 0.001571591942086076}
    postcondition:
      m27: [-0.0024102936707306784, 0.019164655146200575]
      m33: [-0.0032436050013642395, 0.0070837523910446355]
  cup_contact:
    pre: [0.021739130434782608, 0.9782608695652174]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.00024993751562109475, 0.9997500624843789]
      m33:
      - [0.9900990099009901, 0.009900990099009901]
      - [0.0016638935108153079, 0.9983361064891847]
    postcondition: {m27: 1, m33: 1}
  cup_weight:
    pre: [0.02040816326530612, 0.02040816326530612, 0.8979591836734694, 0.02040816326530612, 0.04081632653061224]
    sensor:
    - [0.99, 0.0025, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.99, 0.0025, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.99, 0.0025, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.99, 0.0025]
    - [0.0025, 0.0025, 0.0025, 0.0025, 0.99]
    post:
      m27:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.00025614754098360657, 0.00025614754098360657, 0.9989754098360656, 0.00025614754098360657, 0.00025614754098360657]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.004901960784313725, 0.9803921568627451]
      m33:
      - [0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.009615384615384616, 0.9615384615384615, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616]
      - [0.001655629139072848, 0.001655629139072848, 0.9933774834437088, 0.001655629139072848, 0.001655629139072848]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615, 0.009615384615384616]
      - [0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.009615384615384616, 0.9615384615384615]
    postcondition: {m27: 2, m33: 2}
  kettle_distance:
    pre: {mean: 0.3325084788576589, std: 0.05424508838030095}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0006798201127340255}
    post:
      m27: {weight: 1.0, bias: -0.03003948040006352, std: 0.004111851125131129}
      m33: {weight: 1.0, bias: -0.003968930970122348, std: 0.0006798201127340255}
    postcondition:
      m27: [0.18126218187314272, 0.4504275914854934]
      m33: [0.21765011052265554, 0.23076512899354357]
  kettle_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0, m33: 0}
  kettle_weight:
    pre: [0.9375, 0.020833333333333332, 0.020833333333333332, 0.020833333333333332]
    sensor:
    - [0.99, 0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.99, 0.0033333333333333335, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.99, 0.0033333333333333335]
    - [0.0033333333333333335, 0.0033333333333333335, 0.0033333333333333335, 0.99]
    post:
      m27:
      - [0.9992505620784413, 0.00024981264051961036, 0.00024981264051961036, 0.00024981264051961036]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
      m33:
      - [0.9950248756218907, 0.0016583747927031512, 0.0016583747927031512, 0.0016583747927031512]
      - [0.009708737864077669, 0.970873786407767, 0.009708737864077669, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.970873786407767, 0.009708737864077669]
      - [0.009708737864077669, 0.009708737864077669, 0.009708737864077669, 0.970873786407767]
    postcondition: {m27: 0, m33: 0}
  hand_distance:
    pre: {mean: 0.13931135734500424, std: 0.03963225095337304}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0016327628702873399}
    post:
      m27: {weight: 1.0, bias: -0.058208310538193385, std: 0.0016327628702873399}
      m33: {weight: 0.9762781185369686, bias: -0.0032045744047644376, std: 0.0016327628702873399}
    postcondition:
      m27: [0.06275498084076324, 0.07287436279569577]
      m33: [0.11068008247747396, 0.35730516421557024]
  hand_contact:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0, m33: 0}
  hand_weight:
    pre: [0.9782608695652174, 0.021739130434782608]
    sensor:
    - [0.99, 0.01]
    - [0.01, 0.99]
    post:
      m27:
      - [0.9997500624843789, 0.00024993751562109475]
      - [0.009900990099009901, 0.9900990099009901]
      m33:
      - [0.9983361064891847, 0.0016638935108153079]
      - [0.009900990099009901, 0.9900990099009901]
    postcondition: {m27: 0, m33: 0}
  teabag_cup_distance:
    pre: {mean: 0.03726124994249382, std: 0.00807415410159722}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: 5.556158075988027e-05, std: 0.00029379047718839453}
      m33: {weight: 1.0, bias: 3.597522288726618e-05, std: 0.0001}
    postcondition:
      m27: [0.011473992452722334, 0.06261112866206218]
      m33: [0.025757393935735944, 0.05311537146246457]
  teabag_cup_horizontal_distance:
    pre: {mean: 0.0027751855464872026, std: 0.0013666995484173515}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: 9.146343263167051e-05, std: 0.00025540685873854784}
      m33: {weight: 1.0, bias: 0.00011503623146770733, std: 0.00016116780959929687}
    postcondition:
      m27: [-0.0009885524009994586, 0.006794481546233348]
      m33: [-0.0026557182346092162, 0.007869638531949118]
  teabag_kettle_distance:
    pre: {mean: 0.3169211671320178, std: 0.053040845822367254}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.02549874748536809, std: 0.00459947071328858}
      m33: {weight: 1.0, bias: -0.006886625309244138, std: 0.0014880909569352117}
    postcondition:
      m27: [0.14801116784338397, 0.4541327017639105]
      m33: [0.22367262850833, 0.24586401868805655]
  teabag_kettle_horizontal_distance:
    pre: {mean: 0.26937489478576443, std: 0.05169346746296582}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: 0.0015396201302449823, std: 0.0019002570427312344}
      m33: {weight: 1.0, bias: -0.00013604219387226003, std: 0.0005723048475453824}
    postcondition:
      m27: [0.12211242986057558, 0.4325544133509631]
      m33: [0.2110313257856962, 0.22731143503783244]
  teabag_hand_distance:
    pre: {mean: 0.1124571889143045, std: 0.0599462571160252}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.0, bias: 0.035320291144335915, std: 0.01903276095298958}
      m33: {weight: 1.0, bias: -0.010961900192369051, std: 0.0023896439000100473}
    postcondition:
      m27: [-0.022364639221629887, 0.09300522151030172]
      m33: [0.1354326811671696, 0.3753023594794371]
  cup_kettle_distance:
    pre: {mean: 0.33112192098311577, std: 0.0562178287818017}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: -0.03007802808634417, std: 0.004334692379567112}
      m33: {weight: 1.0, bias: -0.004205169301606315, std: 0.001123147295126941}
    postcondition:
      m27: [0.16959341605710462, 0.45890192013520614]
      m33: [0.21468328978265477, 0.23317132046997735]
  cup_kettle_horizontal_distance:
    pre: {mean: 0.2688637146928547, std: 0.05170919227686971}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: 0.0015939263298225096, std: 0.001819706028821192}
      m33: {weight: 1.0, bias: -0.00011760715120224253, std: 0.0007040540717154275}
    postcondition:
      m27: [0.12130065248137833, 0.4322707196581491]
      m33: [0.21044554345056377, 0.2283291688981915]
  cup_hand_distance:
    pre: {mean: 0.13856792372349283, std: 0.040156527107981684}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 0.0, bias: 0.06711235708370457, std: 0.00043964218684325654}
      m33: {weight: 1.0, bias: -0.009026229791961526, std: 0.0023125610899358126}
    postcondition:
      m27: [0.06571267628526012, 0.06851203788214902]
      m33: [0.1107671695833663, 0.35856426296965105]
  kettle_hand_distance:
    pre: {mean: 0.2855149361140421, std: 0.04847536370928009}
    sensor: {weight: 1.0, bias: 0.0, std: 0.0001}
    post:
      m27: {weight: 1.0, bias: 3.31734453226295e-09, std: 0.0001}
      m33: {weight: 1.0, bias: -2.96284835554772e-10, std: 0.0001}
    postcondition:
      m27: [0.15021306578084218, 0.43417647510164525]
      m33: [0.16020764860694847, 0.30661685927479565]
